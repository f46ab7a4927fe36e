// choose_start and has_room on hand-made worlds.
#include <gtest/gtest.h>

#include "coexplore/map/start_pose.hpp"

namespace coex {

namespace {

// A 0.1 m world of W x H cells, all free, with walls drawn as filled rectangles of cells.
World open_world(int w, int h) { return World(GridGeometry{w, h, 0.1, 0.0, 0.0}); }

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
    EXPECT_TRUE(has_room(world, s->position, 0.45));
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
    EXPECT_FALSE(has_room(world, {1.25, 1.5}, 0.3));
}

TEST(StartPose, HasRoomChecksEveryCellUnderTheDiskAndTheMapEdge) {
    World world = open_world(20, 20);
    wall(world, 10, 10, 10, 10);
    EXPECT_TRUE(has_room(world, {0.55, 0.55}, 0.3));
    EXPECT_FALSE(has_room(world, {0.15, 0.55}, 0.3));   // the disk leaves the map
    EXPECT_FALSE(has_room(world, {1.25, 1.05}, 0.3));   // the obstacle cell (1.05, 1.05) is 0.2 m away
    EXPECT_FALSE(has_room(world, {-1.0, 1.0}, 0.1));    // outside the map
    EXPECT_TRUE(has_room(world, {1.55, 1.05}, 0.3));    // 0.5 m from its centre
}

}  // namespace coex
