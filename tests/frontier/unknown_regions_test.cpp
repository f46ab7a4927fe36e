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

// Within a window, a region is the part of an unknown area inside it: counted up to the edge,
// two parts joined only beyond it are two regions, and cells outside belong to none. A later
// call on a smaller window leaves nothing of the earlier labels outside it; the whole grid as
// the window labels as label(belief, excluded) does.
TEST(UnknownRegions, LabelsWithinAWindowOnly) {
    BeliefMap m(GridGeometry{12, 8, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    // Known: a U of free cells (x 2..9, y 2..6 without its inside x 4..7, y 4..6); the inside
    // pocket opens to the top row (y 7) above the U.
    for (int y = 2; y < 7; ++y)
        for (int x = 2; x < 10; ++x)
            if (!(x >= 4 && x < 8 && y >= 4)) m.set(g.index(x, y), CellState::Free);
    UnknownRegions r;
    r.label(m, nullptr, GridBox{1, 1, 11, 7});  // rows 1..6: the pocket is cut off from the top row
    const int pocket = r.region_of(g.index(5, 5)), ring = r.region_of(g.index(1, 1));
    ASSERT_GE(pocket, 0);
    ASSERT_GE(ring, 0);
    EXPECT_NE(pocket, ring);
    EXPECT_EQ(r.cell_count(pocket), 4 * 3);
    EXPECT_EQ(r.cell_count(ring), 10 * 6 - 8 * 5 + 4 * 3 - 4 * 3);  // the window's rim outside the U
    EXPECT_EQ(r.region_of(g.index(0, 0)), -1);
    EXPECT_EQ(r.region_of(g.index(5, 7)), -1);
    r.label(m, nullptr, GridBox{4, 4, 8, 7});  // the pocket alone
    EXPECT_EQ(r.count(), 1);
    EXPECT_EQ(r.region_of(g.index(1, 1)), -1);
    EXPECT_EQ(r.cell_count(r.region_of(g.index(5, 5))), 12);
    UnknownRegions whole;
    whole.label(m, nullptr);
    r.label(m, nullptr, GridBox::all(g));
    ASSERT_EQ(r.count(), whole.count());
    EXPECT_EQ(r.count(), 1);  // through the top row the pocket joins the rest
    for (int i = 0; i < g.size(); ++i) ASSERT_EQ(r.region_of(i), whole.region_of(i));
}

// With values, each region's sum is the same, bit for bit, as a pass over the window after
// labelling, adding in the order of the index; a label() without values leaves none.
TEST(UnknownRegions, SumsValuesOverEachRegionInTheOrderOfTheIndex) {
    BeliefMap m(GridGeometry{16, 11, 0.1, 0, 0});
    const GridGeometry& g = m.geometry();
    std::vector<double> values(static_cast<std::size_t>(g.size()));
    std::uint32_t state = 12345;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return state >> 8;
    };
    for (int i = 0; i < g.size(); ++i) {
        m.set(i, next() % 3 == 0 ? CellState::Free : CellState::Unknown);
        values[static_cast<std::size_t>(i)] = 1e-3 * (next() % 100000) + 1e5 * (i % 7 == 0);  // sums that depend on the order
    }
    const GridBox window{2, 1, 15, 10};
    UnknownRegions r;
    r.label(m, nullptr, window, values);
    ASSERT_GT(r.count(), 3);
    std::vector<double> expected(static_cast<std::size_t>(r.count()), 0.0);
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x)
            if (const int k = r.region_of(g.index(x, y)); k >= 0) expected[static_cast<std::size_t>(k)] += values[static_cast<std::size_t>(g.index(x, y))];
    for (int k = 0; k < r.count(); ++k) EXPECT_EQ(r.value_sum(k), expected[static_cast<std::size_t>(k)]) << k;
    UnknownRegions plain;
    plain.label(m, nullptr, window);
    ASSERT_EQ(plain.count(), r.count());
    for (int i = 0; i < g.size(); ++i) ASSERT_EQ(plain.region_of(i), r.region_of(i));
    r.label(m, nullptr, window);
    for (int k = 0; k < r.count(); ++k) EXPECT_EQ(r.value_sum(k), 0.0);
}

}  // namespace coex
