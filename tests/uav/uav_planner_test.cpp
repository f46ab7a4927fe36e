#include "coexplore/uav/uav_planner.hpp"

#include <array>
#include <initializer_list>

#include <unsupported/Eigen/MatrixFunctions>

#include <gtest/gtest.h>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {
// The paper's parameters (Sec. 3.2), for which the hand-made maps below were worked out: 1 m/s^2,
// 0.6 s primitives, w_U = 0.01, R = I, the global selector only as the fallback, the UGV's claim
// on frontier cells only, primitives over the speed limit trimmed (Fig. 3). The library's
// defaults are `run`'s (uav_planner.hpp).
UavPlannerParams paper_params() {
    UavPlannerParams p;
    p.saturate_speed = false;
    p.max_accel_mps2 = 1.0;
    p.tau_s = 0.6;
    p.w_u = 0.01;
    p.r_accel = 1.0;
    p.global_rate_factor = 0.0;
    p.claim_unknown = false;
    return p;
}
}  // namespace

TEST(DoubleIntegrator, ClosedFormTransitionIsExact) {
    Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
    a(0, 2) = a(1, 3) = 1.0;
    for (double t : {0.1, 0.6, 2.5}) {
        const Eigen::Matrix4d expm = (a * t).exp();
        EXPECT_LT((expm - transition_matrix(t)).cwiseAbs().maxCoeff(), 1e-14);
        // Input response against the augmented-matrix exponential (Van Loan).
        Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
        m.block<4, 4>(0, 0) = a;
        m(2, 4) = m(3, 5) = 1.0;
        const Eigen::Matrix<double, 6, 6> e = (m * t).exp();
        EXPECT_LT((e.block<4, 2>(0, 4) - input_matrix(t)).cwiseAbs().maxCoeff(), 1e-13);
    }
    // Against a fine forward integration.
    UavState s{{1.0, -2.0}, {0.5, 0.1}};
    const Vec2 acc{0.7, -1.0};
    UavState q = s;
    const int n = 100000;
    const double dt = 0.6 / n;
    for (int k = 0; k < n; ++k) {
        q.p.x += q.v.x * dt + 0.5 * acc.x * dt * dt;
        q.p.y += q.v.y * dt + 0.5 * acc.y * dt * dt;
        q.v.x += acc.x * dt;
        q.v.y += acc.y * dt;
    }
    const UavState exact = propagate(s, acc, 0.6);
    EXPECT_NEAR(q.p.x, exact.p.x, 1e-9);
    EXPECT_NEAR(q.p.y, exact.p.y, 1e-9);
    EXPECT_NEAR(q.v.x, exact.v.x, 1e-9);
}

TEST(UavPlanner, SpeedTrimmingWithThePapersExample) {
    BeliefMap m(GridGeometry{200, 200, 0.1, 0, 0});
    FrontierMap f;
    f.recompute(m);
    UavPlannerParams p = paper_params();
    p.max_speed_mps = 0.5;
    p.airspace_free = true;
    UavPlanner planner(p);
    const UavPlan plan = planner.plan(m, f, UavState{{10, 10}, {0.5, 0.1}});
    int speed_trimmed = 0;
    for (const Primitive& q : plan.tree) {
        if (q.trimmed == TrimReason::Speed) ++speed_trimmed;
        if (q.trimmed != TrimReason::None) continue;
        ASSERT_LE(std::abs(q.end.v.x), 0.5 + 1e-12);
        ASSERT_LE(std::abs(q.end.v.y), 0.5 + 1e-12);
        ASSERT_LE(std::abs(q.start.v.x), 0.5 + 1e-12);
    }
    EXPECT_GT(speed_trimmed, 0);
    EXPECT_EQ(plan.primitives, static_cast<int>(plan.tree.size()));
}

TEST(UavPlanner, SaturatedSpeedReachesTheLimitWithinTheSameAccelerationsAndNoDuplicates) {
    // 5 levels of 2 m/s^2 over 1 s, 1.4 m/s: trimmed, the tree's end speeds per axis are only
    // -1, 0 and 1 m/s; saturated, the primitives over the limit end on it instead, none needing
    // more acceleration than its level, and siblings that would coincide are kept once.
    BeliefMap m(GridGeometry{300, 300, 0.1, 0, 0});
    FrontierMap f;
    f.recompute(m);
    UavPlannerParams p;
    p.airspace_free = true;
    p.saturate_speed = false;
    const UavState at_rest{{15, 15}, {0, 0}};
    const UavPlan trimmed = UavPlanner(p).plan(m, f, at_rest);
    double fastest_trimmed = 0;
    for (const Primitive& q : trimmed.tree)
        if (q.trimmed == TrimReason::None) fastest_trimmed = std::max(fastest_trimmed, std::hypot(q.end.v.x, q.end.v.y));
    EXPECT_NEAR(fastest_trimmed, std::sqrt(2.0), 1e-12);  // (1, 1)
    p.saturate_speed = true;
    const UavPlan saturated = UavPlanner(p).plan(m, f, at_rest);
    double fastest = 0;
    int on_the_limit = 0;
    for (std::size_t k = 0; k < saturated.tree.size(); ++k) {
        const Primitive& q = saturated.tree[k];
        ASSERT_EQ(q.trimmed, TrimReason::None);
        const double speed = std::hypot(q.end.v.x, q.end.v.y);
        ASSERT_LE(speed, 1.4 * (1 + 1e-9));
        fastest = std::max(fastest, speed);
        if (speed > 1.4 - 1e-9) ++on_the_limit;
        // Some level, its end velocity scaled onto the limit, gives this primitive's end, with
        // no more acceleration than the level.
        bool from_a_level = false;
        for (double lx = -2; lx <= 2; ++lx)
            for (double ly = -2; ly <= 2; ++ly) {
                const Vec2 v{q.start.v.x + lx, q.start.v.y + ly};
                const double k_scale = std::min(1.0, 1.4 / std::hypot(v.x, v.y));
                if (std::abs(v.x * k_scale - q.end.v.x) < 1e-9 && std::abs(v.y * k_scale - q.end.v.y) < 1e-9 &&
                    std::hypot(q.accel.x, q.accel.y) <= std::hypot(lx, ly) + 1e-9)
                    from_a_level = true;
            }
        ASSERT_TRUE(from_a_level) << k;
        for (std::size_t j = 0; j < k; ++j) {
            if (saturated.tree[j].parent != q.parent) continue;
            ASSERT_FALSE(saturated.tree[j].accel.x == q.accel.x && saturated.tree[j].accel.y == q.accel.y) << k << " duplicates " << j;
        }
    }
    EXPECT_NEAR(fastest, 1.4, 1e-9);
    EXPECT_GT(on_the_limit, 0);
    // From rest (2, 0) ends at (1.4, 0): 1.4 m/s^2; (2, 1) at 1.4 (2, 1) / sqrt(5); (1, 1) and
    // (2, 2) both at 1.4 / sqrt(2) per axis, kept once in each quadrant: 25 - 4 first-level
    // primitives.
    int first = 0;
    bool straight = false;
    for (const Primitive& q : saturated.tree)
        if (q.parent < 0) {
            ++first;
            if (std::abs(q.accel.x - 1.4) < 1e-12 && q.accel.y == 0) straight = true;
        }
    EXPECT_EQ(first, 21);
    EXPECT_TRUE(straight);
}

