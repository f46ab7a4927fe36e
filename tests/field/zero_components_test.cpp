#include "coexplore/field/zero_components.hpp"

#include <gtest/gtest.h>

namespace coex {

namespace {

// A 12 x 5 grid, fixed at 0 on its border; solved cells in rows 1..3, columns 1..10, cut by a
// fixed column at x = 6 (rows 1..3): two components, x = 1..5 and x = 7..10.
struct TwoRooms {
    GridGeometry g{12, 5, 0.1, 0, 0};
    std::vector<FieldCellKind> kind = std::vector<FieldCellKind>(g.size(), FieldCellKind::Fixed);
    std::vector<double> fixed = std::vector<double>(g.size(), 0.0);
    TwoRooms() {
        for (int y = 1; y <= 3; ++y)
            for (int x = 1; x <= 10; ++x)
                if (x != 6) kind[g.index(x, y)] = FieldCellKind::Solved;
    }
};

}  // namespace

TEST(ZeroComponents, AComponentIsZeroUntilItTouchesAPositiveValue) {
    TwoRooms r;
    ZeroComponents z;
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(2, 2)));
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(9, 3)));
    // A positive value on the border beside the right room (at (11, 2)): after a reset the
    // right room is not zero, the left one still is.
    r.fixed[r.g.index(11, 2)] = 2.5;
    z.reset();
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(7, 1)));
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(10, 3)));
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(5, 3)));
    // A positive value diagonal to the left room only (at (0, 0), a corner): the 5-point
    // stencil does not couple it, so the room stays zero.
    r.fixed[r.g.index(0, 0)] = 1.0;
    z.reset();
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(1, 1)));
}

TEST(ZeroComponents, AnswersAreKeptUntilReset) {
    TwoRooms r;
    ZeroComponents z;
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(3, 2)));
    r.fixed[r.g.index(0, 2)] = 1.0;  // beside the left room, but not told
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(1, 2)));
    z.reset();
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(1, 2)));
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(5, 1)));  // the same component, walked short
}

TEST(ZeroComponents, OnlySolvedCellsAreAnswered) {
    TwoRooms r;
    ZeroComponents z;
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(6, 2)));  // fixed at 0
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(0, 0)));
    r.kind[r.g.index(3, 2)] = FieldCellKind::Outside;
    z.reset();
    EXPECT_FALSE(z.zero(r.g, r.kind, r.fixed, r.g.index(3, 2)));
    EXPECT_TRUE(z.zero(r.g, r.kind, r.fixed, r.g.index(3, 1)));  // around the outside cell, still one zero room
}

}  // namespace coex
