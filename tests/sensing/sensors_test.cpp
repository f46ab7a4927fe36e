#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/sensing/laser_preview.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sensing/surface_heights.hpp"

namespace coex {

namespace {
World open_world(int n = 200) { return World(GridGeometry{n, n, 0.1, 0, 0}); }
// 12 m x 12 m with a wall, an edge of the explorable area, scattered pillars and the map's border.
World walled_world() {
    World w = open_world(120);
    const GridGeometry& g = w.geometry();
    for (int y = 20; y < 100; ++y) w.set_obstacle(g.index(70, y), 1.0);
    for (int x = 10; x < 40; ++x) w.set_outside(g.index(x, 90));
    for (int k = 0; k < 30; ++k) w.set_obstacle(g.index(20 + 3 * k % 50, 15 + 7 * k % 60), 0.5);
    return w;
}
}  // namespace

TEST(GridRay, SegmentThroughACornerTouchesTheCellsBesideIt) {
    // A 45-degree segment through grid corners: a point exactly on a corner belongs to all four
    // cells, so a blocked cell beside the corner makes the segment not clear (the corridor's
    // samples on that corner would fall into it).
    const GridGeometry g{10, 10, 0.1, 0, 0};
    const int blocked = g.index(3, 2);  // beside the corner (0.3, 0.3) on the diagonal
    auto ok = [&](int i) { return i != blocked; };
    EXPECT_FALSE(segment_clear(g, {0.15, 0.15}, {0.75, 0.75}, ok));
    EXPECT_TRUE(segment_clear(g, {0.15, 0.25}, {0.75, 0.85}, ok));  // the same slope off the corners
    // The laser's traversal is unchanged: it steps into one cell at a corner.
    int visited = 0;
    traverse_segment(g, {0.15, 0.15}, {0.75, 0.75}, [&](Cell, double) { return ++visited > 0; });
    EXPECT_EQ(visited, 13);
}

TEST(Laser, CoverageInTheOpenIsTheDiskOfItsRange) {
    const World w = open_world();
    LaserScanner laser;
    const Observation obs = laser.scan(w, {10.0, 10.0});
    const double area = static_cast<double>(obs.size()) * 0.01;
    EXPECT_NEAR(area, std::numbers::pi * 36.0, 0.05 * std::numbers::pi * 36.0);
    for (const auto& o : obs) EXPECT_EQ(o.state, CellState::Free);
}

TEST(Laser, DoesNotSeeThroughWalls) {
    World w = open_world();
    const GridGeometry& g = w.geometry();
    for (int y = 0; y < 200; ++y) w.set_obstacle(g.index(120, y), 1.0);  // wall at x = 12.0..12.1 m
    LaserScanner laser;
    const Observation obs = laser.scan(w, {10.0, 10.0});
    int wall_seen = 0;
    for (const auto& o : obs) {
        const Cell c = g.cell_of_index(o.index);
        ASSERT_LE(c.x, 120) << "a cell behind the wall was observed";
        if (c.x == 120) {
            EXPECT_EQ(o.state, CellState::Occupied);
            ++wall_seen;
        }
    }
    EXPECT_GT(wall_seen, 50);
}

bool same_observation(const Observation& a, const Observation& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].index != b[k].index || a[k].state != b[k].state || a[k].height_m != b[k].height_m) return false;
    return true;
}

