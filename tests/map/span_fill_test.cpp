// span_fill: the 4-connected component, each cell filled once, on hand-made grids.
#include "coexplore/map/span_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "coexplore/map/inflation.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {
namespace {

// '#' blocked, '.' open; rows from the top line down to y = 0 at the bottom line.
std::vector<std::uint8_t> parse(const std::vector<std::string>& rows, GridGeometry& g) {
    g = GridGeometry{static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), 0.1, 0.0, 0.0};
    std::vector<std::uint8_t> open(static_cast<std::size_t>(g.size()), 0);
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) open[g.index(x, y)] = rows[g.height - 1 - y][x] == '.';
    return open;
}

// The component by a plain breadth-first search, cell by cell.
std::vector<std::uint8_t> bfs(const GridGeometry& g, const std::vector<std::uint8_t>& open, int start) {
    std::vector<std::uint8_t> reached(open.size(), 0);
    if (!open[start]) return reached;
    std::vector<int> queue{start};
    reached[start] = 1;
    for (std::size_t h = 0; h < queue.size(); ++h) {
        const Cell c = g.cell_of_index(queue[h]);
        for (int k = 0; k < 4; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            if (g.contains(nx, ny) && open[g.index(nx, ny)] && !reached[g.index(nx, ny)]) {
                reached[g.index(nx, ny)] = 1;
                queue.push_back(g.index(nx, ny));
            }
        }
    }
    return reached;
}

std::vector<std::uint8_t> fill(const GridGeometry& g, const std::vector<std::uint8_t>& open, int start, int& calls) {
    std::vector<std::uint8_t> reached(open.size(), 0);
    std::vector<int> stack;
    calls = 0;
    span_fill(
        g, start,
        [&](int i, int x, int y) {
            EXPECT_EQ(i, g.index(x, y));
            return open[i] && !reached[i];
        },
        [&](int i) {
            EXPECT_EQ(reached[i], 0) << "cell " << i << " filled twice";
            reached[i] = 1;
            ++calls;
        },
        stack);
    return reached;
}

TEST(SpanFillTest, FillsAroundAnIslandAndIntoEveryPocket) {
    GridGeometry g;
    const auto open = parse({"..........",
                             ".####.###.",
                             ".#..#...#.",
                             ".#.##.#.#.",
                             ".#....#...",
                             ".######.#.",
                             ".........."},
                            g);
    int calls = 0;
    const auto reached = fill(g, open, g.index(0, 0), calls);
    EXPECT_EQ(reached, bfs(g, open, g.index(0, 0)));
    EXPECT_EQ(calls, std::count(reached.begin(), reached.end(), 1));
    EXPECT_TRUE(reached[g.index(2, 4)]);   // the pocket behind the wall, entered from above
    EXPECT_FALSE(reached[g.index(1, 1)]);  // a wall cell
}

TEST(SpanFillTest, StopsAtAWallAcrossTheGrid) {
    GridGeometry g;
    const auto open = parse({"...#...",
                             "...#...",
                             "...#..."},
                            g);
    int calls = 0;
    const auto reached = fill(g, open, g.index(5, 1), calls);
    EXPECT_EQ(calls, 9);
    for (int y = 0; y < 3; ++y) {
        EXPECT_FALSE(reached[g.index(1, y)]);
        EXPECT_TRUE(reached[g.index(6, y)]);
    }
}

TEST(SpanFillTest, DiagonalNeighboursAreNotConnected) {
    GridGeometry g;
    const auto open = parse({".#",
                             "#."},
                            g);
    int calls = 0;
    const auto reached = fill(g, open, g.index(1, 0), calls);
    EXPECT_EQ(calls, 1);
    EXPECT_FALSE(reached[g.index(0, 1)]);
}

TEST(SpanFillTest, ABlockedOrOutOfRangeStartFillsNothing) {
    GridGeometry g;
    const auto open = parse({"#.", ".."}, g);
    int calls = 0;
    fill(g, open, g.index(0, 1), calls);
    EXPECT_EQ(calls, 0);
    fill(g, open, -1, calls);
    EXPECT_EQ(calls, 0);
    fill(g, open, g.size(), calls);
    EXPECT_EQ(calls, 0);
}

TEST(SpanFillTest, EqualsABreadthFirstSearchOnRandomGrids) {
    Rng rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const GridGeometry g{rng.uniform_int(1, 40), rng.uniform_int(1, 40), 0.1, 0.0, 0.0};
        const double density = rng.uniform(0.2, 0.7);
        std::vector<std::uint8_t> open(static_cast<std::size_t>(g.size()));
        for (auto& o : open) o = rng.uniform(0, 1) > density;
        const int start = rng.uniform_int(0, g.size() - 1);
        int calls = 0;
        const auto reached = fill(g, open, start, calls);
        ASSERT_EQ(reached, bfs(g, open, start)) << "trial " << trial;
        ASSERT_EQ(reached, flood_fill(g, open, start));
    }
}

}  // namespace
}  // namespace coex
