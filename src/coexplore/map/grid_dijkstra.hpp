#pragma once
// Shortest grid paths (Dijkstra) over 8-connected cells, without cutting corners: a diagonal
// step needs both cells beside it passable. Step lengths 1 and sqrt 2, in cells.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

struct GridDijkstra {
    std::vector<double> distance_cells;  ///< infinity where unreached
    std::vector<int> parent;             ///< -1 at the start and where unreached
    int stopped_at = -1;                 ///< the cell at which settle() returned false, if any
    std::vector<int> reached;            ///< the cells given a distance (a search into this result resets only these)
};

/// The steps of that graph from cell i: step(j, length) for every passable 8-neighbour j, a
/// diagonal one only where both cells beside it are passable; lengths 1 and sqrt 2 [cells].
template <typename Passable, typename Step>
void for_each_grid_step(const GridGeometry& g, int i, Passable&& passable, Step&& step) {
    const Cell c = g.cell_of_index(i);
    for (int k = 0; k < 8; ++k) {
        const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
        if (!g.contains(nx, ny)) continue;
        const int j = g.index(nx, ny);
        if (!passable(j)) continue;
        if (k >= 4 && !(passable(g.index(nx, c.y)) && passable(g.index(c.x, ny)))) continue;
        step(j, k < 4 ? 1.0 : std::sqrt(2.0));
    }
}

/// A* (Hart, Nilsson & Raphael 1968) over the same graph: settles cells in order of distance
/// plus heuristic(i), an admissible and consistent estimate of the distance left [cells];
/// settle(i, d) may return false to stop there (at the goal). An entry is stale when its key
/// exceeds the cell's best distance plus heuristic by more than `tolerance`. With a zero
/// heuristic and tolerance this is Dijkstra's algorithm (grid_dijkstra_inline).
/// This form searches into `out`, reusing its arrays: a search of a few hundred cells on a map of
/// 10^6 costs those cells, not the map (only out.reached is reset).
template <typename Passable, typename Settle, typename Heuristic>
void grid_astar_into(const GridGeometry& g, int start, Passable&& passable, Settle&& settle, Heuristic&& heuristic, double tolerance, GridDijkstra& out) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (out.distance_cells.size() != static_cast<std::size_t>(g.size()) || out.parent.size() != out.distance_cells.size()) {
        out.distance_cells.assign(static_cast<std::size_t>(g.size()), kInf);
        out.parent.assign(static_cast<std::size_t>(g.size()), -1);
    } else {
        for (int i : out.reached) {
            out.distance_cells[i] = kInf;
            out.parent[i] = -1;
        }
    }
    out.reached.clear();
    out.stopped_at = -1;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    out.distance_cells[start] = 0;
    out.reached.push_back(start);
    open.push({heuristic(start), start});
    while (!open.empty()) {
        // Plain copies, not a structured binding: the lambda below captures i, which clang
        // before C++20 refuses for a binding (the fuzz build is clang).
        const double f = open.top().first;
        const int i = open.top().second;
        open.pop();
        const double d = out.distance_cells[i];
        if (f > d + heuristic(i) + tolerance) continue;
        if (!settle(i, d)) {
            out.stopped_at = i;
            return;
        }
        for_each_grid_step(g, i, passable, [&](int j, double step) {
            const double nd = d + step;
            if (nd < out.distance_cells[j]) {
                if (out.distance_cells[j] == kInf) out.reached.push_back(j);
                out.distance_cells[j] = nd;
                out.parent[j] = i;
                open.push({nd + heuristic(j), j});
            }
        });
    }
}

template <typename Passable, typename Settle, typename Heuristic>
GridDijkstra grid_astar_inline(const GridGeometry& g, int start, Passable&& passable, Settle&& settle, Heuristic&& heuristic, double tolerance) {
    GridDijkstra out;
    grid_astar_into(g, start, passable, settle, heuristic, tolerance, out);
    return out;
}

