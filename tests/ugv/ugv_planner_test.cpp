#include "coexplore/ugv/ugv_planner.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {

// A known belief map: occupied everywhere except a serpentine of `legs` corridors `width_m`
// wide and `leg_m` long, joined at alternating ends, walls 0.3 m thick; unknown space only
// beyond the far end of the last leg. The UGV starts at the near end of the first leg.
struct Serpentine {
    BeliefMap belief;
    Vec2 start{};
    double far_x_m = 0;  // where the unknown space begins (x), past the last leg's end
    double last_leg_y_m = 0;
    Serpentine(double width_m, double leg_m, int legs) {
        const double res = 0.1;
        const int cw = static_cast<int>(std::lround(width_m / res)), wall = 3, len = static_cast<int>(std::lround(leg_m / res));
        const int w = len + 2 * wall + 2 * cw + 4, h = legs * (cw + wall) + wall;
        belief = BeliefMap(GridGeometry{w, h, res, 0, 0});
        const GridGeometry& g = belief.geometry();
        for (int i = 0; i < g.size(); ++i) belief.set(i, CellState::Occupied, 1.0f);
        auto free_rect = [&](int x0, int y0, int x1, int y1) {
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) belief.set(g.index(x, y), CellState::Free);
        };
        const int x0 = wall + cw, x1 = x0 + len;  // legs span [x0, x1); turns beyond either end
        for (int leg = 0; leg < legs; ++leg) {
            const int y0 = wall + leg * (cw + wall);
            free_rect(x0, y0, x1, y0 + cw);
            if (leg + 1 < legs) {
                const bool right = leg % 2 == 0;
                free_rect(right ? x1 : x0 - cw, y0, right ? x1 + cw : x0, y0 + 2 * cw + wall);
            }
        }
        // The last leg runs towards the end opposite its entry; unknown space beyond it.
        const int last_y0 = wall + (legs - 1) * (cw + wall);
        const bool ends_right = (legs - 1) % 2 == 0;
        const int ux0 = ends_right ? x1 : 0, ux1 = ends_right ? w : x0;
        for (int y = last_y0; y < last_y0 + cw; ++y)
            for (int x = ux0; x < ux1; ++x) belief.set(g.index(x, y), CellState::Unknown);
        far_x_m = (ends_right ? x1 : x0) * res;
        last_leg_y_m = (last_y0 + cw / 2.0) * res;
        start = {(x0 + 3) * res, (wall + cw / 2.0) * res};
    }
};

UgvPlan plan_on(const Serpentine& s, FieldSolver solver) {
    FrontierMap f;
    f.recompute(s.belief);
    UgvPlannerParams p;
    p.radius_m = 0.45;
    p.solver = solver;
    UgvPlanner planner(p);
    return planner.plan(s.belief, f, s.start);
}

}  // namespace

TEST(UgvPlanner, FollowsA300MetreSerpentineOf1point2MetreCorridorsToItsFarEnd) {
    const Serpentine s(1.2, 25.0, 12);  // 12 legs of 25 m: 300 m and the turns
    for (const FieldSolver solver : {FieldSolver::Auto, FieldSolver::Direct}) {
        const UgvPlan plan = plan_on(s, solver);
        ASSERT_TRUE(plan.reached_frontier) << to_string(solver) << ": " << to_string(plan.failure);
        EXPECT_NEAR(plan.target.y, s.last_leg_y_m, 0.7) << to_string(solver);
        EXPECT_NEAR(plan.target.x, s.far_x_m, 0.5) << to_string(solver);
        EXPECT_GT(plan.path_length_m, 290.0) << to_string(solver);
        EXPECT_EQ(plan.stats.solver, FieldSolver::Direct) << to_string(solver);
    }
    // What the direct solve mends: SOR in double loses the field after about 90 m.
    const UgvPlan sor = plan_on(s, FieldSolver::Sor);
    EXPECT_FALSE(sor.reached_frontier);
}

