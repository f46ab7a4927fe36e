// What the unknown cells of a map file become in the ground truth (UnknownCells), on hand-made
// grids: speckle, thin streaks, enclosed blobs, the exterior, and the wall at its edge.
#include "coexplore/map/unknown_cells.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "coexplore/map/ros_map.hpp"
#include "coexplore/map/source_grid.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"
#include "../test_support.hpp"

namespace coex {
namespace {

// A w x h grid at `res`, all `fill`.
SourceGrid grid_of(int w, int h, double res, SourceCell fill) {
    SourceGrid s;
    s.geometry = GridGeometry{w, h, res, 0.0, 0.0};
    s.cells.assign(static_cast<std::size_t>(w * h), fill);
    return s;
}

void set_box(SourceGrid& s, int x0, int y0, int x1, int y1, SourceCell c) {
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) s.cells[s.geometry.index(x, y)] = c;
}

SourceCell at(const SourceGrid& s, int x, int y) { return s.cells[s.geometry.index(x, y)]; }

// A free room of w x h cells with a one-cell wall around it and `margin` unknown cells beyond.
SourceGrid walled_room(int w, int h, double res, int margin) {
    SourceGrid s = grid_of(w + 2 * margin, h + 2 * margin, res, SourceCell::Unknown);
    set_box(s, margin, margin, margin + w - 1, margin + h - 1, SourceCell::Occupied);
    set_box(s, margin + 1, margin + 1, margin + w - 2, margin + h - 2, SourceCell::Free);
    return s;
}

// The promise of the module: no cell that stops a body is invisible. Every non-free cell with a
// free 8-neighbour is an obstacle (the laser stops on it and reports it).
void expect_no_invisible_wall(const World& w) {
    const GridGeometry& g = w.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const int i = g.index(x, y);
            if (w.is_free(i)) continue;
            for (int k = 0; k < 8; ++k) {
                const int nx = x + kDx8[k], ny = y + kDy8[k];
                if (g.contains(nx, ny) && w.is_free(g.index(nx, ny))) {
                    ASSERT_TRUE(w.is_obstacle(i)) << "cell " << x << "," << y << " stops a body but is outside";
                }
            }
        }
}

TEST(UnknownCells, ParsesItsFourWords) {
    for (UnknownCells u : {UnknownCells::Auto, UnknownCells::Free, UnknownCells::Occupied, UnknownCells::Outside})
        EXPECT_EQ(parse_unknown_cells(to_string(u), "x"), u);
    try {
        (void)parse_unknown_cells("grey", "map.yaml", 7);
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("map.yaml:7"), std::string::npos) << e.what();
    }
}

TEST(UnknownCells, SpeckleInsideFreeSpaceBecomesFree) {
    SourceGrid s = walled_room(40, 40, 0.05, 3);
    set_box(s, 10, 10, 12, 12, SourceCell::Unknown);  // 3 x 3 px = 0.0225 m^2
    settle_unknown_cells(s, UnknownCells::Auto, 1.0);
    EXPECT_EQ(at(s, 11, 11), SourceCell::Free);
    EXPECT_EQ(at(s, 0, 0), SourceCell::Unknown);  // the exterior stays
}

TEST(UnknownCells, ThinStreakAttachedToTheExteriorBecomesFree) {
    // A diagonal one-pixel streak from a gap in the wall into the room: thin everywhere, even
    // where it joins the exterior.
    SourceGrid s = walled_room(60, 60, 0.05, 10);
    for (int k = 0; k < 30; ++k) s.cells[s.geometry.index(10 + k, 10 + k)] = SourceCell::Unknown;
    settle_unknown_cells(s, UnknownCells::Auto, 1.0);
    EXPECT_EQ(at(s, 25, 25), SourceCell::Free);
    EXPECT_EQ(at(s, 38, 38), SourceCell::Free);
    EXPECT_EQ(at(s, 2, 2), SourceCell::Unknown);
}

