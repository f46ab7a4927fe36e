#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "coexplore/sensing/grid_ray.hpp"

namespace coex {

namespace {

// The test LaserDisk replaces, written out as walk_laser_ray_entries made it for every cell.
bool within_range(const GridGeometry& g, Vec2 p, double range_m, int x, int y) {
    if (!g.contains(x, y)) return false;
    const Vec2 c = g.center(Cell{x, y});
    const double dx = c.x - p.x, dy = c.y - p.y;
    const double range2 = (range_m + 1e-9) * (range_m + 1e-9);
    return !(dx * dx + dy * dy > range2);
}

// Every cell of the grid and a margin around it: inside() must equal the distance test.
int count_disagreements(const GridGeometry& g, const LaserDisk& disk, Vec2 p, double range_m) {
    int bad = 0;
    for (int y = -3; y < g.height + 3; ++y)
        for (int x = -3; x < g.width + 3; ++x)
            if (disk.inside(x, y) != within_range(g, p, range_m, x, y)) ++bad;
    return bad;
}

}  // namespace

TEST(LaserDisk, InsideIsTheDistanceTestForEveryCell) {
    // Random grids (resolutions, origins off zero), positions inside, on cell edges and
    // corners, at centres, near and beyond the grid's border, and ranges from below one cell
    // to more than the grid: an interval end off by one column shows as a disagreement.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double resolutions[] = {0.02, 0.05, 0.1, 0.3};
    int cases = 0;
    for (double res : resolutions)
        for (int trial = 0; trial < 40; ++trial) {
            const int w = 5 + static_cast<int>(u(rng) * 60), h = 5 + static_cast<int>(u(rng) * 60);
            const GridGeometry g{w, h, res, -3.7 + u(rng), 1.3 - u(rng)};
            double px = g.origin_x_m + (u(rng) * 1.4 - 0.2) * w * res, py = g.origin_y_m + (u(rng) * 1.4 - 0.2) * h * res;
            if (trial % 4 == 1) {  // on a cell edge and corner
                px = g.origin_x_m + std::round((px - g.origin_x_m) / res) * res;
                py = g.origin_y_m + std::round((py - g.origin_y_m) / res) * res;
            } else if (trial % 4 == 2) {  // at a cell centre
                const Cell c = g.cell_at({px, py});
                px = g.center(c).x;
                py = g.center(c).y;
            }
            double range = res * (0.3 + u(rng) * 40);
            if (trial % 5 == 3) range = res * std::round(range / res);  // a whole number of cells
            const LaserDisk disk(g, {px, py}, range);
            EXPECT_EQ(count_disagreements(g, disk, {px, py}, range), 0) << "res " << res << " p " << px << "," << py << " range " << range;
            ++cases;
        }
    EXPECT_EQ(cases, 160);
}

TEST(LaserDisk, ResetGivesTheSameCellsAsANewDisk) {
    const GridGeometry g{40, 30, 0.1, 0, 0};
    LaserDisk disk(g, {3.0, 2.0}, 6.0);  // most of the grid
    disk.reset(g, {0.05, 0.05}, 0.25);   // then a small disk in a corner
    EXPECT_EQ(count_disagreements(g, disk, {0.05, 0.05}, 0.25), 0);
    EXPECT_TRUE(disk.inside(0, 0));
    EXPECT_TRUE(disk.inside(2, 0));
    EXPECT_FALSE(disk.inside(3, 0));
    EXPECT_FALSE(disk.inside(-1, 0));
    disk.reset(g, {-50.0, -50.0}, 6.0);  // far outside the grid: no cell
    EXPECT_EQ(count_disagreements(g, disk, {-50.0, -50.0}, 6.0), 0);
    EXPECT_FALSE(disk.inside(0, 0));
}

TEST(LaserDisk, RaysWalkTheCellsOfTheSegmentUntilTheRange) {
    // A ray's cells and entries are those traverse_segment gives, up to the first cell out of
    // the grid or out of range: compared with that walk written out, bit for bit, for fans of
    // rays (the axes and diagonals among them) from poses inside, at a cell centre, on a cell
    // corner (rays through corners: the x-or-y tie), at the border and outside the grid.
    const GridGeometry g{50, 40, 0.1, 0.3, -0.2};
    int rays = 0;
    for (const int n : {720, 240, 7})
        for (const Vec2 p : {Vec2{2.8, 1.8}, Vec2{0.35, -0.15}, Vec2{4.0, 0.6}, Vec2{0.3 + 1.55, -0.2 + 2.05}, Vec2{0.3 + 2.0, -0.2 + 1.0},
                             Vec2{0.31, 3.79}, Vec2{-1.0, 1.0}})
            for (const double range : {2.5, 6.0, 0.1}) {
                const LaserDisk disk(g, p, range);
                for (const Vec2& d : ray_fan(n)) {
                    std::vector<std::pair<int, double>> got, expected;
                    walk_laser_ray_entries(g, disk, d, [&](int i, double entry) {
                        got.emplace_back(i, entry);
                        return true;
                    });
                    traverse_segment(g, p, {p.x + range * d.x, p.y + range * d.y}, [&](Cell c, double t) {
                        if (!within_range(g, p, range, c.x, c.y)) return false;
                        expected.emplace_back(g.index(c), t * range);
                        return true;
                    });
                    ASSERT_EQ(got, expected) << "p " << p.x << "," << p.y << " range " << range;
                    ++rays;
                }
            }
    EXPECT_EQ(rays, (720 + 240 + 7) * 7 * 3);
    // walk_laser_ray stops where its visit says so.
    const LaserDisk disk(g, {2.8, 1.8}, 2.5);
    int visited = 0;
    walk_laser_ray(g, disk, {1.0, 0.0}, [&](int) { return ++visited < 4; });
    EXPECT_EQ(visited, 4);
}

}  // namespace coex