TEST(Laser, RangesGiveBackTheScanCellForCell) {
    // The scan as a LaserScan carries it (float ranges, a return flag) observes exactly the
    // cells of the scan, in its order: walls, an edge of the explorable area, the map's border,
    // and poses on cell corners and edges, where the rays graze cells.
    const World w = walled_world();
    const GridGeometry& g = w.geometry();
    LaserScanner laser, mapper;
    int poses = 0, returns = 0, free_rays = 0;
    for (const Vec2 p : {Vec2{6.013, 6.021}, Vec2{5.05, 3.05}, Vec2{6.85, 6.1}, Vec2{0.35, 11.65}, Vec2{3.3, 8.7}, Vec2{1.0, 1.0}}) {
        ASSERT_TRUE(w.is_free(g.index(g.cell_at(p)))) << p.x << ", " << p.y;
        ++poses;
        const Observation direct = laser.scan(w, p);
        const LaserRanges r = laser.ranges(w, p);
        ASSERT_EQ(static_cast<int>(r.range_m.size()), laser.rays());
        EXPECT_TRUE(same_observation(mapper.observe_ranges(g, p, r), direct)) << "at " << p.x << ", " << p.y;
        returns += static_cast<int>(std::count(r.obstacle.begin(), r.obstacle.end(), 1));
        free_rays += static_cast<int>(std::count_if(r.range_m.begin(), r.range_m.end(), [](float v) { return std::isinf(v); }));
    }
    EXPECT_EQ(poses, 6);
    EXPECT_GT(returns, 100);
    EXPECT_GT(free_rays, 100);
    EXPECT_THROW(mapper.observe_ranges(g, {6, 6}, LaserRanges{{1.0f}, {0}}), InputError);
}

TEST(Laser, TwoThreadsGiveTheCellsOfOneInTheSameOrder) {
    // The rays in chunks on a worker and here, merged: the same cells, states and order as one
    // thread casting them all, also when a scan follows another of the same scanner (the
    // marks of the chunks are per scan), with walls, an edge and the map's border in view.
    const World w = walled_world();
    WorkerThread worker;
    LaserScanner one, two;
    std::size_t cells = 0;
    for (int round = 0; round < 2; ++round)
        for (const Vec2 p : {Vec2{6.013, 6.021}, Vec2{5.05, 3.05}, Vec2{6.85, 6.1}, Vec2{0.35, 11.65}, Vec2{1.0, 1.0}}) {
            const Observation a = one.scan(w, p), b = two.scan(w, p, &worker);
            EXPECT_TRUE(same_observation(a, b)) << "at " << p.x << ", " << p.y;
            cells += a.size();
        }
    EXPECT_GT(cells, 10u * 2000u);  // the scans are not trivial
}