TEST(UnknownCells, BlobInsideAnObstacleBecomesOccupied) {
    SourceGrid s = walled_room(40, 40, 0.05, 3);
    set_box(s, 15, 15, 24, 24, SourceCell::Occupied);  // a pillar whose inside SLAM never saw
    set_box(s, 16, 16, 23, 23, SourceCell::Unknown);
    settle_unknown_cells(s, UnknownCells::Auto, 0.7);
    EXPECT_EQ(at(s, 20, 20), SourceCell::Occupied);
}

TEST(UnknownCells, LargeEnclosedBlobStaysOutside) {
    // 1.5 m x 1.5 m of unknown inside a room at 0.05 m: 2.25 m^2 > 1 m^2.
    SourceGrid s = walled_room(80, 80, 0.05, 2);
    set_box(s, 20, 20, 49, 49, SourceCell::Unknown);
    SourceGrid settled = s;
    settle_unknown_cells(settled, UnknownCells::Auto, 1.0);
    EXPECT_EQ(at(settled, 35, 35), SourceCell::Unknown);
    // The thin border of the blob is not peeled off: the opening keeps cells near wide ones.
    EXPECT_EQ(at(settled, 20, 20), SourceCell::Unknown);
    // A smaller one (0.5 m x 0.5 m) is speckle.
    SourceGrid small = walled_room(80, 80, 0.05, 2);
    set_box(small, 20, 20, 29, 29, SourceCell::Unknown);
    settle_unknown_cells(small, UnknownCells::Auto, 1.0);
    EXPECT_EQ(at(small, 25, 25), SourceCell::Free);
}

TEST(UnknownCells, FreeOccupiedAndOutsideModes) {
    SourceGrid base = walled_room(20, 20, 0.1, 2);
    set_box(base, 8, 8, 9, 9, SourceCell::Unknown);
    SourceGrid f = base, o = base, out = base;
    settle_unknown_cells(f, UnknownCells::Free, 1.0);
    settle_unknown_cells(o, UnknownCells::Occupied, 1.0);
    settle_unknown_cells(out, UnknownCells::Outside, 1.0);
    EXPECT_EQ(f.count(SourceCell::Unknown), 0);
    EXPECT_EQ(at(f, 0, 0), SourceCell::Free);
    EXPECT_EQ(o.count(SourceCell::Unknown), 0);
    EXPECT_EQ(at(o, 8, 8), SourceCell::Occupied);
    EXPECT_EQ(out.cells, base.cells);
}

TEST(UnknownCells, HeightsOfSettledCells) {
    SourceGrid s = walled_room(20, 20, 0.1, 2);
    s.height_m.assign(s.cells.size(), 0.0f);
    for (std::size_t i = 0; i < s.cells.size(); ++i)
        if (s.cells[i] == SourceCell::Occupied) s.height_m[i] = 2.0f;
    settle_unknown_cells(s, UnknownCells::Occupied, 0.5);
    EXPECT_FLOAT_EQ(s.height_m[s.geometry.index(0, 0)], 0.5f);
    EXPECT_FLOAT_EQ(s.height_m[s.geometry.index(2, 2)], 2.0f);
}

TEST(UnknownCells, OutsideEdgeBecomesAVisibleWall) {
    // A room without a wall on its left side: the exterior touches free space.
    SourceGrid s = grid_of(30, 20, 0.1, SourceCell::Unknown);
    set_box(s, 10, 0, 29, 19, SourceCell::Free);
    MapOptions opt;
    opt.unknown = UnknownCells::Outside;
    const World w = world_from_source(s, opt);
    const GridGeometry& g = w.geometry();
    EXPECT_TRUE(w.is_obstacle(g.index(9, 5)));   // the edge of the exterior
    EXPECT_FALSE(w.explorable(g.index(8, 5)));   // behind it
    EXPECT_DOUBLE_EQ(w.height_m(g.index(9, 5)), opt.obstacle_height_m);
    expect_no_invisible_wall(w);
    // The laser sees that wall, so the belief learns it before the UGV gets near.
    LaserScanner laser(LaserParams{5.0, 1.0});
    bool wall_seen = false;
    for (const CellObservation& o : laser.scan(w, Vec2{1.55, 0.95}))
        wall_seen = wall_seen || (o.index == g.index(9, 9) && o.state == CellState::Occupied);
    EXPECT_TRUE(wall_seen);
}

