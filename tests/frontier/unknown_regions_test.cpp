#include "coexplore/frontier/unknown_regions.hpp"

#include <gtest/gtest.h>

namespace coex {

// Two unknown squares split by a known column, one of them touching an excluded cell: each
// square is one region of its own cell count, known and excluded cells belong to none, and a
// free cell between both squares borders the larger.
TEST(UnknownRegions, LabelsFourConnectedUnknownCellsAndTheirNeighbours) {
    BeliefMap m(GridGeometry{10, 5, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int i = 0; i < g.size(); ++i) m.set(i, CellState::Unknown);
    for (int y = 0; y < 5; ++y) m.set(g.index(3, y), CellState::Free);
    m.set(g.index(4, 4), CellState::Occupied);
    std::vector<std::uint8_t> excluded(static_cast<std::size_t>(g.size()), 0);
    excluded[g.index(0, 0)] = 1;
    UnknownRegions r;
    r.label(m, &excluded);
    ASSERT_EQ(r.count(), 2);
    const int left = r.region_of(g.index(1, 1)), right = r.region_of(g.index(7, 2));
    ASSERT_GE(left, 0);
    ASSERT_GE(right, 0);
    EXPECT_NE(left, right);
    EXPECT_EQ(r.cell_count(left), 3 * 5 - 1);
    EXPECT_EQ(r.cell_count(right), 6 * 5 - 1);
    EXPECT_EQ(r.region_of(g.index(0, 0)), -1);
    EXPECT_EQ(r.region_of(g.index(3, 2)), -1);
    EXPECT_EQ(r.region_of(g.index(4, 4)), -1);
    EXPECT_EQ(r.region_next_to(g, g.index(3, 2)), right);
    // Diagonal contact does not join: a checkerboard corner stays two regions.
    BeliefMap d(GridGeometry{2, 2, 0.1, 0, 0});
    d.set(d.geometry().index(0, 1), CellState::Free);
    d.set(d.geometry().index(1, 0), CellState::Free);
    r.label(d, nullptr);
    EXPECT_EQ(r.count(), 2);
    EXPECT_GE(r.region_next_to(d.geometry(), d.geometry().index(0, 1)), 0);
}

}  // namespace coex
