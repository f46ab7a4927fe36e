// The observable reference (ugv_observable, uav_observable) on hand-made worlds.
#include "coexplore/sim/observable_set.hpp"

#include <gtest/gtest.h>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sim/simulator.hpp"

namespace coex {
namespace {

// A w x h world at 0.1 m, free, with a one-cell wall around it.
World box_world(int w, int h) {
    World world(GridGeometry{w, h, 0.1, 0.0, 0.0});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) world.set_obstacle(world.geometry().index(x, y), 1.0);
    return world;
}

void wall_x(World& w, int x, int y0, int y1, double height) {
    for (int y = y0; y <= y1; ++y) w.set_obstacle(w.geometry().index(x, y), height);
}

UgvReach laser_reach(double range_m) {
    UgvReach r;
    r.planning_radius_m = 0.45;
    r.laser = LaserParams{range_m, 1.0};
    return r;
}

TEST(ObservableSet, UgvSeesItsWholeOpenRoom) {
    const World w = box_world(60, 40);
    const std::vector<std::uint8_t> seen = ugv_observable(w, {{1.0, 1.0}}, laser_reach(10.0));
    // Every cell, the walls included (each is the end of some ray), but the four corners of
    // the wall, which a ray reaches only through another wall cell.
    EXPECT_EQ(count_set(seen), w.explorable_count() - 4);
    EXPECT_FALSE(seen[0]);
}

TEST(ObservableSet, UgvCellsAreTheSameOnOneThreadAndOnTwo) {
    // The maze (hundreds of poses: two threads) and a small room (too few poses: one), each
    // cast on one thread and on two: the same flags.
    const World maze = generate_world("maze", 2), room = box_world(30, 20);
    for (const auto& [w, start] : {std::pair{&maze, maze.start()}, std::pair{&room, Vec2{1.0, 1.0}}}) {
        UgvReach one;
        one.threads = 1;
        UgvReach two = one;
        two.threads = 2;
        const std::vector<std::uint8_t> a = ugv_observable(*w, {start}, one), b = ugv_observable(*w, {start}, two);
        EXPECT_EQ(a, b);
        EXPECT_GT(count_set(a), 100);
    }
    UgvReach bad;
    bad.threads = 3;
    EXPECT_THROW(ugv_observable(box_world(30, 20), {{1.0, 1.0}}, bad), std::exception);
}

TEST(ObservableSet, UgvDoesNotSeeASealedRoom) {
    // A wall at x = 30 splits the world; the right half is never seen, its face of the wall is.
    World w = box_world(60, 40);
    wall_x(w, 30, 0, 39, 1.0);
    const std::vector<std::uint8_t> seen = ugv_observable(w, {{1.0, 1.0}}, laser_reach(10.0));
    const GridGeometry& g = w.geometry();
    EXPECT_TRUE(seen[g.index(29, 20)]);
    EXPECT_TRUE(seen[g.index(30, 20)]);
    EXPECT_FALSE(seen[g.index(31, 20)]);
    EXPECT_EQ(count_set(seen), 31 * 40 - 4);  // the left half and its walls, corners aside
}

TEST(ObservableSet, UgvDoesNotPassADoorNarrowerThanItsPlanningDisk) {
    // A door of 0.5 m (5 cells) in the wall: the 0.45 m planning disk cannot pass it, but the
    // laser sees through it, up to its range.
    World w = box_world(100, 40);
    wall_x(w, 30, 0, 17, 1.0);
    wall_x(w, 30, 23, 39, 1.0);
    const GridGeometry& g = w.geometry();
    const std::vector<std::uint8_t> near = ugv_observable(w, {{1.0, 2.0}}, laser_reach(4.0));
    EXPECT_TRUE(near[g.index(33, 20)]);    // through the door, within range of the left room
    EXPECT_FALSE(near[g.index(90, 20)]);   // the far end of the right room: out of range
    const std::vector<std::uint8_t> far = ugv_observable(w, {{1.0, 2.0}}, laser_reach(12.0));
    EXPECT_TRUE(far[g.index(90, 20)]);     // the same cell seen through the door from further away
    EXPECT_FALSE(far[g.index(31, 2)]);     // but not a cell hidden behind the wall beside the door
}

TEST(ObservableSet, UgvThatCannotMoveStillSeesFromItsStart) {
    // A pocket with no room for the planning disk: the start alone is a pose.
    World w = box_world(7, 7);
    const std::vector<std::uint8_t> seen = ugv_observable(w, {{0.35, 0.35}}, laser_reach(5.0));
    EXPECT_EQ(count_set(seen), 49 - 4);
}

TEST(ObservableSet, UavSeesWhatItCanFlyOverAndTheFootprintAroundIt) {
    // A 2 m tall wall (above the 2 m altitude less the 0.2 m margin) splits the world; the UAV
    // sees 0.5 m beyond its last flyable column (footprint 1 m at 2 m altitude) but not further.
    World w = box_world(80, 40);
    wall_x(w, 40, 0, 39, 2.5);
    UavReach reach;
    reach.camera = CameraParams{2.0, fov_for_footprint_deg(1.0, 2.0), fov_for_footprint_deg(1.0, 2.0)};
    const std::vector<std::uint8_t> seen = uav_observable(w, {{1.0, 1.0}}, reach);
    const GridGeometry& g = w.geometry();
    EXPECT_TRUE(seen[g.index(39, 20)]);
    EXPECT_FALSE(seen[g.index(40, 20)]);  // above the camera
    EXPECT_TRUE(seen[g.index(44, 20)]);   // 0.5 m from the pose at x = 39
    EXPECT_FALSE(seen[g.index(45, 20)]);
    // A low obstacle (1 m) is flown over and its top is seen.
    World low = box_world(80, 40);
    wall_x(low, 40, 0, 39, 1.0);
    EXPECT_EQ(count_set(uav_observable(low, {{1.0, 1.0}}, reach)), low.explorable_count());
    // In all: columns 0-44 less the tall wall at 40, less the 1 m wall tops at x = 42-44 of the
    // bottom and top walls, which are seen only within (2 - 1) tan(fov / 2) = 0.25 m of a pose.
    EXPECT_EQ(count_set(seen), 44 * 40 - 6);
}

TEST(ObservableSet, UavSeesATallObstacleTopOnlyCloseBy) {
    // An obstacle 1.5 m tall seen from 2 m: (2 - 1.5) tan(30 deg) = 0.29 m, i.e. 2 cells.
    World w = box_world(40, 40);
    UavReach reach;
    reach.camera = CameraParams{2.0, 60.0, 60.0};
    reach.no_fly_margin_m = 0.2;  // 1.5 m is below 2 - 0.2: flyable, so a pose is right above it
    w.set_obstacle(w.geometry().index(20, 20), 1.5);
    EXPECT_TRUE(uav_observable(w, {{1.0, 1.0}}, reach)[w.geometry().index(20, 20)]);
    reach.no_fly_margin_m = 0.6;  // not flyable: the nearest poses are one cell away
    w.set_obstacle(w.geometry().index(20, 20), 1.5);
    EXPECT_TRUE(uav_observable(w, {{1.0, 1.0}}, reach)[w.geometry().index(20, 20)]);
    // Walled in by cells it cannot fly over, 3 cells thick: out of reach.
    for (int y = 17; y <= 23; ++y)
        for (int x = 17; x <= 23; ++x) w.set_obstacle(w.geometry().index(x, y), 1.5);
    EXPECT_FALSE(uav_observable(w, {{1.0, 1.0}}, reach)[w.geometry().index(20, 20)]);
}

TEST(ObservableSet, SimulatorReportsCoverageAgainstTheReference) {
    // A UGV alone in a room split by a sealed wall: progress stops near one half, coverage of
    // its observable set reaches 1.
    World w = box_world(60, 30);
    wall_x(w, 30, 0, 29, 1.0);
    w.set_start({1.0, 1.0});
    RunOptions o;
    o.mode = TeamMode::UgvOnly;
    o.config.sim.time_limit_s = 30;
    const RunResult r = run_exploration(w, o);
    EXPECT_GT(r.observable.ugv, 0);
    EXPECT_EQ(r.observable.team, r.observable.ugv);
    EXPECT_EQ(r.observable.uav, 0);
    ASSERT_FALSE(r.progress.empty());
    EXPECT_LT(r.final_progress, 0.6);
    // It ends as soon as the reference is observed, not when the planner runs out of targets.
    EXPECT_EQ(r.end_reason, EndReason::Explored);
    EXPECT_EQ(r.progress.back().coverage, 1.0);
    EXPECT_LT(r.sim_time_s, 30.0);
    EXPECT_EQ(r.progress.back().coverage, r.progress.back().coverage_ugv);
    for (std::size_t k = 1; k < r.progress.size(); ++k) ASSERT_GE(r.progress[k].coverage, r.progress[k - 1].coverage);
}

}  // namespace
}  // namespace coex
