#include "coexplore/field/harmonic_field.hpp"

#include <Eigen/Sparse>
#include <gtest/gtest.h>

#include <cmath>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/ugv/ugv_planner.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {

// Exact discrete solution of the same 5-point system with Eigen's sparse LU.
std::vector<double> direct_solve(const HarmonicField& f) {
    const GridGeometry& g = f.geometry();
    std::vector<int> unknown_of(g.size(), -1);
    int n = 0;
    for (int i = 0; i < g.size(); ++i)
        if (f.kind(i) == FieldCellKind::Solved) unknown_of[i] = n++;
    std::vector<Eigen::Triplet<double>> t;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < g.size(); ++i) {
        if (unknown_of[i] < 0) continue;
        const int r = unknown_of[i];
        t.emplace_back(r, r, 4.0);
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 4; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (unknown_of[j] >= 0) t.emplace_back(r, unknown_of[j], -1.0);
            else if (f.kind(j) == FieldCellKind::Fixed) b[r] += f.psi(j);
        }
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
    const Eigen::VectorXd x = lu.solve(b);
    std::vector<double> out(g.size(), 0.0);
    for (int i = 0; i < g.size(); ++i) out[i] = unknown_of[i] >= 0 ? x[unknown_of[i]] : f.psi(i);
    return out;
}

// A small random map: border obstacles, random obstacles, a few frontier cells with values.
void random_boundary(const GridGeometry& g, std::uint64_t seed, std::vector<FieldCellKind>& kind, std::vector<double>& fixed) {
    Rng rng(seed);
    kind.assign(g.size(), FieldCellKind::Solved);
    fixed.assign(g.size(), 0.0);
    for (int i = 0; i < g.size(); ++i) {
        const Cell c = g.cell_of_index(i);
        if (c.x == 0 || c.y == 0 || c.x == g.width - 1 || c.y == g.height - 1 || rng.uniform() < 0.1) {
            kind[i] = FieldCellKind::Fixed;
        } else if (rng.uniform() < 0.02) {
            kind[i] = FieldCellKind::Fixed;
            fixed[i] = rng.uniform(0.5, 5.0);
        }
    }
}

// A field solved on random_boundary(g, seed), then given the next boundary (not solved yet):
// a cell turned Dirichlet 0 (a new obstacle, or the moved UGV) and a new frontier cell.
HarmonicField field_after_a_change(const GridGeometry& g, std::uint64_t seed, UpdateOrder first, Cell zero, Cell frontier,
                                   double frontier_value) {
    std::vector<FieldCellKind> kind;
    std::vector<double> fixed;
    random_boundary(g, seed, kind, fixed);
    FieldParams p;
    p.relative_tolerance = 1e-10;
    HarmonicField f(g, p);
    f.set_boundary(kind, fixed);
    f.solve(first);
    kind[g.index(frontier)] = FieldCellKind::Fixed;
    fixed[g.index(frontier)] = frontier_value;
    kind[g.index(zero)] = FieldCellKind::Fixed;
    fixed[g.index(zero)] = 0.0;
    f.set_boundary(kind, fixed);
    return f;
}

// A corridor 4 cells wide and 300 long with a frontier across its far end (tolerance 1e-10).
struct LongCorridor {
    GridGeometry g{302, 6, 0.1, 0, 0};
    std::vector<FieldCellKind> kind = std::vector<FieldCellKind>(static_cast<std::size_t>(g.size()), FieldCellKind::Fixed);
    std::vector<double> fixed = std::vector<double>(static_cast<std::size_t>(g.size()), 0.0);
    HarmonicField field;
    explicit LongCorridor(double frontier_value) {
        FieldParams p;
        p.relative_tolerance = 1e-10;
        field = HarmonicField(g, p);
        for (int x = 1; x <= 300; ++x)
            for (int y = 1; y <= 4; ++y) kind[g.index(x, y)] = FieldCellKind::Solved;
        set_frontier(frontier_value);
    }
    void set_frontier(double value) {
        for (int y = 1; y <= 4; ++y) fixed[g.index(301, y)] = value;
        field.set_boundary(kind, fixed);
    }
};