TEST(UgvPlanner, FollowsA200MetreCorridorOneMetreWideToItsEnd) {
    const Serpentine s(1.0, 200.0, 1);
    const UgvPlan plan = plan_on(s, FieldSolver::Auto);
    ASSERT_TRUE(plan.reached_frontier) << to_string(plan.failure);
    EXPECT_NEAR(plan.target.x, s.far_x_m, 0.5);
    EXPECT_GT(plan.path_length_m, 195.0);
}

TEST(UgvPlanner, AKeptPlannerOnALargeMapPlansAsAFreshOneWhileTheKnownPartGrowsAndOtherUgvsComeAndGo) {
    // A 120 x 100 m map of which a room in one corner is known; the known part grows, and a
    // disk of occupied cells (another UGV, as Coordinator::planning_view marks it) appears on
    // unknown cells just beyond the room and goes again before they are seen. The kept
    // planner, whose passes stop at the box of what it has known, plans the same paths, bit
    // for bit, as a fresh planner over the whole grid (the disk's inflation must be undone
    // although the belief's own known box never held it).
    const GridGeometry g{1200, 1000, 0.1, 0.0, 0.0};
    BeliefMap belief(g);
    auto known_room = [&](int x1, int y1) {
        for (int y = 5; y < y1; ++y)
            for (int x = 5; x < x1; ++x) {
                const bool wall = y == 5 || x == 5 || ((x == 40 || x == 80) && y % 17 > 3);
                belief.set(g.index(x, y), wall ? CellState::Occupied : CellState::Free, wall ? 1.0f : -1.0f);
            }
    };
    UgvPlannerParams p;
    p.radius_m = 0.45;
    UgvPlanner kept(p);
    const Vec2 start{2.0, 2.0};
    const int rooms[4][2] = {{60, 50}, {90, 70}, {90, 90}, {150, 110}};
    for (int step = 0; step < 4; ++step) {
        known_room(rooms[step][0], rooms[step][1]);
        BeliefMap view = belief;
        if (step == 1)  // another UGV's disk on unknown cells two cells beyond the room's edge
            for (int y = 30; y < 38; ++y)
                for (int x = 92; x < 100; ++x) view.set(g.index(x, y), CellState::Occupied);
        FrontierMap f;
        f.recompute(view);
        const UgvPlan a = kept.plan(view, f, start);
        UgvPlanner fresh(p);
        const UgvPlan b = fresh.plan(view, f, start);
        ASSERT_TRUE(a.reached_frontier) << step << ": " << to_string(a.failure);
        EXPECT_EQ(a.descent_path, b.descent_path) << step;
        EXPECT_EQ(a.path, b.path) << step;
        EXPECT_EQ(a.target, b.target) << step;
        for (int y = 5; y < rooms[step][1]; ++y)
            for (int x = 5; x < rooms[step][0]; ++x) {
                ASSERT_EQ(kept.traversable(g.index(x, y)), fresh.traversable(g.index(x, y))) << step << " " << x << "," << y;
                ASSERT_EQ(kept.field_log_psi(g.index(x, y)), fresh.field_log_psi(g.index(x, y))) << step << " " << x << "," << y;
            }
    }
}

