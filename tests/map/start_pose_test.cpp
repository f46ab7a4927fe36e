// choose_start and spread_starts on hand-made worlds.
#include <gtest/gtest.h>

#include "coexplore/map/inflation.hpp"
#include "coexplore/map/start_pose.hpp"

namespace coex {

namespace {

// A 0.1 m world of W x H cells, all free, with walls drawn as filled rectangles of cells.
World open_world(int w, int h) { return World(GridGeometry{w, h, 0.1, 0.0, 0.0}); }

// Every cell of the disk of radius_m around the cell at p (inflate's disk) is free.
bool disk_free(const World& world, Vec2 p, double radius_m) {
    const GridGeometry& g = world.geometry();
    const Cell c = g.cell_at(p);
    for (const Cell& d : disk_offsets(radius_m, g.resolution_m))
        if (!g.contains(c.x + d.x, c.y + d.y) || !world.is_free(g.index(c.x + d.x, c.y + d.y))) return false;
    return true;
}

void wall(World& world, int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) world.set_obstacle(world.geometry().index(x, y), 1.0);
}

}  // namespace

// A small room in the lower-left corner and a large one beside it, closed from each other: the
// start is in the large room, at its cell nearest the map's lower-left corner.
TEST(StartPose, ChoosesTheLargestRegionNotTheFirstFreeCell) {
    World world = open_world(60, 30);
    wall(world, 15, 0, 15, 29);  // cells x < 15: the small room, x > 15: the large one
    const std::optional<StartChoice> s = choose_start(world, 0.45);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->regions, 2);
    // Traversable cells keep 0.45 m (4.5 cells) from the wall at x = 15 and from the border.
    const Cell c = world.geometry().cell_at(s->position);
    EXPECT_EQ(c.x, 20);
    EXPECT_EQ(c.y, 4);
    EXPECT_TRUE(disk_free(world, s->position, 0.45));
    EXPECT_GT(s->region_cells, 15 * 21);
}

// A corridor narrower than twice the clearance holds no traversable cell; without any room the
// answer is nothing, while a clearance of 0 takes any free cell.
TEST(StartPose, NothingWhenNoCellHasRoom) {
    World world = open_world(40, 7);  // 0.7 m wide: less than 2 x 0.45 m
    EXPECT_FALSE(choose_start(world, 0.45));
    const std::optional<StartChoice> any = choose_start(world, 0.0);
    ASSERT_TRUE(any);
    EXPECT_EQ(world.geometry().cell_at(any->position), (Cell{0, 0}));
    EXPECT_EQ(any->region_cells, 40 * 7);
}

TEST(StartPose, UnknownCellsOfTheMapAreNoRoom) {
    World world = open_world(30, 30);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x)
            if (x < 12) world.set_outside(world.geometry().index(x, y));
    const std::optional<StartChoice> s = choose_start(world, 0.3);
    ASSERT_TRUE(s);
    EXPECT_GE(world.geometry().cell_at(s->position).x, 15);  // 3 cells from the unknown strip
    EXPECT_TRUE(disk_free(world, s->position, 0.3));
    EXPECT_FALSE(disk_free(world, {1.25, 1.55}, 0.3));  // the cell next to the strip
}

// A team's starts: the first as given, the others in its region, each with room for the body
// and spacing apart, nearest first; fewer when the region has no room for more.
TEST(StartPose, SpreadStartsKeepTheirSpacingInsideTheFirstsRegion) {
    World world = open_world(60, 30);
    wall(world, 30, 0, 30, 29);  // two rooms: x < 30 and x > 30
    const Vec2 first{1.0, 1.0};
    const std::vector<Vec2> starts = spread_starts(world, first, 4, 0.45, 1.1);
    ASSERT_EQ(starts.size(), 4u);
    EXPECT_EQ(starts[0].x, first.x);
    EXPECT_EQ(starts[0].y, first.y);
    for (std::size_t i = 0; i < starts.size(); ++i) {
        if (i > 0) {
            EXPECT_TRUE(disk_free(world, starts[i], 0.45)) << i;
        }
        EXPECT_LT(starts[i].x, 3.0) << i;  // the first's room, near it
        for (std::size_t j = 0; j < i; ++j) EXPECT_GE(std::hypot(starts[i].x - starts[j].x, starts[i].y - starts[j].y), 1.1) << i << " " << j;
    }
    // A 1.2 m x 1.2 m room holds one start with 0.45 m of room: no second one.
    World small = open_world(12, 12);
    EXPECT_EQ(spread_starts(small, {0.6, 0.6}, 3, 0.45, 1.1).size(), 1u);
}

}  // namespace coex