double max_relative_error(const HarmonicField& f, const std::vector<double>& exact) {
    double worst = 0.0;
    for (int i = 0; i < f.geometry().size(); ++i)
        if (f.kind(i) == FieldCellKind::Solved && exact[i] > 1e-280)
            worst = std::max(worst, std::abs(f.psi(i) - exact[i]) / exact[i]);
    return worst;
}

}  // namespace

TEST(HarmonicField, MatchesDirectSparseSolveWithBothOrders) {
    const GridGeometry g{40, 30, 0.1, 0, 0};
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        std::vector<FieldCellKind> kind;
        std::vector<double> fixed;
        random_boundary(g, seed, kind, fixed);
        for (UpdateOrder order : {UpdateOrder::RowWise, UpdateOrder::Spreading}) {
            FieldParams p;
            p.relative_tolerance = 1e-10;
            HarmonicField f(g, p);
            f.set_boundary(kind, fixed);
            const FieldSolveStats s = f.solve(order);
            EXPECT_TRUE(s.converged);
            EXPECT_LT(max_relative_error(f, direct_solve(f)), 1e-6) << "seed " << seed;
        }
    }
}

TEST(HarmonicField, WarmStartAfterAChangeMatchesDirectSolveWithBothOrders) {
    const GridGeometry g{40, 30, 0.1, 0, 0};
    // Change: a new obstacle cell and a new frontier cell.
    HarmonicField row = field_after_a_change(g, 5, UpdateOrder::RowWise, {10, 10}, {20, 15}, 3.0);
    HarmonicField spread = row;
    const FieldSolveStats rs = row.solve(UpdateOrder::RowWise);
    spread.solve(UpdateOrder::Spreading);
    EXPECT_EQ(rs.seeds, 2);
    const std::vector<double> exact = direct_solve(row);
    EXPECT_LT(max_relative_error(row, exact), 1e-6);
    EXPECT_LT(max_relative_error(spread, exact), 1e-6);
}

TEST(HarmonicField, ResolvesTinyValuesInALongCorridor) {
    // A corridor 4 cells wide and 300 long, frontier at the far end: psi decays by ~0.5 per cell
    // to ~1e-80 at the other end, and the solver must still be relatively accurate there.
    LongCorridor corridor(1.0);
    const GridGeometry& g = corridor.g;
    HarmonicField& f = corridor.field;
    EXPECT_TRUE(f.solve(UpdateOrder::Spreading).converged);
    EXPECT_LT(f.psi(g.index(1, 2)), 1e-50);
    EXPECT_GT(f.psi(g.index(1, 2)), 0.0);
    EXPECT_LT(max_relative_error(f, direct_solve(f)), 1e-6);
    // Strictly increasing along the corridor: steepest ascent cannot stall.
    for (int x = 1; x < 300; ++x) ASSERT_LT(f.psi(g.index(x, 2)), f.psi(g.index(x + 1, 2))) << x;
}

TEST(HarmonicField, AComponentWhoseFrontiersAreGoneIsZeroAtOnce) {
    // Relaxing a field whose positive boundary values have all gone decays geometrically; the
    // relative rule would follow it down to zero_floor. The exact solution, 0, is set directly.
    const GridGeometry g{40, 30, 0.1, 0, 0};
    std::vector<FieldCellKind> kind;
    std::vector<double> fixed;
    random_boundary(g, 7, kind, fixed);
    HarmonicField f(g);
    f.set_boundary(kind, fixed);
    f.solve(UpdateOrder::Spreading);
    std::fill(fixed.begin(), fixed.end(), 0.0);
    f.set_boundary(kind, fixed);
    const FieldSolveStats s = f.solve(UpdateOrder::Spreading);
    EXPECT_TRUE(s.converged);
    EXPECT_LE(s.iterations, 2);
    for (int i = 0; i < g.size(); ++i) ASSERT_EQ(f.psi(i), 0.0);
}