TEST(UgvPlanner, AUgvShutInWithoutAFrontierFailsWithoutSolvingAndTheFieldIsSolvedWhenRead) {
    // A known 12 x 6 m room split by a wall at x = 6 m; the right half opens onto unknown space
    // at x = 12 m (frontier), the left half is closed. From the left half: no reachable
    // frontier, told without a solve; the field, read afterwards, is the solved one (positive in
    // the right half, 0 in the left). A plan from the right half then equals a fresh planner's:
    // the skipped solve left nothing stale behind.
    const GridGeometry g{140, 80, 0.1, 0.0, 0.0};
    BeliefMap belief(g);
    for (int y = 5; y < 65; ++y)
        for (int x = 5; x < 125; ++x) {
            const bool wall = y == 5 || y == 64 || x == 5 || x == 60;
            belief.set(g.index(x, y), wall ? CellState::Occupied : CellState::Free, wall ? 1.0f : -1.0f);
        }
    FrontierMap f;
    f.recompute(belief);
    UgvPlannerParams p;
    p.radius_m = 0.45;
    UgvPlanner planner(p);
    const UgvPlan shut = planner.plan(belief, f, {3.0, 3.0});
    EXPECT_FALSE(shut.reached_frontier);
    EXPECT_EQ(shut.failure, UgvFailure::NoReachableFrontier);
    EXPECT_TRUE(shut.stats.field_skipped);
    ASSERT_EQ(shut.descent_path.size(), 1u);
    EXPECT_EQ(shut.descent_path[0], (Vec2{3.0, 3.0}));
    EXPECT_EQ(planner.field_kind(g.index(90, 30)), FieldCellKind::Solved);
    EXPECT_GT(planner.field_log_psi(g.index(90, 30)), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(planner.field_log_psi(g.index(30, 30)), -std::numeric_limits<double>::infinity());
    const UgvPlan again = planner.extract_plan(f, {3.0, 3.0});
    EXPECT_EQ(again.failure, UgvFailure::NoReachableFrontier);
    EXPECT_EQ(again.descent_path, shut.descent_path);
    // From the right half the frontier is next to the UGV's component: the field is solved.
    const UgvPlan open = planner.plan(belief, f, {9.0, 3.0});
    ASSERT_TRUE(open.reached_frontier) << to_string(open.failure);
    EXPECT_FALSE(open.stats.field_skipped);
    UgvPlanner fresh(p);
    const UgvPlan reference = fresh.plan(belief, f, {9.0, 3.0});
    EXPECT_EQ(open.descent_path, reference.descent_path);
    EXPECT_EQ(open.path, reference.path);
    for (int i = 0; i < g.size(); ++i) ASSERT_EQ(planner.field_log_psi(i), fresh.field_log_psi(i)) << i;
}

TEST(UgvPlanner, TheConfigurationSpaceToldTheChangedCellsEqualsTheOneThatScansTheMap) {
    // Random scans of the random world integrated one by one: a planner told each scan's changed
    // cells has the traversable cells of one that compares the whole known box, after every scan
    // (cells turning free, occupied, and the inflation's counts going up and down).
    const World w = generate_world("random", 4);
    const GridGeometry& g = w.geometry();
    BeliefMap belief = BeliefMap::for_world(w);
    UgvPlannerParams p;
    p.radius_m = 0.45;
    UgvPlanner told(p), scanning(p);
    told.update_configuration_space(belief);
    LaserScanner laser;
    Rng rng(5);
    for (int step = 0; step < 40; ++step) {
        Vec2 q;
        do q = {rng.uniform(0.5, 19.5), rng.uniform(0.5, 19.5)};
        while (w.is_obstacle(g.index(g.cell_at(q))));
        std::vector<int> changed = belief.integrate(laser.scan(w, q), Observer::Ugv);
        if (step % 7 == 3) {  // a cell set back to unknown and one made occupied, by hand
            const int a = g.index(g.cell_at(q)), b = a + 3;
            if (belief.set(a, CellState::Unknown)) changed.push_back(a);
            if (belief.set(b, CellState::Occupied, 1.0f)) changed.push_back(b);
        }
        told.update_configuration_space(belief, changed);
        scanning.update_configuration_space(belief);
        for (int i = 0; i < g.size(); ++i) ASSERT_EQ(told.traversable(i), scanning.traversable(i)) << step << " " << i;
    }
}

TEST(UgvPlanner, ParsesFieldSolverNames) {
    for (const FieldSolver s : {FieldSolver::Auto, FieldSolver::Direct, FieldSolver::Multigrid, FieldSolver::Sor})
        EXPECT_EQ(parse_field_solver(to_string(s)), s);
    EXPECT_THROW(parse_field_solver("fast"), InputError);
}

}  // namespace coex