TEST(UavPlanner, GainCountsOnAHandMadeMap) {
    // 100 x 100 known free map; one block of unknown cells and one obstacle with unknown beside it.
    BeliefMap m(GridGeometry{100, 100, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Free);
    for (int y = 50; y < 53; ++y)
        for (int x = 50; x < 53; ++x) m.set(g.index(x, y), CellState::Unknown);  // 9 unknown cells
    FrontierMap f;
    f.recompute(m);
    // Frontier A: the 12 free cells 4-adjacent to the 3 x 3 block.
    EXPECT_EQ(f.count(FrontierType::A), 12);
    UavPlannerParams p = paper_params();
    UavPlanner planner(p);
    double total = 0;
    for (int i = 0; i < g.size(); ++i) total += planner.cell_gain(m, f, i);
    EXPECT_NEAR(total, 12 * 0.1 + 9 * 0.01, 1e-12);
    m.set(g.index(20, 20), CellState::Occupied, 1.0f);
    m.set(g.index(21, 20), CellState::Unknown);
    f.recompute(m);
    EXPECT_DOUBLE_EQ(planner.cell_gain(m, f, g.index(20, 20)), 0.89);
}

TEST(UavPlanner, CellsLeftToTheUgvAndFrontiersNextToHopelessCellsGiveNoGain) {
    // A known free map with a 3 x 3 unknown block 1 m from the UAV: its 12 frontier-A cells and
    // 9 unknown cells are all the gain there is.
    BeliefMap m(GridGeometry{100, 100, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Free);
    std::vector<std::uint8_t> hopeless(g.size(), 0), left_to_ugv(g.size(), 0);
    for (int y = 50; y < 53; ++y)
        for (int x = 50; x < 53; ++x) {
            m.set(g.index(x, y), CellState::Unknown);
            hopeless[g.index(x, y)] = 1;
        }
    FrontierMap f;
    f.recompute(m);
    for (int i : f.cells()) left_to_ugv[i] = 1;
    UavPlannerParams p = paper_params();
    p.airspace_free = true;
    UavPlanner planner(p);
    const UavState uav{{4.1, 5.1}, {0, 0}};
    EXPECT_TRUE(planner.plan(m, f, uav).ok);
    // Unknown cells hopeless: they count nothing, and the A cells beside them neither.
    const UavPlan none = planner.plan(m, f, uav, nullptr, &hopeless);
    EXPECT_FALSE(none.ok);
    // Frontier cells left to the UGV: only the unknown cells' w_U gain is left.
    const UavPlan rest = planner.plan(m, f, uav, nullptr, nullptr, &left_to_ugv);
    ASSERT_TRUE(rest.ok);
    EXPECT_LE(rest.info_gain, 9 * 0.01 + 1e-12);
    // Unknown cells left to the UGV as well (its laser will see them): nothing is left.
    for (int y = 50; y < 53; ++y)
        for (int x = 50; x < 53; ++x) left_to_ugv[g.index(x, y)] = 1;
    EXPECT_FALSE(planner.plan(m, f, uav, nullptr, nullptr, &left_to_ugv).ok);
}

TEST(UavPlanner, NoDoubleCountingAlongAPath) {
    // Everything unknown: a primitive's gain is w_U x (distinct cells seen along its path),
    // which is less than the sum over its camera poses when footprints overlap.
    BeliefMap m(GridGeometry{200, 200, 0.1, 0, 0});
    FrontierMap f;
    f.recompute(m);
    UavPlannerParams p = paper_params();
    p.airspace_free = true;
    UavPlanner planner(p);
    const UavState start{{10, 10}, {0, 0}};
    const UavPlan plan = planner.plan(m, f, start);
    DepthCamera cam(p.camera);
    for (const Primitive& q : plan.tree) {
        if (q.trimmed != TrimReason::None || q.depth != 2) continue;
        std::vector<char> seen(m.geometry().size(), 0);
        std::vector<int> cells;
        cam.footprint_cells(m.geometry(), start.p, cells);
        for (int c : cells) seen[c] = 1;  // under the UAV already
        int distinct = 0;
        const Primitive& parent = plan.tree[q.parent];
        for (const Primitive* piece : {&parent, &q})
            for (int k = 1; k <= p.camera_samples; ++k) {
                cam.footprint_cells(m.geometry(), propagate(piece->start, piece->accel, p.tau_s * k / p.camera_samples).p, cells);
                for (int c : cells) distinct += !seen[c], seen[c] = 1;
            }
        ASSERT_NEAR(q.info_gain, 0.01 * distinct, 1e-9);
    }
}

namespace {
// A 20 m x 20 m map known free everywhere except the given unknown squares
// {x0, y0, x1, y1} (cells, x1 and y1 exclusive).
BeliefMap free_map_with_unknown(std::initializer_list<std::array<int, 4>> squares) {
    BeliefMap m(GridGeometry{200, 200, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Free);
    for (const auto& q : squares)
        for (int y = q[1]; y < q[3]; ++y)
            for (int x = q[0]; x < q[2]; ++x) m.set(g.index(x, y), CellState::Unknown);
    return m;
}
}  // namespace

TEST(UavPlanner, GainWeightsScaleTheGainOfEveryCell) {
    // Weights of 2 everywhere double every primitive's gain: the same primitive wins, with twice
    // the gain; a weight of 0 on the unknown block leaves nothing.
    const BeliefMap m = free_map_with_unknown({{50, 50, 60, 60}});
    const GridGeometry& g = m.geometry();
    FrontierMap f;
    f.recompute(m);
    UavPlannerParams p = paper_params();
    p.airspace_free = true;
    UavPlanner planner(p);
    const UavState uav{{4.1, 5.1}, {0, 0}};
    const UavPlan plain = planner.plan(m, f, uav);
    ASSERT_TRUE(plain.ok);
    ASSERT_EQ(plain.selector, UavSelector::Primitive);
    std::vector<float> twice(g.size(), 2.0f), none(g.size(), 0.0f);
    const UavPlan doubled = planner.plan(m, f, uav, nullptr, nullptr, nullptr, &twice);
    ASSERT_TRUE(doubled.ok);
    EXPECT_EQ(doubled.best, plain.best);
    EXPECT_NEAR(doubled.info_gain, 2.0 * plain.info_gain, 1e-9);
    EXPECT_FALSE(planner.plan(m, f, uav, nullptr, nullptr, nullptr, &none).ok);
}

TEST(UavPlanner, GlobalSelectorExactlyWhenNoPrimitiveScores) {
    // Known free everywhere near the UAV; a single unknown pocket far away: no primitive sees it.
    BeliefMap m = free_map_with_unknown({{180, 180, 184, 184}, {150, 20, 154, 24}});
    const GridGeometry& g = m.geometry();
    FrontierMap f;
    f.recompute(m);
    UavPlanner planner;
    const UavState uav{{2, 2}, {0, 0}};
    const UavPlan plan = planner.plan(m, f, uav);
    for (const Primitive& q : plan.tree) EXPECT_LE(q.score, 0.0);
    ASSERT_TRUE(plan.ok) << to_string(plan.failure);
    EXPECT_EQ(plan.selector, UavSelector::Global);
    // The formula: the frontier cell maximising hover gain / distance.
    DepthCamera cam;
    double best = 0;
    Vec2 expect{};
    std::vector<int> cells;
    for (int c : f.cells()) {
        const Vec2 q = g.center(c);
        cam.footprint_cells(g, q, cells);
        double gain = 0;
        for (int k : cells) gain += planner.cell_gain(m, f, k);
        const double s = gain / std::hypot(q.x - uav.p.x, q.y - uav.p.y);
        if (s > best) best = s, expect = q;
    }
    EXPECT_DOUBLE_EQ(plan.target.x, expect.x);
    EXPECT_DOUBLE_EQ(plan.target.y, expect.y);
    EXPECT_DOUBLE_EQ(plan.score, best);
    // With something to see nearby, a primitive wins.
    m.set(g.index(35, 35), CellState::Unknown);
    f.recompute(m);
    EXPECT_EQ(planner.plan(m, f, uav).selector, UavSelector::Primitive);
}

TEST(UavPlanner, RaisedCellsArePredictedSeenOnlyFromTheirTopsFootprint) {
    // The pocket of the test above, every cell flagged raised (expected 1 m tops): the global
    // selector's hover gains count a raised cell only within (2 - 1) tan 30 deg = 0.58 m of the
    // hover point (the formula, computed here cell by cell), so the best score falls; and no
    // primitive near a raised block gains more than with the flat footprint.
    BeliefMap m = free_map_with_unknown({{150, 20, 160, 30}});
    const GridGeometry& g = m.geometry();
    FrontierMap f;
    f.recompute(m);
    UavPlannerParams p;
    p.raised_top_m = 1.0;
    UavPlanner planner(p);
    std::vector<std::uint8_t> raised(static_cast<std::size_t>(g.size()), 0);
    for (int y = 20; y < 30; ++y)
        for (int x = 150; x < 160; ++x) raised[g.index(x, y)] = 1;
    const UavState far{{2, 2}, {0, 0}};
    const UavPlan flat = planner.plan(m, f, far);
    const UavPlan high = planner.plan(m, f, far, nullptr, nullptr, nullptr, nullptr, UavTargets::Any, &raised);
    ASSERT_TRUE(flat.ok && high.ok);
    ASSERT_EQ(high.selector, UavSelector::Global);
    DepthCamera cam(p.camera);
    double best = 0;
    std::vector<int> cells;
    for (int c : f.cells()) {
        const Vec2 q = g.center(c);
        cam.footprint_cells(g, q, cells);
        double gain = 0;
        for (int k : cells)
            if (!raised[k] || cam.surface_in_view(q, g.center(k), 1.0)) gain += planner.cell_gain(m, f, k);
        best = std::max(best, gain / std::hypot(q.x - far.p.x, q.y - far.p.y));
    }
    EXPECT_NEAR(high.score, best, 1e-9);
    EXPECT_LT(high.score, flat.score);
    // 1.5 m beside the block (nothing of it in view now): every primitive gains at most what it
    // gains with the flat footprint, and the best one less.
    const UavState beside{{13.5, 2.5}, {0, 0}};
    const UavPlan near_flat = planner.plan(m, f, beside);
    const UavPlan near_high = planner.plan(m, f, beside, nullptr, nullptr, nullptr, nullptr, UavTargets::Any, &raised);
    ASSERT_EQ(near_flat.tree.size(), near_high.tree.size());
    for (std::size_t k = 0; k < near_flat.tree.size(); ++k) EXPECT_LE(near_high.tree[k].info_gain, near_flat.tree[k].info_gain + 1e-12);
    ASSERT_GE(near_flat.best, 0);
    EXPECT_LT(near_high.tree[near_flat.best].info_gain, near_flat.tree[near_flat.best].info_gain);
}

TEST(UavPlanner, RectangleGainsEqualTheCellByCellCountBitForBit) {
    // UavPlannerParams::rectangle_gains against the count per cell, on random beliefs (unknown,
    // free and occupied cells), random gain weights and raised cells, from random states: every
    // primitive's gain, score and the plan are the same, bit for bit. The depth-3 tree with three
    // samples per primitive overlaps up to ten footprints on a path. Resolutions from 0.1 m (a
    // footprint row of 23 cells) to 0.03 m (77: more than the 64 bits of the rows' masks).
    Rng rng(7);
    const double resolutions[] = {0.1, 0.05, 0.036, 0.03};
    for (int trial = 0; trial < 16; ++trial) {
        const double res = resolutions[trial / 4];
        BeliefMap m(GridGeometry{static_cast<int>(12.0 / res), static_cast<int>(10.0 / res), res, 0, 0});
        const GridGeometry& g = m.geometry();
        std::vector<std::uint8_t> raised(static_cast<std::size_t>(g.size()), 0);
        std::vector<float> weights(static_cast<std::size_t>(g.size()), 1.0f);
        const double raised_share = trial % 3 == 0 ? 0.0 : 0.05 * (trial % 3);
        for (int i = 0; i < g.size(); ++i) {
            const double u = rng.uniform(0.0, 1.0);
            if (u < 0.35) m.set(i, CellState::Free);
            else if (u < 0.40) m.set(i, CellState::Occupied, 0.5f);
            if (m.state(i) == CellState::Unknown && rng.uniform(0.0, 1.0) < raised_share) raised[i] = 1;
            weights[i] = static_cast<float>(rng.uniform(1.0, 2.0));
        }
        FrontierMap f;
        f.recompute(m);
        UavPlannerParams p;
        p.airspace_free = true;
        p.depth = trial % 2 == 0 ? 2 : 3;
        p.accel_levels = trial % 2 == 0 ? 5 : 3;
        p.camera_samples = trial % 2 == 0 ? 2 : 3;
        const UavState uav{{rng.uniform(3.0, 9.0), rng.uniform(3.0, 7.0)}, {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)}};
        UavPlannerParams q = p;
        q.rectangle_gains = false;
        UavPlanner by_rectangle(p), by_cell(q);
        const std::vector<std::uint8_t>* r = raised_share > 0 ? &raised : nullptr;
        const UavPlan a = by_rectangle.plan(m, f, uav, nullptr, nullptr, nullptr, &weights, UavTargets::Any, r);
        const UavPlan b = by_cell.plan(m, f, uav, nullptr, nullptr, nullptr, &weights, UavTargets::Any, r);
        ASSERT_EQ(a.tree.size(), b.tree.size());
        double total = 0;
        for (std::size_t k = 0; k < a.tree.size(); ++k) {
            ASSERT_EQ(a.tree[k].info_gain, b.tree[k].info_gain) << trial << " " << k;
            ASSERT_EQ(a.tree[k].score, b.tree[k].score) << trial << " " << k;
            total += a.tree[k].info_gain;
        }
        EXPECT_GT(total, 0.0);
        EXPECT_EQ(a.best, b.best);
        EXPECT_EQ(a.selector, b.selector);
        EXPECT_EQ(a.target.x, b.target.x);
        EXPECT_EQ(a.target.y, b.target.y);
    }
}

TEST(UavPlanner, GlobalOnlyTakesTheGlobalTargetWhereAPrimitiveWouldWin) {
    // An unknown cell near the UAV (a primitive scores) and a pocket far away: Any takes the
    // primitive, GlobalOnly a global target (here the pocket's frontier).
    BeliefMap m = free_map_with_unknown({{150, 20, 154, 24}});
    const GridGeometry& g = m.geometry();
    m.set(g.index(35, 35), CellState::Unknown);
    FrontierMap f;
    f.recompute(m);
    UavPlanner planner;
    const UavState uav{{2, 2}, {0, 0}};
    EXPECT_EQ(planner.plan(m, f, uav).selector, UavSelector::Primitive);
    const UavPlan global = planner.plan(m, f, uav, nullptr, nullptr, nullptr, nullptr, UavTargets::GlobalOnly);
    ASSERT_TRUE(global.ok) << to_string(global.failure);
    EXPECT_EQ(global.selector, UavSelector::Global);
    EXPECT_LT(global.best, 0);
    EXPECT_FALSE(global.tree.empty());  // the tree is still grown and scored
    EXPECT_GT(global.target.x, 14.0);  // the pocket
    // Only the near cell unknown: GlobalOnly flies to a frontier cell beside it.
    m.set(g.index(150, 20), CellState::Free);
    for (int y = 20; y < 24; ++y)
        for (int x = 150; x < 154; ++x) m.set(g.index(x, y), CellState::Free);
    f.recompute(m);
    const UavPlan near = planner.plan(m, f, uav, nullptr, nullptr, nullptr, nullptr, UavTargets::GlobalOnly);
    ASSERT_TRUE(near.ok) << to_string(near.failure);
    EXPECT_EQ(near.selector, UavSelector::Global);
    EXPECT_LT(std::hypot(near.target.x - 3.55, near.target.y - 3.55), 0.15);
}

TEST(UavPlanner, GlobalRateFactorLeavesALeftoverCellForALargeUnknownArea) {
    // One unknown cell beside the UAV and a large unknown square far away: the paper's rule
    // takes the leftover cell; with global_rate_factor the far square wins when its gain per
    // second of flight is more than that many times the primitive's score, and not otherwise.
    const BeliefMap m = free_map_with_unknown({{35, 35, 36, 36}, {120, 120, 200, 200}});
    FrontierMap f;
    f.recompute(m);
    const UavState uav{{2, 2}, {0, 0}};
    UavPlannerParams p = paper_params();
    p.w_u = 0.15;
    UavPlanner paper(p);
    const UavPlan local = paper.plan(m, f, uav);
    ASSERT_TRUE(local.ok) << to_string(local.failure);
    EXPECT_EQ(local.selector, UavSelector::Primitive);
    p.global_rate_factor = 1.0;
    UavPlanner eager(p);
    const UavPlan global = eager.plan(m, f, uav);
    ASSERT_TRUE(global.ok) << to_string(global.failure);
    EXPECT_EQ(global.selector, UavSelector::Global);
    EXPECT_GT(global.target.x, 11.5);
    EXPECT_GT(global.target.y, 11.5);
    // The switch happens exactly where the ratio of the two rates lies.
    const double ratio = global.score * p.max_speed_mps / local.score;
    p.global_rate_factor = ratio * 1.01;
    EXPECT_EQ(UavPlanner(p).plan(m, f, uav).selector, UavSelector::Primitive);
    p.global_rate_factor = ratio * 0.99;
    EXPECT_EQ(UavPlanner(p).plan(m, f, uav).selector, UavSelector::Global);
    p.global_rate_factor = -1;
    EXPECT_THROW(UavPlanner{p}, std::exception);
}

// A 1 m x 1 m unknown pocket 4 m away and an 8 m x 8 m unknown square 17 m away, neither in
// reach of a primitive. Per metre the pocket's footprint gains most, so the paper's selector
// flies there. region_rate_targets counts the time to clear each region as well, and the
// square gains far more per second of flight and sweep: the target is on the square's edge.
TEST(UavPlanner, RegionRateTargetsPreferALargeRegionToANearPocket) {
    const BeliefMap m = free_map_with_unknown({{45, 45, 55, 55}, {120, 120, 200, 200}});
    FrontierMap f;
    f.recompute(m);
    const UavState uav{{2, 2}, {0, 0}};
    UavPlannerParams p = paper_params();
    p.w_u = 0.15;
    const UavPlan paper = UavPlanner(p).plan(m, f, uav);
    ASSERT_TRUE(paper.ok) << to_string(paper.failure);
    EXPECT_EQ(paper.selector, UavSelector::Global);
    EXPECT_LT(paper.target.x, 6.0);
    EXPECT_LT(paper.target.y, 6.0);
    p.region_rate_targets = true;
    const UavPlan region = UavPlanner(p).plan(m, f, uav);
    ASSERT_TRUE(region.ok) << to_string(region.failure);
    EXPECT_EQ(region.selector, UavSelector::Global);
    EXPECT_GT(region.target.x, 11.5);
    EXPECT_GT(region.target.y, 11.5);
    EXPECT_NEAR(region.score, region.info_gain / region.cost, 1e-12);
    EXPECT_LT(region.score, paper.score);
}

TEST(UavPlanner, NoPrimitiveOrRouteEntersANoFlyCell) {
    // A tall wall (2.5 m, above the flight altitude) with one gap; airspace not declared free.
    BeliefMap m(GridGeometry{120, 120, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Free);
    for (int y = 0; y < 120; ++y)
        if (y < 100 || y > 110) m.set(g.index(40, y), CellState::Occupied, 2.5f);
    for (int y = 30; y < 40; ++y)
        for (int x = 80; x < 90; ++x) m.set(g.index(x, y), CellState::Unknown);
    FrontierMap f;
    f.recompute(m);
    UavPlanner planner;
    const UavPlan plan = planner.plan(m, f, UavState{{3.0, 3.0}, {0.3, 0.0}});
    for (const Primitive& q : plan.tree) {
        if (q.trimmed != TrimReason::None) continue;
        for (int k = 0; k <= 20; ++k) {
            const Vec2 p = propagate(q.start, q.accel, planner.params().tau_s * k / 20).p;
            ASSERT_TRUE(planner.flyable(m, g.index(g.cell_at(p))));
        }
    }
    ASSERT_TRUE(plan.ok) << to_string(plan.failure);
    EXPECT_EQ(plan.selector, UavSelector::Global);
    for (std::size_t k = 1; k < plan.path.size(); ++k)
        for (double t = 0; t <= 1; t += 0.05) {
            const Vec2 a = plan.path[k - 1].p, b = plan.path[k].p;
            ASSERT_TRUE(planner.flyable(m, g.index(g.cell_at({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}))));
        }
}

}  // namespace coex

namespace coex {

TEST(UavPlanner, APrimitiveIsTrimmedForNoFlyExactlyWhenItsPathCrossesANoFlyCell) {
    // Scattered tall cells (above the flight altitude) around the UAV on a known map, at three
    // resolutions, from random states, airspace free or not: a primitive whose path (sampled
    // densely) runs through the middle of a no-fly cell is trimmed for it, and one whose path
    // keeps clear of every no-fly cell is not. Most paths pass over no such cell and are
    // accepted without a look at their cells (the window's counts), the rest sample theirs.
    Rng rng(11);
    int crossing = 0, clear = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const double res = trial % 3 == 0 ? 0.1 : trial % 3 == 1 ? 0.2 : 0.05;
        BeliefMap m(GridGeometry{static_cast<int>(12.0 / res), static_cast<int>(12.0 / res), res, 0, 0});
        const GridGeometry& g = m.geometry();
        for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Free);
        std::vector<std::uint8_t> tall(static_cast<std::size_t>(g.size()), 0);
        for (int k = 0; k < 40; ++k) {
            const int i = g.index(g.cell_at({rng.uniform(2.5, 9.5), rng.uniform(2.5, 9.5)}));
            m.set(i, CellState::Occupied, 2.5f);
            tall[static_cast<std::size_t>(i)] = 1;
        }
        FrontierMap f;
        f.recompute(m);
        UavPlannerParams p;
        p.airspace_free = trial % 2 == 0;
        UavPlanner planner(p);
        const UavState uav{{rng.uniform(5.0, 7.0), rng.uniform(5.0, 7.0)}, {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)}};
        if (!planner.flyable(m, g.index(g.cell_at(uav.p)))) continue;
        const UavPlan plan = planner.plan(m, f, uav);
        for (const Primitive& q : plan.tree) {
            if (q.trimmed == TrimReason::Speed || q.trimmed == TrimReason::LeavesMap) continue;
            // Without airspace_free a first primitive also needs room to stop (commit_s): only
            // its crossing is certain.
            const bool stop_too = !p.airspace_free && q.depth == 1;
            bool through = false, near = false;
            for (int k = 0; k <= 400; ++k) {
                const Vec2 x = propagate(q.start, q.accel, planner.params().tau_s * k / 400).p;
                const Cell c = g.cell_at(x);
                const Vec2 o = g.center(c);
                through = through || (tall[static_cast<std::size_t>(g.index(c))] && std::abs(x.x - o.x) < 0.25 * res && std::abs(x.y - o.y) < 0.25 * res);
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const Cell n{c.x + dx, c.y + dy};
                        if (!g.contains(n) || !tall[static_cast<std::size_t>(g.index(n))]) continue;
                        const Vec2 nc = g.center(n);
                        near = near || (std::abs(x.x - nc.x) < 0.55 * res && std::abs(x.y - nc.y) < 0.55 * res);
                    }
            }
            if (through) {
                ++crossing;
                EXPECT_EQ(q.trimmed, TrimReason::NoFly) << trial;
            } else if (!near && !stop_too) {
                ++clear;
                EXPECT_EQ(q.trimmed, TrimReason::None) << trial;
            }
        }
    }
    EXPECT_GT(crossing, 100);
    EXPECT_GT(clear, 1000);
}

