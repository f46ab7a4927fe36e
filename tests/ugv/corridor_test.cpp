#include "coexplore/ugv/corridor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/ugv/field_bench.hpp"
#include "coexplore/ugv/ugv_planner.hpp"

namespace coex {

namespace {

// An L-shaped free corridor 1.2 m wide: along y in [1, 2.2] for x in [1, 10], then up along
// x in [8.8, 10] to y = 10; everything else is blocked.
bool l_free(const GridGeometry& g, int i) {
    const Vec2 c = g.center(i);
    const bool leg1 = c.x > 1.0 && c.x < 10.0 && c.y > 1.0 && c.y < 2.2;
    const bool leg2 = c.x > 8.8 && c.x < 10.0 && c.y > 1.0 && c.y < 10.0;
    return leg1 || leg2;
}

// The path lies in the union of the boxes, the boxes hold only free cells, consecutive ones connect.
void expect_valid_corridor(const GridGeometry& g, const std::function<bool(int)>& free, const std::vector<Vec2>& path,
                           const std::vector<Box>& boxes) {
    ASSERT_FALSE(boxes.empty());
    for (std::size_t k = 1; k < boxes.size(); ++k) EXPECT_TRUE(boxes[k - 1].connects(boxes[k])) << k;
    EXPECT_TRUE(boxes.front().contains(path.front()));
    EXPECT_TRUE(boxes.back().contains(path.back()));
    for (std::size_t k = 1; k < path.size(); ++k)
        for (double t = 0; t <= 1.0; t += 0.01) {
            const Vec2 p{path[k - 1].x + t * (path[k].x - path[k - 1].x), path[k - 1].y + t * (path[k].y - path[k - 1].y)};
            bool inside = false;
            for (const Box& b : boxes) inside = inside || b.contains(p);
            ASSERT_TRUE(inside) << p.x << ", " << p.y;
        }
    for (const Box& b : boxes)
        for (double y = b.ymin + 0.05; y < b.ymax; y += 0.1)
            for (double x = b.xmin + 0.05; x < b.xmax; x += 0.1) ASSERT_TRUE(free(g.index(g.cell_at({x, y}))));
}

}  // namespace

TEST(Corridor, CornerIsCoveredByFewSafeBoxesWithATrajectory) {
    const GridGeometry g{120, 120, 0.1, 0, 0};
    auto free = [&](int i) { return l_free(g, i); };
    // A path that cuts the corner diagonally, as the line-of-sight shortcut does.
    const std::vector<Vec2> path{{1.5, 1.6}, {8.5, 1.6}, {9.4, 2.5}, {9.4, 9.5}};
    const std::vector<Box> boxes = build_corridor(g, free, path);
    expect_valid_corridor(g, free, path, boxes);
    // Boxes are at most 4 m long, so the two legs need 8.
    EXPECT_LE(boxes.size(), 8u);
    // A trajectory exists over it.
    const BernsteinResult r = plan_bernstein_trajectory(boxes, path.front(), {0, 0}, {0, 0}, path.back());
    ASSERT_TRUE(r.ok) << r.failure;
}

TEST(Corridor, PruningRedundantBoxesKeepsTheCorridorValidAndRemovesSomeOnTheMaze) {
    // A UGV exploring the maze: at each plan, the pruned corridor is valid and never longer than
    // the unpruned one, and over the run pruning removes boxes.
    const World w = generate_world("maze", 1);
    BeliefMap m = BeliefMap::for_world(w);
    FrontierMap f;
    f.recompute(m);
    LaserScanner laser;
    UgvPlannerParams params;
    params.radius_m = 0.45;  // as the simulator plans: radius plus safety margin
    UgvPlanner planner(params);
    Vec2 ugv = w.start();
    std::size_t pruned_total = 0, raw_total = 0;
    for (int k = 0; k < 20; ++k) {
        f.update(m, m.integrate(laser.scan(w, ugv), Observer::Ugv));
        const UgvPlan plan = planner.plan(m, f, ugv);
        ASSERT_TRUE(plan.reached_frontier) << to_string(plan.failure);
        auto free = [&](int i) { return planner.traversable(i); };
        CorridorParams raw_params;
        raw_params.prune_redundant = false;
        const std::vector<Box> raw = build_corridor(w.geometry(), free, plan.path, raw_params);
        expect_valid_corridor(w.geometry(), free, plan.path, raw);
        expect_valid_corridor(w.geometry(), free, plan.path, plan.corridor);
        EXPECT_LE(plan.corridor.size(), raw.size());
        pruned_total += plan.corridor.size();
        raw_total += raw.size();
        ugv = advance_along(plan.path, 1.5);
    }
    EXPECT_LT(pruned_total, raw_total);
}

TEST(UgvPlanner, PlansItsWayOutOfTheSafetyMarginOfAnObstacleSeenLate) {
    // The UGV stands 0.35 m from an obstacle: outside the planning configuration space
    // (radius 0.45 m) though its body (0.3 m) is clear. The plan must lead out, with a first box
    // of its own cell and the next one, and a corridor through traversable cells after that.
    World w(GridGeometry{100, 100, 0.1, 0, 0});
    w.set_obstacle(w.geometry().index(24, 50), 1.0);
    const Vec2 ugv{2.05, 5.05};
    BeliefMap m = BeliefMap::for_world(w);
    m.integrate(LaserScanner().scan(w, ugv), Observer::Ugv);
    FrontierMap f;
    f.recompute(m);
    UgvPlannerParams params;
    params.radius_m = 0.45;
    UgvPlanner planner(params);
    const UgvPlan plan = planner.plan(m, f, ugv);
    const GridGeometry& g = w.geometry();
    ASSERT_FALSE(planner.traversable(g.index(g.cell_at(ugv))));
    ASSERT_TRUE(plan.reached_frontier) << to_string(plan.failure);
    ASSERT_GE(plan.corridor.size(), 2u);
    EXPECT_TRUE(plan.corridor.front().contains(ugv));
    for (std::size_t k = 1; k < plan.corridor.size(); ++k) {
        EXPECT_TRUE(plan.corridor[k - 1].connects(plan.corridor[k]));
        const Box& b = plan.corridor[k];
        for (double y = b.ymin + 0.05; y < b.ymax; y += 0.1)
            for (double x = b.xmin + 0.05; x < b.xmax; x += 0.1) ASSERT_TRUE(planner.traversable(g.index(g.cell_at({x, y}))));
    }
    const BernsteinResult r = plan_bernstein_trajectory(plan.corridor, ugv, {0, 0}, {0, 0}, plan.path.back());
    EXPECT_TRUE(r.ok) << r.failure;
}

TEST(Bernstein, StartAtTheSpeedLimitStillAcceleratingByARoundingErrorIsFeasible) {
    // A UGV cruising at the per-axis limit 1 / sqrt 2 with a tiny positive acceleration (what
    // evaluating the previous trajectory gives): the first two velocity control points are fixed
    // by that state, so they must not be bounded.
    const double vmax = 1.0 / std::sqrt(2.0);
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 8, 1}, {7, 0, 12, 1}, {11, 0, 16, 1}, {15, 0, 20, 1}};
    BernsteinParams p;  // one piece per box, the allocation at 0.6 of the limits: feasible at once
    p.allocation_fraction = 0.6;
    p.max_piece_duration_s = 0.0;
    const BernsteinResult r = plan_bernstein_trajectory(boxes, {1, 0.5}, {vmax - 2e-6, 0}, {6e-5, 0}, {18, 0.5}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_EQ(r.retries, 0);
}

}  // namespace coex