TEST(UnknownCells, NoInvisibleWallInAnyModeAtAnyResolution) {
    // Speckle, a streak, a pillar, a large blob and an open side, at 0.05 m and 0.02 m,
    // resampled to 0.1 m.
    for (double res : {0.05, 0.02}) {
        const int n = static_cast<int>(std::lround(4.0 / res));  // 4 m x 4 m
        SourceGrid s = grid_of(n, n, res, SourceCell::Unknown);
        set_box(s, n / 8, 0, n - 1, n - 1, SourceCell::Free);
        set_box(s, n / 2, n / 2, n / 2 + 2, n / 2 + 1, SourceCell::Unknown);
        for (int k = 0; k < n / 3; ++k) s.cells[s.geometry.index(n / 4 + k, n / 5 + k)] = SourceCell::Unknown;
        set_box(s, n / 5, 2 * n / 3, n / 5 + n / 4, 2 * n / 3 + n / 4, SourceCell::Unknown);
        for (UnknownCells u : {UnknownCells::Auto, UnknownCells::Free, UnknownCells::Occupied, UnknownCells::Outside}) {
            MapOptions opt;
            opt.unknown = u;
            const World w = world_from_source(s, opt);
            SCOPED_TRACE(to_string(u) + " at " + std::to_string(res));
            EXPECT_DOUBLE_EQ(w.geometry().resolution_m, 0.1);
            expect_no_invisible_wall(w);
        }
    }
}

TEST(UnknownCells, OnePixelDiagonalWallStopsTheLaserAfterResampling) {
    // A one-pixel diagonal wall at 0.02 m (8-connected only), resampled to 0.1 m: no ray from
    // the lower-right side reaches the upper-left side, whatever its angle.
    const int n = 200;  // 4 m
    SourceGrid s = grid_of(n, n, 0.02, SourceCell::Free);
    for (int k = 0; k < n; ++k) s.cells[s.geometry.index(k, k)] = SourceCell::Occupied;
    const World w = world_from_source(s, MapOptions{});
    const GridGeometry& g = w.geometry();
    LaserScanner laser(LaserParams{6.0, 0.25});
    for (const Vec2 p : {Vec2{3.05, 0.95}, Vec2{2.5, 1.5}, Vec2{3.0, 2.5}})
        for (const CellObservation& o : laser.scan(w, p)) {
            const Cell c = g.cell_of_index(o.index);
            ASSERT_LE(c.y, c.x + 1) << "seen beyond the wall from " << p.x << "," << p.y;
        }
}

TEST(UnknownCells, TheMapYamlCarriesTheRuleAndTheOptionOverridesIt) {
    test::TempDir dir;
    // 5 x 3 px: a free row, an unknown row, a free row (205 is unknown with free_thresh 0.196).
    write_file_atomically(dir.file("m.pgm"), std::string("P2\n5 3\n255\n254 254 254 254 254\n205 205 205 205 205\n254 254 254 254 254\n"));
    write_file_atomically(dir.file("m.yaml"), "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                              "occupied_thresh: 0.65\nfree_thresh: 0.196\nunknown: occupied\n");
    const SourceGrid src = load_ros_map(dir.file("m.yaml"));
    ASSERT_TRUE(src.unknown.has_value());
    EXPECT_EQ(*src.unknown, UnknownCells::Occupied);
    MapOptions opt;
    EXPECT_EQ(unknown_rule(src, opt), UnknownCells::Occupied);
    EXPECT_TRUE(world_from_source(src, opt).is_obstacle(Cell{2, 1}));
    opt.unknown = UnknownCells::Free;
    EXPECT_EQ(unknown_rule(src, opt), UnknownCells::Free);
    EXPECT_TRUE(world_from_source(src, opt).is_free(5 + 2));
    write_file_atomically(dir.file("bad.yaml"), "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                                "occupied_thresh: 0.65\nfree_thresh: 0.196\nunknown: grey\n");
    try {
        (void)load_ros_map(dir.file("bad.yaml"));
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.yaml:7"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace coex
