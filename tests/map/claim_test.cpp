#include "coexplore/map/claim.hpp"

#include <gtest/gtest.h>

namespace coex {

TEST(Claim, MarksTheCellsWithinTheRadiusThatItTakesAndLeavesTheOthers) {
    const GridGeometry g{20, 20, 0.1, 0, 0};
    std::vector<std::uint8_t> flags(static_cast<std::size_t>(g.size()), 0);
    flags[0] = 1;  // set before: stays
    const Vec2 t{1.0, 1.0};
    mark_claim(g, t, 0.3, [&](int i) { return g.cell_of_index(i).x != 10; }, flags);
    int marked = 0;
    for (int i = 0; i < g.size(); ++i) {
        if (i == 0) continue;
        const Vec2 c = g.center(i);
        const bool within = std::hypot(c.x - t.x, c.y - t.y) <= 0.3;
        EXPECT_EQ(flags[i] != 0, within && g.cell_of_index(i).x != 10) << i;
        marked += flags[i];
    }
    EXPECT_EQ(flags[0], 1);
    EXPECT_GT(marked, 20);
    // A claim off the map's edge marks only what is on it; a zero radius nothing.
    std::vector<std::uint8_t> edge(static_cast<std::size_t>(g.size()), 0);
    mark_claim(g, {0.0, 0.0}, 0.2, [](int) { return true; }, edge);
    EXPECT_EQ(edge[static_cast<std::size_t>(g.index(0, 0))], 1);
    EXPECT_EQ(edge[static_cast<std::size_t>(g.index(2, 2))], 0);  // centre (0.25, 0.25): 0.35 m away
    std::vector<std::uint8_t> none(static_cast<std::size_t>(g.size()), 0);
    mark_claim(g, t, 0.0, [](int) { return true; }, none);
    EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
}

}  // namespace coex