TEST(Laser, WorkBeforeTheRaysRunsOnceOnTheCallingThread) {
    // The caller's work given to a scan (the simulator's camera captures) runs once, on the
    // calling thread, with a worker and without, and the scan is the same.
    const World w = walled_world();
    WorkerThread worker;
    LaserScanner one, two;
    // Five scans with the worker: a scan that handed the work to it would show in most of them.
    for (WorkerThread* on : {static_cast<WorkerThread*>(nullptr), &worker, &worker, &worker, &worker, &worker}) {
        int runs = 0;
        std::thread::id ran_on;
        if (on) {  // spinning (for 10 ms after a wake), so that it would take at once what it is handed
            on->wake();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        const Observation b = two.scan(w, {6.013, 6.021}, on, [&] {
            ++runs;
            ran_on = std::this_thread::get_id();
            std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the worker's rays meanwhile
        });
        EXPECT_EQ(runs, 1);
        EXPECT_EQ(ran_on, std::this_thread::get_id());
        EXPECT_TRUE(same_observation(one.scan(w, {6.013, 6.021}), b));
    }
}

TEST(LaserPreview, RaysStopAtKnownObstaclesAndAfterTheirShareOfUnknownSpace) {
    // Known free for x < 12 m, a wall at x = 12.0..12.1 m for y < 8 m, unknown beyond x = 12 m.
    BeliefMap m(GridGeometry{200, 200, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 120; ++x) m.set(g.index(x, y), CellState::Free);
    for (int y = 0; y < 80; ++y) m.set(g.index(120, y), CellState::Occupied);
    std::vector<std::uint8_t> seen(g.size(), 0);
    seen[g.index(0, 0)] = 1;  // flags already set stay set
    preview_laser_view(m, {{10.0, 10.0}}, LaserPreviewParams{6.0, 720, 1.0}, seen);
    EXPECT_TRUE(seen[g.index(0, 0)]);
    EXPECT_TRUE(seen[g.index(100, 150)]);   // free, 5 m away
    EXPECT_FALSE(seen[g.index(100, 165)]);  // 6.5 m away: beyond the range
    EXPECT_FALSE(seen[g.index(120, 70)]);   // the wall itself (the laser has seen it already)
    for (int y = 0; y < 70; ++y)
        for (int x = 121; x < 200; ++x) ASSERT_FALSE(seen[g.index(x, y)]) << "behind the wall: " << x << ", " << y;
    // Above the wall the rays go on into unknown space, for 1 m of it (10 cells along the ray).
    EXPECT_TRUE(seen[g.index(125, 100)]);   // 0.5 m into the unknown, straight ahead
    EXPECT_FALSE(seen[g.index(135, 100)]);  // 1.5 m into it
    // A second pose extends the view; flags are only ever set.
    preview_laser_view(m, {{10.0, 10.0}, {13.0, 10.0}}, LaserPreviewParams{6.0, 720, 1.0}, seen);
    EXPECT_TRUE(seen[g.index(135, 100)]);
    // The range is to the cell centre, as the laser's: the ray that ends on the edge of cell
    // (110, 100) does not mark it.
    std::vector<std::uint8_t> ring(g.size(), 0);
    preview_laser_view(m, {{5.0, 10.0}}, LaserPreviewParams{6.0, 720, 1.0}, ring);
    EXPECT_TRUE(ring[g.index(109, 100)]);   // centre 5.95 m away
    EXPECT_FALSE(ring[g.index(110, 100)]);  // centre 6.05 m away
}

TEST(Laser, NeverSeesObstacleInteriors) {
    World w = open_world();
    const GridGeometry& g = w.geometry();
    for (int y = 90; y < 110; ++y)
        for (int x = 110; x < 130; ++x) w.set_obstacle(g.index(x, y), 1.0);
    LaserScanner laser;
    for (const auto& o : laser.scan(w, {9.0, 10.0})) {
        const Cell c = g.cell_of_index(o.index);
        ASSERT_FALSE(c.x > 110 && c.x < 129 && c.y > 90 && c.y < 109);
    }
}

TEST(Camera, FootprintAt2mAnd60DegreesIs533SquareMetres) {
    const World w = open_world();
    DepthCamera camera;
    EXPECT_NEAR(camera.params().footprint_x_m(), 2.309, 1e-3);
    // Cells are seen when their centres fall in the footprint, so a single pose is quantised to
    // whole cells; the area is the mean over sub-cell offsets of the pose.
    double total = 0.0;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) total += static_cast<double>(camera.capture(w, {10.0 + 0.01 * i, 10.0 + 0.01 * j}).size());
    EXPECT_NEAR(total / 100.0 * 0.01, 5.33, 0.05 * 5.33);
    const double single = static_cast<double>(camera.capture(w, {10.0, 10.0}).size()) * 0.01;
    EXPECT_NEAR(single, 5.33, 0.09 * 5.33) << "one pose: within one cell row per side";
}

TEST(Camera, FootprintRangeIsTheBoxOfTheFootprintCells) {
    // The UAV's global selector sums gains over footprint_range with a summed-area table; it must
    // be exactly the cells footprint_cells lists, also where the footprint is cut by the border.
    const GridGeometry g{200, 150, 0.1, -1.0, 2.0};
    DepthCamera camera;
    std::vector<int> cells;
    for (const Vec2 p : {Vec2{5.0, 9.0}, Vec2{-0.95, 2.1}, Vec2{18.9, 16.9}, Vec2{7.33, 2.0}, Vec2{-3.0, 8.0}}) {
        camera.footprint_cells(g, p, cells);
        int x0, x1, y0, y1;
        camera.footprint_range(g, p, x0, x1, y0, y1);
        std::vector<int> box;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) box.push_back(g.index(x, y));
        EXPECT_EQ(box, cells) << p.x << ", " << p.y;
    }
    camera.footprint_cells(g, {-3.0, 8.0}, cells);
    EXPECT_TRUE(cells.empty()) << "a pose 2 m off the map sees none of it";
}