/// Settles cells in order of distance from start; settle(i, d) may return false to stop there.
/// The template, for callers on a hot path (no call through std::function per neighbour).
template <typename Passable, typename Settle>
GridDijkstra grid_dijkstra_inline(const GridGeometry& g, int start, Passable&& passable, Settle&& settle) {
    return grid_astar_inline(g, start, passable, settle, [](int) { return 0.0; }, 0.0);
}

/// grid_distances_within's result and working memory, reused across calls.
struct GridDistances {
    std::vector<double> distance_cells;  ///< infinity where unreached
    std::vector<std::uint8_t> settled;
    std::vector<std::vector<int>> buckets;
    std::vector<int> touched;  ///< the cells the last call gave a distance: the next call resets only these
    std::vector<std::uint8_t> passable_memo;  ///< per call: 0 not asked yet, 1 passable, 2 not
    std::vector<int> asked;                   ///< the cells whose passable_memo is set
};

/// The distances grid_dijkstra_inline gives with settle = (d <= max_cells), by Dial's bucket
/// queue (Dial 1969) instead of a binary heap: buckets one cell wide. Every step is at least one
/// cell long, so a cell never improves a cell of its own bucket: the cells of a bucket are final
/// when it is reached, in any order, and each distance is the minimum of the same sums as in
/// Dijkstra's algorithm, bit for bit (ties between equal sums give equal values). Cells beyond
/// max_cells keep the tentative value their settled neighbours gave them (> max_cells), or
/// infinity.
template <typename Passable>
void grid_distances_within(const GridGeometry& g, int start, Passable&& passable, double max_cells, GridDistances& out) {
    std::vector<double>& distance = out.distance_cells;
    // The search reaches a few thousand cells of a large map: reset only what the last call
    // touched (the whole arrays when the grid changed size).
    if (distance.size() != static_cast<std::size_t>(g.size()) || out.settled.size() != distance.size() ||
        out.passable_memo.size() != distance.size()) {
        distance.assign(static_cast<std::size_t>(g.size()), std::numeric_limits<double>::infinity());
        out.settled.assign(static_cast<std::size_t>(g.size()), 0);
        out.passable_memo.assign(static_cast<std::size_t>(g.size()), 0);
    } else {
        for (int i : out.touched) {
            distance[i] = std::numeric_limits<double>::infinity();
            out.settled[i] = 0;
        }
        for (int i : out.asked) out.passable_memo[i] = 0;
    }
    out.touched.clear();
    out.asked.clear();
    // Each cell is asked about by up to eight neighbours (and twice more for diagonal steps):
    // passable(i) is called once per cell and remembered.
    auto memo_passable = [&](int j) {
        std::uint8_t& m = out.passable_memo[j];
        if (m == 0) {
            m = passable(j) ? 1 : 2;
            out.asked.push_back(j);
        }
        return m == 1;
    };
    const int last = static_cast<int>(std::floor(max_cells)) + 2;  // a step from the last settled bucket lands at most here
    out.buckets.resize(static_cast<std::size_t>(last + 1));
    for (auto& bucket : out.buckets) bucket.clear();
    distance[start] = 0;
    out.touched.push_back(start);
    out.buckets[0].push_back(start);
    for (int b = 0; b <= last; ++b) {
        std::vector<int>& bucket = out.buckets[b];
        for (std::size_t q = 0; q < bucket.size(); ++q) {
            const int i = bucket[q];
            const double d = distance[i];
            // An entry improved since (into an earlier bucket), a second entry of the same
            // cell, or one beyond the range: nothing to settle.
            if (out.settled[i] || static_cast<int>(std::floor(d)) != b || d > max_cells) continue;
            out.settled[i] = 1;
            for_each_grid_step(g, i, memo_passable, [&](int j, double step) {
                const double nd = d + step;
                if (nd < distance[j]) {
                    if (distance[j] == std::numeric_limits<double>::infinity()) out.touched.push_back(j);
                    distance[j] = nd;
                    const int nb = static_cast<int>(std::floor(nd));
                    if (nb <= last) out.buckets[nb].push_back(j);
                }
            });
        }
    }
}

/// Settles cells in order of distance from start; settle(i, d) may return false to stop there.
GridDijkstra grid_dijkstra(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                           const std::function<bool(int, double)>& settle = {});

}  // namespace coex