TEST(MultigridCorrection, SolvesFromZeroToRoundOffOnRandomAndWalledMaps) {
    for (const GridGeometry g : {GridGeometry{40, 30, 0.1, 0, 0}, GridGeometry{121, 87, 0.1, 0, 0}}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            std::vector<FieldCellKind> kind;
            std::vector<double> fixed;
            random_boundary(g, seed, kind, fixed);
            // Thin walls with one gap each: smooth error must still cross the coarse levels.
            for (int y = 1; y + 1 < g.height; ++y)
                if (y != g.height / 2) kind[g.index(g.width / 3, y)] = kind[g.index(2 * g.width / 3 + 1, y)] = FieldCellKind::Fixed;
            HarmonicField f(g);
            f.set_boundary(kind, fixed);
            const std::vector<double> exact = direct_solve(f);
            std::vector<std::uint8_t> solved(g.size(), 0);
            std::vector<double> psi(g.size(), 0.0);
            double largest = 0.0;
            for (int i = 0; i < g.size(); ++i) {
                solved[i] = kind[i] == FieldCellKind::Solved ? 1 : 0;
                psi[i] = solved[i] ? 0.0 : fixed[i];
                largest = std::max(largest, exact[i]);
            }
            MultigridParams mp;
            mp.residual_tolerance = 1e-12;
            const MultigridStats s = MultigridCorrection(mp).correct(g, solved, psi);
            EXPECT_TRUE(s.converged) << g.width << " seed " << seed;
            EXPECT_GE(s.levels, 2);
            EXPECT_LE(s.iterations, 40) << g.width << " seed " << seed;  // 10 % isolated obstacles: hard for coarse grids
            double worst = 0.0;
            for (int i = 0; i < g.size(); ++i) worst = std::max(worst, std::abs(psi[i] - exact[i]));
            EXPECT_LT(worst, 1e-9 * largest) << g.width << " seed " << seed;
        }
    }
}

TEST(HarmonicField, MultigridSolveAfterAChangeMatchesDirectSolveAndIsReproducible) {
    const GridGeometry g{121, 87, 0.1, 0, 0};
    // Change: a new Dirichlet 0 (the moved UGV) and a new frontier cell, which change the field
    // everywhere.
    HarmonicField f = field_after_a_change(g, 5, UpdateOrder::Spreading, {60, 40}, {100, 70}, 4.0);
    HarmonicField sor = f, again = f;
    const FieldSolveStats m = f.solve_multigrid(UpdateOrder::Spreading);
    const FieldSolveStats s = sor.solve(UpdateOrder::Spreading);
    again.solve_multigrid(UpdateOrder::Spreading);
    EXPECT_TRUE(m.converged);
    EXPECT_GT(m.multigrid_iterations, 0);
    EXPECT_LT(m.iterations, s.iterations);
    const std::vector<double> exact = direct_solve(f);
    EXPECT_LT(max_relative_error(f, exact), 1e-6);
    EXPECT_LT(max_relative_error(sor, exact), 1e-6);
    for (int i = 0; i < g.size(); ++i) ASSERT_EQ(f.psi(i), again.psi(i));
}

TEST(HarmonicField, MultigridStepsAsideWhereTheFieldIsMostlyBeyondItsReach) {
    // The long corridor of ResolvesTinyValuesInALongCorridor: most values are below 1e-12 of
    // the largest, so solve_multigrid leaves them to SOR, and the relative accuracy holds.
    LongCorridor corridor(1.0);
    HarmonicField& f = corridor.field;
    f.solve(UpdateOrder::Spreading);
    corridor.set_frontier(3.0);
    const FieldSolveStats m = f.solve_multigrid(UpdateOrder::Spreading);
    EXPECT_TRUE(m.converged);
    EXPECT_EQ(m.multigrid_iterations, 0);
    EXPECT_LT(max_relative_error(f, direct_solve(f)), 1e-6);
}