TEST(SurfaceHeights, UnknownCellsTakeTheTallestObstacleBesideThem) {
    BeliefMap b(GridGeometry{20, 20, 0.1, 0, 0});
    const GridGeometry& g = b.geometry();
    b.set(g.index(5, 5), CellState::Free);
    b.set(g.index(10, 10), CellState::Occupied, 1.8f);  // top seen by the camera
    b.set(g.index(12, 10), CellState::Occupied);        // side seen by the laser only
    std::vector<float> z;
    expected_surface_heights(b, 1.0f, z);
    EXPECT_FLOAT_EQ(z[g.index(5, 5)], 0.0f);
    EXPECT_FLOAT_EQ(z[g.index(10, 10)], 1.8f);
    EXPECT_FLOAT_EQ(z[g.index(12, 10)], 1.0f);
    EXPECT_FLOAT_EQ(z[g.index(11, 11)], 1.8f) << "beside both: the taller";
    EXPECT_FLOAT_EQ(z[g.index(13, 9)], 1.0f);
    EXPECT_FLOAT_EQ(z[g.index(2, 2)], 0.0f) << "unknown, no obstacle beside it: ground";
}

TEST(Camera, PredictedCellsAreWhatItCapturesOfAKnownTop) {
    // Above a wide 1.5 m block whose heights are known, the prediction is exactly what the
    // camera captures: the top within 0.5 tan 30 deg = 0.29 m, not the 1.15 m of the ground.
    World w = open_world();
    const GridGeometry& g = w.geometry();
    BeliefMap b(g);
    for (int y = 80; y < 120; ++y)
        for (int x = 80; x < 120; ++x) {
            w.set_obstacle(g.index(x, y), 1.5);
            b.set(g.index(x, y), CellState::Occupied, 1.5f);
        }
    std::vector<float> z;
    expected_surface_heights(b, 1.0f, z);
    DepthCamera camera;
    for (const Vec2 p : {Vec2{10.0, 10.0}, Vec2{10.03, 9.91}}) {
        std::vector<int> predicted, flat, captured;
        camera.predicted_cells(g, p, z.data(), predicted);
        camera.footprint_cells(g, p, flat);
        for (const auto& o : camera.capture(w, p)) captured.push_back(o.index);
        std::sort(captured.begin(), captured.end());
        std::sort(predicted.begin(), predicted.end());
        EXPECT_EQ(predicted, captured);
        EXPECT_LT(predicted.size() * 10, flat.size()) << "a top 0.5 m below is seen in a strip a quarter as wide";
    }
}

TEST(Camera, SeesObstacleTopsWithHeightsAndNotWhatTheyHide) {
    World w = open_world();
    const GridGeometry& g = w.geometry();
    // A 1.2 m block just east of the camera: its top near the camera is in view (the frustum at
    // 1.2 m is 0.46 m wide each side), and it hides ground cells behind it near the footprint edge.
    for (int y = 95; y < 105; ++y)
        for (int x = 102; x < 106; ++x) w.set_obstacle(g.index(x, y), 1.2);
    DepthCamera camera;
    const Observation obs = camera.capture(w, {10.0, 10.0});
    bool saw_top = false, saw_behind = false;
    for (const auto& o : obs) {
        const Cell c = g.cell_of_index(o.index);
        if (w.is_obstacle(o.index)) {
            EXPECT_EQ(o.state, CellState::Occupied);
            EXPECT_FLOAT_EQ(o.height_m, 1.2f);
            saw_top = true;
        }
        if (c.y >= 97 && c.y < 103 && c.x >= 108) saw_behind = true;
    }
    EXPECT_TRUE(saw_top);
    EXPECT_FALSE(saw_behind) << "ground behind a 1.2 m obstacle seen from 2 m";
    // Without the obstacle those cells are in view.
    const Observation open = camera.capture(open_world(), {10.0, 10.0});
    bool in_view = false;
    for (const auto& o : open) {
        const Cell c = g.cell_of_index(o.index);
        if (c.y >= 97 && c.y < 103 && c.x >= 108) in_view = true;
    }
    EXPECT_TRUE(in_view);
}

TEST(Camera, FieldOfViewForAFootprint) {
    const CameraParams p{2.0, fov_for_footprint_deg(2.0, 2.0), 60};
    EXPECT_NEAR(p.footprint_x_m(), 2.0, 1e-12);
}

}  // namespace coex
