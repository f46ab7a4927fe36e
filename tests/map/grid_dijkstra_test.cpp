#include "coexplore/map/grid_dijkstra.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "coexplore/util/rng.hpp"

namespace coex {

TEST(GridDijkstra, OpenGridDistancesAreOctile) {
    const GridGeometry g{7, 5, 0.1, 0, 0};
    const GridDijkstra d = grid_dijkstra(g, g.index(3, 2), [](int) { return true; });
    EXPECT_DOUBLE_EQ(d.distance_cells[g.index(3, 2)], 0.0);
    EXPECT_DOUBLE_EQ(d.distance_cells[g.index(6, 2)], 3.0);
    EXPECT_DOUBLE_EQ(d.distance_cells[g.index(5, 4)], 2 * std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(d.distance_cells[g.index(0, 0)], 1 + 2 * std::sqrt(2.0));
}

TEST(GridDijkstra, DiagonalStepsDoNotCutCorners) {
    // From (0, 0) to (1, 1) with (1, 0) blocked: the diagonal is refused, the way round via
    // (0, 1) is 2 cells.
    const GridGeometry g{3, 3, 0.1, 0, 0};
    const int blocked = g.index(1, 0);
    const GridDijkstra d = grid_dijkstra(g, g.index(0, 0), [&](int i) { return i != blocked; });
    EXPECT_DOUBLE_EQ(d.distance_cells[g.index(1, 1)], 2.0);
    EXPECT_TRUE(std::isinf(d.distance_cells[blocked]));
}

TEST(GridDijkstra, BucketDistancesWithinARangeEqualDijkstrasBitForBit) {
    Rng rng(4);
    // Reused across the cases, as callers do; pairs of trials share a grid size (then only the
    // cells the last call touched are reset).
    // Starts inside, at a corner and on an edge (the search's window clipped by the grid),
    // ranges from inside the grid to beyond it; the predicate with and without coordinates.
    GridDistances buckets;
    for (int trial = 0; trial < 10; ++trial) {
        const GridGeometry g{40 + trial / 2, 35, 0.1, 0, 0};
        std::vector<std::uint8_t> free(static_cast<std::size_t>(g.size()));
        for (auto& f : free) f = rng.uniform() > 0.25;
        const Cell starts[] = {{20 - 6 * (trial % 2), 17}, {0, 0}, {g.width - 1, g.height - 1}, {0, 17}, {25, g.height - 1}};
        const Cell sc = starts[trial / 2 % 5];
        const int start = g.index(sc);
        for (int k = 0; k < 8; ++k)  // a way out of the start
            if (g.contains(sc.x + kDx8[k], sc.y + kDy8[k])) free[g.index(sc.x + kDx8[k], sc.y + kDy8[k])] = 1;
        const double max_cells = trial < 6 ? 6.5 + 3 * trial : 40.0 + trial;
        auto passable = [&](int i) { return free[i] != 0; };
        const GridDijkstra heap = grid_astar_inline(g, start, passable, [&](int, double d) { return d <= max_cells; }, [](int) { return 0.0; }, 0.0);
        if (trial % 2)
            grid_distances_within(g, start, passable, max_cells, buckets);
        else
            grid_distances_within(
                g, start,
                [&](int x, int y, int i) {
                    EXPECT_EQ(i, g.index(x, y));
                    return free[i] != 0;
                },
                max_cells, buckets);
        int within = 0;
        for (int i = 0; i < g.size(); ++i) {
            // Settled cells and the tentative values around them alike.
            EXPECT_EQ(buckets.distance_cells[i], heap.distance_cells[i]) << "trial " << trial << " cell " << i;
            within += heap.distance_cells[i] <= max_cells;
        }
        EXPECT_GT(within, 20);
    }
}

// GridDistanceOutput::Reached gives the cells and distances of a PerCell call, in the order of
// touched, without the per-cell array; interleaved with PerCell calls on one result, those stay
// right (the array is all infinity but at the last PerCell call's cells).
TEST(GridDijkstra, ReachedOutputListsThePerCellDistancesWithoutTheArray) {
    Rng rng(11);
    const GridGeometry g{45, 38, 0.1, 0, 0};
    GridDistances reached, per_cell;
    for (int trial = 0; trial < 6; ++trial) {
        std::vector<std::uint8_t> free(static_cast<std::size_t>(g.size()));
        for (auto& f : free) f = rng.uniform() > 0.25;
        const int start = g.index(5 + 6 * trial, 4 + 5 * trial);
        free[start] = 1;
        auto passable = [&](int i) { return free[i] != 0; };
        const double max_cells = 5.5 + 4 * trial;
        grid_distances_within(g, start, passable, max_cells, per_cell);
        const GridDistanceOutput output = trial % 3 == 2 ? GridDistanceOutput::PerCell : GridDistanceOutput::Reached;
        grid_distances_within(g, start, passable, max_cells, reached, output);
        if (output == GridDistanceOutput::Reached && trial < 2) {
            EXPECT_TRUE(reached.distance_cells.empty()) << "trial " << trial;  // no PerCell call yet
        }
        ASSERT_EQ(reached.touched, per_cell.touched) << "trial " << trial;
        ASSERT_EQ(reached.touched_distance.size(), per_cell.touched.size());
        EXPECT_GT(per_cell.touched.size(), 10u);
        for (std::size_t k = 0; k < per_cell.touched.size(); ++k)
            EXPECT_EQ(reached.touched_distance[k], per_cell.distance_cells[static_cast<std::size_t>(per_cell.touched[k])]) << "trial " << trial;
        if (output == GridDistanceOutput::PerCell) {
            for (int i = 0; i < g.size(); ++i) ASSERT_EQ(reached.distance_cells[i], per_cell.distance_cells[i]) << "trial " << trial << " cell " << i;
        } else {
            for (double d : reached.distance_cells) ASSERT_TRUE(std::isinf(d)) << "trial " << trial;
        }
    }
}

// grid_dijkstra_inline (a bucket queue) settles the cells of a binary heap's Dijkstra (A* with a
// zero heuristic) in the same order, with the same distances, parents, reached cells and stop,
// bit for bit: on open grids (many ties), cluttered ones and with a stop after some cells.
TEST(GridDijkstra, TheBucketQueueSettlesInTheOrderOfTheHeap) {
    Rng rng(11);
    for (int trial = 0; trial < 12; ++trial) {
        const GridGeometry g{30 + 3 * trial, 25 + trial, 0.1, 0, 0};
        std::vector<std::uint8_t> free(static_cast<std::size_t>(g.size()), 1);
        const double clutter = trial % 3 == 0 ? 0.0 : 0.1 * (trial % 3) + 0.05;
        for (auto& f : free) f = rng.uniform() >= clutter;
        const int start = g.index(g.width / 3, g.height / 2);
        free[start] = 1;
        auto passable = [&](int i) { return free[i] != 0; };
        const int stop_after = trial % 4 == 3 ? g.size() / 5 : g.size() + 1;
        std::vector<std::pair<int, double>> heap_order, bucket_order;
        auto settle_into = [&](std::vector<std::pair<int, double>>& order) {
            return [&order, stop_after](int i, double d) {
                order.push_back({i, d});
                return static_cast<int>(order.size()) < stop_after;
            };
        };
        const GridDijkstra heap = grid_astar_inline(g, start, passable, settle_into(heap_order), [](int) { return 0.0; }, 0.0);
        const GridDijkstra buckets = grid_dijkstra_inline(g, start, passable, settle_into(bucket_order));
        ASSERT_GT(heap_order.size(), 50u) << "trial " << trial;
        EXPECT_EQ(bucket_order, heap_order) << "trial " << trial;
        EXPECT_EQ(buckets.distance_cells, heap.distance_cells) << "trial " << trial;
        EXPECT_EQ(buckets.parent, heap.parent) << "trial " << trial;
        EXPECT_EQ(buckets.reached, heap.reached) << "trial " << trial;
        EXPECT_EQ(buckets.stopped_at, heap.stopped_at) << "trial " << trial;
    }
}

// A* into a reused result equals a fresh search, whatever the previous search reached.
TEST(GridDijkstra, AStarIntoAReusedResultEqualsAFreshOne) {
    Rng rng(7);
    const GridGeometry g{50, 40, 0.1, 0, 0};
    GridDijkstra reused;
    for (int trial = 0; trial < 5; ++trial) {
        std::vector<std::uint8_t> free(static_cast<std::size_t>(g.size()));
        for (auto& f : free) f = rng.uniform() > 0.2;
        const int start = g.index(2 + 9 * trial, 3 + 7 * trial), goal = g.index(47 - 9 * trial, 36 - 6 * trial);
        free[start] = free[goal] = 1;
        auto passable = [&](int i) { return free[i] != 0; };
        auto settle = [&](int i, double) { return i != goal; };
        const Cell gc = g.cell_of_index(goal);
        auto h = [&](int i) {
            const Cell a = g.cell_of_index(i);
            return std::hypot(a.x - gc.x, a.y - gc.y);
        };
        const GridDijkstra fresh = grid_astar_inline(g, start, passable, settle, h, 1e-9);
        grid_astar_into(g, start, passable, settle, h, 1e-9, reused);
        EXPECT_EQ(reused.stopped_at, fresh.stopped_at);
        for (int i = 0; i < g.size(); ++i) {
            ASSERT_EQ(reused.distance_cells[i], fresh.distance_cells[i]) << "trial " << trial << " cell " << i;
            ASSERT_EQ(reused.parent[i], fresh.parent[i]) << "trial " << trial << " cell " << i;
        }
    }
}

}  // namespace coex