TEST(UavPlanner, AGlobalTargetBehindANoFlyStripIsNotChosen) {
    // A tall wall (2.5 m) without a gap; a large unknown pocket beyond it, a small one on the
    // UAV's side. The global selector must pick the reachable pocket: the better one beyond the
    // wall has no route, and choosing it would fail at every plan.
    BeliefMap m(GridGeometry{120, 120, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Free);
    for (int y = 0; y < 120; ++y) m.set(g.index(40, y), CellState::Occupied, 2.5f);
    for (int y = 30; y < 60; ++y)
        for (int x = 70; x < 100; ++x) m.set(g.index(x, y), CellState::Unknown);
    for (int y = 100; y < 103; ++y)
        for (int x = 5; x < 8; ++x) m.set(g.index(x, y), CellState::Unknown);
    FrontierMap f;
    f.recompute(m);
    UavPlanner planner;
    const UavPlan plan = planner.plan(m, f, UavState{{1.0, 1.0}, {0.0, 0.0}});
    ASSERT_TRUE(plan.ok) << to_string(plan.failure);
    EXPECT_EQ(plan.selector, UavSelector::Global);
    EXPECT_LT(plan.target.x, 4.0);
    EXPECT_GT(plan.target.y, 9.0);
    // With only the pocket beyond the wall, there is nothing to explore from here.
    for (int y = 100; y < 103; ++y)
        for (int x = 5; x < 8; ++x) m.set(g.index(x, y), CellState::Free);
    f.recompute(m);
    const UavPlan none = planner.plan(m, f, UavState{{1.0, 1.0}, {0.0, 0.0}});
    EXPECT_FALSE(none.ok);
    EXPECT_EQ(none.failure, UavFailure::NothingToExplore);
}

// plan() reads only its window (UavPlanner::window: the known part grown by the tree's reach
// and a footprint's half extent): every footprint it scores lies inside, and a room known in a
// 20 m map and the same room in a 70 m map give the same plan, bit for bit (the tree, the global
// target, its gain and score).
TEST(UavPlanner, PlansTheSameWhateverTheMapBeyondItsWindow) {
    auto room = [](int size) {
        BeliefMap m(GridGeometry{size, size, 0.1, 0, 0});
        const GridGeometry& g = m.geometry();
        for (int y = 50; y < 150; ++y)
            for (int x = 50; x < 150; ++x) m.set(g.index(x, y), CellState::Free);
        for (int y = 70; y < 74; ++y)
            for (int x = 75; x < 80; ++x) m.set(g.index(x, y), CellState::Occupied, 1.0f);
        for (int y = 130; y < 134; ++y)
            for (int x = 62; x < 66; ++x) m.set(g.index(x, y), CellState::Unknown);  // a pocket
        return m;
    };
    const BeliefMap small = room(200), large = room(700);
    FrontierMap fs, fl;
    fs.recompute(small);
    fl.recompute(large);
    // In the room's middle nothing is in reach of the tree: a global target. Near the pocket and
    // the room's edge at full speed: the tree's widest reach (beyond the known part only over
    // free airspace).
    const std::array<UavState, 2> poses{UavState{{10.0, 10.0}, {0.0, 0.0}}, UavState{{5.6, 12.0}, {-1.4, 1.4}}};
    for (const bool airspace_free : {false, true})
        for (const UavState& uav : poses) {
            UavPlannerParams p;
            p.region_rate_targets = true;
            p.airspace_free = airspace_free;
            UavPlanner a(p), b(p);
            // Known cells 50..149 grown by ceil((1 s x (1.4 + 1.4) m/s + 2 m x tan 30 deg) / 0.1 m) + 2 = 42 cells.
            EXPECT_EQ(a.window(small, uav), (GridBox{8, 8, 192, 192}));
            EXPECT_EQ(b.window(large, uav), a.window(small, uav));
            const UavPlan pa = a.plan(small, fs, uav), pb = b.plan(large, fl, uav);
            ASSERT_TRUE(pa.ok);
            ASSERT_EQ(pa.tree.size(), pb.tree.size());
            for (std::size_t k = 0; k < pa.tree.size(); ++k) ASSERT_EQ(pa.tree[k].info_gain, pb.tree[k].info_gain) << k;
            if (uav.v.x == 0.0) {
                EXPECT_EQ(pa.selector, UavSelector::Global);
            }
            EXPECT_EQ(pa.selector, pb.selector);
            EXPECT_EQ(pa.best, pb.best);
            EXPECT_EQ(pa.score, pb.score);
            EXPECT_EQ(pa.info_gain, pb.info_gain);
            EXPECT_EQ(pa.target.x, pb.target.x);
            EXPECT_EQ(pa.target.y, pb.target.y);
            EXPECT_EQ(pa.path.size(), pb.path.size());
            // Every footprint scored lies in the window.
            const GridBox w = a.window(small, uav);
            const DepthCamera camera(CameraParams{p.altitude_m, p.camera.fov_x_deg, p.camera.fov_y_deg});
            auto inside = [&](Vec2 q) {
                int x0, x1, y0, y1;
                camera.footprint_range(small.geometry(), q, x0, x1, y0, y1);
                return w.contains(x0, y0) && w.contains(x1, y1);
            };
            int beyond_known = 0;
            for (const Primitive& q : pa.tree) {
                if (q.trimmed != TrimReason::None) continue;
                for (int k = 1; k <= p.camera_samples; ++k) {
                    const Vec2 at = propagate(q.start, q.accel, p.tau_s * k / p.camera_samples).p;
                    ASSERT_TRUE(inside(at));
                    beyond_known += at.x < 5.0;
                }
            }
            if (airspace_free && uav.v.x < 0) {
                EXPECT_GT(beyond_known, 0);
            }
            for (int i : fs.cells()) ASSERT_TRUE(inside(small.geometry().center(i)));
        }
}

// The flyable component kept between plans (note_changes) equals a fill anew at every plan,
// over a belief that grows and loses flyable cells, a window that grows and a UAV that moves:
// a tall wall appears across the room (the component splits), a gap opens in it, the known part
// grows beyond the first window.
TEST(UavPlanner, KeptFlyableComponentEqualsAFillAnew) {
    BeliefMap m(GridGeometry{300, 200, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    Rng rng(11);
    auto set = [&](std::vector<int>& changed, int x, int y, CellState st, float h = -1.0f) {
        if (g.contains(x, y) && m.set(g.index(x, y), st, h)) changed.push_back(g.index(x, y));
    };
    std::vector<int> changed;
    for (int y = 80; y < 120; ++y)
        for (int x = 100; x < 140; ++x) set(changed, x, y, CellState::Free);
    UavPlannerParams p;
    p.global_rate_factor = 3.0;  // the global selector (and its fill) at every plan
    for (const bool airspace_free : {false, true}) {
        p.airspace_free = airspace_free;
        UavPlanner kept(p);
        Vec2 uav{12.0, 10.0};
        for (int step = 0; step < 60; ++step) {
            changed.clear();
            // Grow the known part: a random block of free cells next to it, now and then a tall
            // wall segment (no-fly) or a low obstacle (flyable), and a gap in the wall later on.
            const GridBox k = m.known_box();
            const int bx = k.x0 - 6 + static_cast<int>(rng.uniform() * (k.x1 - k.x0 + 12));
            const int by = k.y0 - 6 + static_cast<int>(rng.uniform() * (k.y1 - k.y0 + 12));
            for (int y = by; y < by + 8; ++y)
                for (int x = bx; x < bx + 8; ++x) set(changed, x, y, CellState::Free);
            if (step == 20)
                for (int y = 0; y < 200; ++y) set(changed, 125, y, CellState::Occupied, 2.5f);
            if (step == 35)
                for (int y = 95; y < 100; ++y) set(changed, 125, y, CellState::Free);
            if (step % 7 == 3) set(changed, bx + 3, by + 3, CellState::Occupied, 0.5f);
            kept.note_changes(m, changed);
            if (step % 3 == 0) uav = {uav.x + (rng.uniform() - 0.5) * 2.0, uav.y + (rng.uniform() - 0.5) * 2.0};
            if (!kept.flyable(m, g.index(g.cell_at(uav)))) uav = {12.0, 10.0};
            FrontierMap f;
            f.recompute(m);
            const UavState s{uav, {0.0, 0.0}};
            UavPlanner fresh(p);
            const UavPlan a = kept.plan(m, f, s), b = fresh.plan(m, f, s);
            for (int i = 0; i < g.size(); ++i) ASSERT_EQ(kept.reached(i), fresh.reached(i)) << "step " << step << " cell " << i;
            EXPECT_EQ(a.target.x, b.target.x);
            EXPECT_EQ(a.target.y, b.target.y);
        }
    }
}

// The UAV planned from the only gap of a tall wall; the gap then turns no-fly (noted) and the UAV
// moves on: the kept component must not keep the room beyond the wall, which hung on that cell.
TEST(UavPlanner, KeptFlyableComponentDropsWhatHungOnTheOldStart) {
    BeliefMap m(GridGeometry{100, 60, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int y = 10; y < 50; ++y)
        for (int x = 10; x < 90; ++x) m.set(g.index(x, y), CellState::Free);
    for (int y = 10; y < 50; ++y)
        if (y != 30) m.set(g.index(50, y), CellState::Occupied, 2.5f);
    UavPlannerParams p;
    p.global_rate_factor = 3.0;
    UavPlanner kept(p);
    FrontierMap f;
    f.recompute(m);
    const Vec2 gap = g.center(g.index(50, 30));
    kept.plan(m, f, UavState{gap, {0.0, 0.0}});
    ASSERT_TRUE(kept.reached(g.index(80, 40)));
    std::vector<int> changed;
    if (m.set(g.index(50, 30), CellState::Occupied, 2.5f)) changed.push_back(g.index(50, 30));
    kept.note_changes(m, changed);
    f.recompute(m);
    const UavState inside{g.center(g.index(40, 30)), {0.0, 0.0}};
    kept.plan(m, f, inside);
    UavPlanner fresh(p);
    fresh.plan(m, f, inside);
    EXPECT_FALSE(fresh.reached(g.index(80, 40)));
    for (int i = 0; i < g.size(); ++i) ASSERT_EQ(kept.reached(i), fresh.reached(i)) << "cell " << i;
}

}  // namespace coex


namespace coex {

namespace {
// Known free cells for x < 2.5 m, unknown beyond (0.1 m cells, 10 m x 4 m); airspace not
// declared free.
BeliefMap known_up_to_2_5_m() {
    BeliefMap m(GridGeometry{100, 40, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < 25; ++x) m.set(g.index(x, y), CellState::Free);
    return m;
}
}  // namespace

TEST(UavPlanner, AStopIsFlyableWhenItEndsOverSeenCells) {
    const BeliefMap m = known_up_to_2_5_m();
    const UavPlanner planner;
    EXPECT_TRUE(planner.stop_flyable(m, UavState{{2.0, 2.0}, {1.0, 0.0}}, 2.0));   // 0.25 m: to 2.25 m
    EXPECT_FALSE(planner.stop_flyable(m, UavState{{2.0, 2.0}, {2.0, 0.0}}, 2.0));  // 1 m: to 3 m
    EXPECT_TRUE(planner.stop_flyable(m, UavState{{2.0, 2.0}, {-2.0, 0.0}}, 2.0));  // away from the unknown
    EXPECT_TRUE(planner.stop_flyable(m, UavState{{2.4, 2.0}, {0.0, 0.0}}, 2.0));
    EXPECT_FALSE(planner.stop_flyable(m, UavState{{2.6, 2.0}, {0.0, 0.0}}, 2.0));
    EXPECT_TRUE(planner.flyable_once_seen(m, m.geometry().index(30, 20)));
    EXPECT_FALSE(planner.flyable(m, m.geometry().index(30, 20)));
}

TEST(UavPlanner, WithACommitPrimitivesGoOnOverUnknownCellsOnlyWhereTheUavCanStillStopOverSeenOnes) {
    const BeliefMap m = known_up_to_2_5_m();
    const GridGeometry& g = m.geometry();
    FrontierMap f;
    f.recompute(m);
    const UavState uav{{1.8, 2.0}, {1.0, 0.0}};
    UavPlannerParams p;
    const UavPlan without = UavPlanner(p).plan(m, f, uav);
    p.commit_s = 0.6;
    UavPlanner planner(p);
    const UavPlan with = planner.plan(m, f, uav);
    ASSERT_TRUE(without.ok && with.ok);
    auto over = [&](const Primitive& q, double t0, double t1, auto&& ok) {
        for (int k = 0; k <= 40; ++k) {
            const Vec2 at = propagate(q.start, q.accel, t0 + (t1 - t0) * k / 40).p;
            if (!ok(g.index(g.cell_at(at)))) return false;
        }
        return true;
    };
    auto seen = [&](int i) { return planner.flyable(m, i); };
    auto once_seen = [&](int i) { return planner.flyable_once_seen(m, i); };
    for (const Primitive& q : without.tree) {
        if (q.trimmed == TrimReason::None) {
            EXPECT_TRUE(over(q, 0, p.tau_s, seen));
        }
    }
    bool some_over_unknown = false;
    for (const Primitive& q : with.tree) {
        if (q.trimmed != TrimReason::None) continue;
        EXPECT_TRUE(over(q, 0, p.tau_s, once_seen));
        if (q.depth == 1) {
            EXPECT_TRUE(over(q, 0, p.commit_s, seen));
            EXPECT_TRUE(planner.stop_flyable(m, propagate(q.start, q.accel, p.commit_s), p.max_accel_mps2));
        }
        some_over_unknown = some_over_unknown || !over(q, 0, p.tau_s, seen);
    }
    EXPECT_TRUE(some_over_unknown);
    // Straight on at 1 m/s, the UAV is at 2.4 m at the commit and needs 0.25 m to stop (at
    // 2 m/s^2): cut. Braking at 1 m/s^2, it is at 2.22 m at 0.4 m/s and stops at 2.26 m: kept.
    int straight = -1, braking = -1;
    for (int k = 0; k < static_cast<int>(with.tree.size()); ++k) {
        const Primitive& q = with.tree[static_cast<std::size_t>(k)];
        if (q.depth == 1 && q.accel.y == 0 && q.accel.x == 0) straight = k;
        if (q.depth == 1 && q.accel.y == 0 && q.accel.x == -1) braking = k;
    }
    ASSERT_TRUE(straight >= 0 && braking >= 0);
    EXPECT_EQ(with.tree[static_cast<std::size_t>(straight)].trimmed, TrimReason::NoFly);
    EXPECT_EQ(with.tree[static_cast<std::size_t>(braking)].trimmed, TrimReason::None);
    // Its kept paths reach beyond the seen cells; without the commit none does.
    auto furthest = [](const UavPlan& plan) {
        double x = 0;
        for (const Primitive& q : plan.tree)
            if (q.trimmed == TrimReason::None) x = std::max(x, q.end.p.x);
        return x;
    };
    EXPECT_LT(furthest(without), 2.5);
    EXPECT_GT(furthest(with), 2.7);
}

TEST(UavPlanner, ACommitLongerThanAPrimitiveIsRefused) {
    UavPlannerParams p;
    p.commit_s = p.tau_s + 0.1;
    EXPECT_THROW(UavPlanner{p}, std::exception);
}

}  // namespace coex