TEST(UgvPlanner, SerpentineCorridorOneMetreWideIsFollowedToItsFarEnd) {
    // A serpentine of corridors 1 m wide (four 7 m legs joined at alternating ends, > 20 m of
    // path), known free; only the far end of the last leg borders unknown space.
    const int w = 80, h = 46;  // legs span x = 9..78; unknown space west of the last leg
    BeliefMap m(GridGeometry{w, h, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Occupied, 1.0f);
    auto free_rect = [&](int x0, int y0, int x1, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) m.set(g.index(x, y), CellState::Free);
    };
    for (int leg = 0; leg < 4; ++leg) free_rect(9, 1 + leg * 11, 79, 11 + leg * 11);
    for (int leg = 0; leg < 3; ++leg) {
        const int gap_x = leg % 2 == 0 ? 69 : 9;  // the opening alternates sides
        free_rect(gap_x, 11 + leg * 11, gap_x + 10, 12 + leg * 11);
    }
    const int top = 1 + 3 * 11;
    for (int y = top; y < top + 10; ++y)
        for (int x = 0; x < 9; ++x) m.set(g.index(x, y), CellState::Unknown);
    FrontierMap f;
    f.recompute(m);
    ASSERT_GT(f.count(FrontierType::A), 0);
    UgvPlannerParams params;
    params.field.relative_tolerance = 1e-8;
    UgvPlanner planner(params);
    const UgvPlan plan = planner.plan(m, f, {1.5, 0.6});
    ASSERT_TRUE(plan.reached_frontier) << to_string(plan.failure);
    EXPECT_LT(plan.target.x, 1.0);
    EXPECT_GT(plan.target.y, 3.4);
    // The path runs the length of every leg (shortcuts cut the turns diagonally).
    EXPECT_GT(plan.path_length_m, 18.0);
    for (int leg = 0; leg < 4; ++leg) {
        double min_x = 1e9, max_x = -1e9;
        for (const Vec2& p : plan.descent_path)
            if (p.y > 0.1 + leg * 1.1 && p.y < 1.1 + leg * 1.1) {
                min_x = std::min(min_x, p.x);
                max_x = std::max(max_x, p.x);
            }
        EXPECT_GT(max_x - min_x, 5.0) << "leg " << leg;
    }
    EXPECT_FALSE(plan.corridor.empty());
}

TEST(UgvPlanner, PathNeverCrossesObstacleOrUnknownAndCorridorIsSafe) {
    for (const std::string env : {"maze", "fence", "random"}) {
        for (std::uint64_t seed : {1u, 2u}) {
            const World w = generate_world(env, seed);
            BeliefMap m = BeliefMap::for_world(w);
            LaserScanner laser;
            const Vec2 ugv = w.start();
            m.integrate(laser.scan(w, ugv), Observer::Ugv);
            FrontierMap f;
            f.recompute(m);
            UgvPlanner planner;
            const UgvPlan plan = planner.plan(m, f, ugv);
            ASSERT_TRUE(plan.reached_frontier) << env << ": " << to_string(plan.failure);
            const GridGeometry& g = w.geometry();
            for (const Vec2& p : plan.descent_path) {
                const int i = g.index(g.cell_at(p));
                ASSERT_EQ(m.state(i), CellState::Free) << env;
                ASSERT_FALSE(w.is_obstacle(i));
            }
            // Consecutive boxes overlap, boxes hold only traversable cells, and the path lies in
            // the union of the boxes.
            ASSERT_FALSE(plan.corridor.empty()) << env;
            for (std::size_t k = 1; k < plan.corridor.size(); ++k) EXPECT_TRUE(plan.corridor[k - 1].overlaps(plan.corridor[k]));
            for (const Box& b : plan.corridor)
                for (double y = b.ymin + 0.05; y < b.ymax; y += 0.1)
                    for (double x = b.xmin + 0.05; x < b.xmax; x += 0.1) ASSERT_TRUE(planner.traversable(g.index(g.cell_at({x, y}))));
            for (std::size_t k = 1; k < plan.path.size(); ++k)
                for (double t = 0; t <= 1.0; t += 0.02) {
                    const Vec2 p{plan.path[k - 1].x + t * (plan.path[k].x - plan.path[k - 1].x),
                                 plan.path[k - 1].y + t * (plan.path[k].y - plan.path[k - 1].y)};
                    bool inside = false;
                    for (const Box& b : plan.corridor) inside = inside || b.contains(p);
                    ASSERT_TRUE(inside) << env;
                }
        }
    }
}

TEST(UgvPlanner, ReportsWhenNoFrontierIsReachable) {
    BeliefMap m(GridGeometry{30, 30, 0.1, 0, 0});
    for (int i = 0; i < m.geometry().size(); ++i) m.set(i, CellState::Free);
    FrontierMap f;
    f.recompute(m);
    UgvPlanner planner;
    const UgvPlan plan = planner.plan(m, f, {1.5, 1.5});
    EXPECT_FALSE(plan.reached_frontier);
    EXPECT_NE(plan.failure, UgvFailure::None);
}

}  // namespace coex
