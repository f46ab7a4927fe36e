#pragma once
// Shortest grid paths (Dijkstra) over 8-connected cells, without cutting corners: a diagonal
// step needs both cells beside it passable. Step lengths 1 and sqrt 2, in cells.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <type_traits>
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

/// The relaxation of the searches below: each step from the settled cell i (at distance d) that
/// shortens a cell's distance sets it and the cell's parent, and push(j, new distance) enters
/// the cell into the search's queue.
template <typename Passable, typename Push>
void relax_grid_steps(const GridGeometry& g, int i, double d, Passable&& passable, GridDijkstra& out, Push&& push) {
    for_each_grid_step(g, i, passable, [&](int j, double step) {
        const double nd = d + step;
        if (nd < out.distance_cells[j]) {
            if (out.distance_cells[j] == std::numeric_limits<double>::infinity()) out.reached.push_back(j);
            out.distance_cells[j] = nd;
            out.parent[j] = i;
            push(j, nd);
        }
    });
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
        relax_grid_steps(g, i, d, passable, out, [&](int j, double nd) { open.push({nd + heuristic(j), j}); });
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
/// The result, the order of the settle calls and the cell it stopped at are those of
/// grid_astar_inline with a zero heuristic and tolerance (Dijkstra's algorithm on a binary heap
/// of (distance, cell) pairs), bit for bit, from Dial's bucket queue (Dial 1969): bucket k holds
/// the entries whose distance d has floor(d) = k. A step is at least one cell long and
/// fl(d + 1) >= k + 1 for d >= k, so once bucket k is reached nothing enters it any more; its
/// entries sorted as pairs are the heap's next pops, in its order (no two entries are equal: a
/// cell is entered again only with a smaller distance), and stale ones are skipped as there.
template <typename Passable, typename Settle>
GridDijkstra grid_dijkstra_inline(const GridGeometry& g, int start, Passable&& passable, Settle&& settle) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    GridDijkstra out;
    out.distance_cells.assign(static_cast<std::size_t>(g.size()), kInf);
    out.parent.assign(static_cast<std::size_t>(g.size()), -1);
    out.distance_cells[start] = 0;
    out.reached.push_back(start);
    using Item = std::pair<double, int>;
    std::vector<std::vector<Item>> buckets(1);
    std::vector<Item> current;
    buckets[0].push_back({0.0, start});
    for (std::size_t k = 0; k < buckets.size(); ++k) {
        current.swap(buckets[k]);  // buckets may grow below; bucket k is complete
        std::sort(current.begin(), current.end());
        for (const Item& item : current) {
            const int i = item.second;
            const double d = out.distance_cells[i];
            if (item.first > d) continue;  // stale
            if (!settle(i, d)) {
                out.stopped_at = i;
                return out;
            }
            relax_grid_steps(g, i, d, passable, out, [&](int j, double nd) {
                const auto b = static_cast<std::size_t>(nd);
                if (b >= buckets.size()) buckets.resize(b + 1);
                buckets[b].push_back({nd, j});
            });
        }
        current.clear();
    }
    return out;
}

/// grid_distances_within's result and working memory, reused across calls.
struct GridDistances {
    std::vector<double> distance_cells;  ///< infinity where unreached (GridDistanceOutput::PerCell only)
    std::vector<int> touched;  ///< the cells the last call gave a distance: the next call resets only these
    std::vector<double> touched_distance;  ///< their distances, in the same order
    // The search's window (the cells within reach of the start, and a ring of impassable
    // cells around them), row by row: passability, settled, distance and each cell's grid index.
    // (A state byte instead of filling the distances was slower: 0.24 -> 0.27 ms.)
    std::vector<std::uint8_t> window_passable, window_settled;
    std::vector<double> window_distance;
    std::vector<int> window_index;
    std::vector<int> window_touched;
    std::vector<std::vector<int>> buckets;  ///< of window cells
};

/// The distances grid_dijkstra_inline gives with settle = (d <= max_cells), by Dial's bucket
/// queue (Dial 1969) instead of a binary heap: buckets one cell wide. Every step is at least one
/// cell long, so a cell never improves a cell of its own bucket: the cells of a bucket are final
/// when it is reached, in any order, and each distance is the minimum of the same sums as in
/// Dijkstra's algorithm, bit for bit (ties between equal sums give equal values). Cells beyond
/// max_cells keep the tentative value their settled neighbours gave them (> max_cells), or
/// infinity.
/// The search runs in a window: a settled cell lies at most max_cells steps (chessboard) from
/// the start, since every step is at least one cell long, and a tentative one a step further.
/// passability is asked once of every cell of that window, as passable(x, y, index) when the
/// predicate takes a cell's coordinates (no division) and else passable(index), and stored with
/// a ring of impassable cells around it, so that a step needs neither a bounds test nor a cell's
/// coordinates.
/// With GridDistanceOutput::Reached the result is touched and touched_distance only: no array of
/// the grid's size is made (on a 1000 x 1000 map its 8 MB cost more than the search).
enum class GridDistanceOutput { PerCell, Reached };
template <typename Passable>
void grid_distances_within(const GridGeometry& g, int start, Passable&& passable, double max_cells, GridDistances& out,
                           GridDistanceOutput output = GridDistanceOutput::PerCell) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double>& distance = out.distance_cells;
    // The search reaches a few thousand cells of a large map: reset only what the last call
    // touched (the whole array when the grid changed size). distance_cells is all infinity
    // after a Reached call.
    const bool per_cell = output == GridDistanceOutput::PerCell;
    if (per_cell && distance.size() != static_cast<std::size_t>(g.size())) distance.assign(static_cast<std::size_t>(g.size()), kInf);
    else if (!distance.empty())
        for (int i : out.touched) distance[i] = kInf;
    out.touched.clear();
    out.touched_distance.clear();
    const int settled_reach = static_cast<int>(std::floor(max_cells));  // the last bucket that settles, and its chessboard reach
    const int last = settled_reach + 2;  // a step from the last settled bucket lands at most here
    const Cell s = g.cell_of_index(start);
    const int reach = settled_reach + 1;  // a tentative cell lies a step beyond
    const int x0 = std::max(s.x - reach, 0), x1 = std::min(s.x + reach, g.width - 1);
    const int y0 = std::max(s.y - reach, 0), y1 = std::min(s.y + reach, g.height - 1);
    const int stride = x1 - x0 + 3, rows = y1 - y0 + 3;  // the window and its ring
    const std::size_t cells = static_cast<std::size_t>(stride) * static_cast<std::size_t>(rows);
    out.window_passable.assign(cells, 0);
    out.window_settled.assign(cells, 0);
    out.window_distance.assign(cells, kInf);
    out.window_index.resize(cells);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const int i = g.index(x, y);
            const std::size_t w = static_cast<std::size_t>(y - y0 + 1) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(x - x0 + 1);
            bool ok;
            if constexpr (std::is_invocable_v<Passable&, int, int, int>) ok = passable(x, y, i);
            else ok = passable(i);
            out.window_passable[w] = ok ? 1 : 0;
            out.window_index[w] = i;
        }
    // kDx8 / kDy8's order (the 4-neighbours first) as offsets in the window.
    int offset[8];
    for (int k = 0; k < 8; ++k) offset[k] = kDy8[k] * stride + kDx8[k];
    const std::uint8_t* pass = out.window_passable.data();
    std::uint8_t* settled = out.window_settled.data();
    double* wd = out.window_distance.data();
    out.window_touched.clear();
    out.buckets.resize(static_cast<std::size_t>(last + 1));
    for (auto& bucket : out.buckets) bucket.clear();
    const int ws = (s.y - y0 + 1) * stride + (s.x - x0 + 1);
    wd[ws] = 0;
    out.window_touched.push_back(ws);
    out.buckets[0].push_back(ws);
    const double diagonal = std::sqrt(2.0);
    for (int b = 0; b <= last; ++b) {
        std::vector<int>& bucket = out.buckets[b];
        for (std::size_t q = 0; q < bucket.size(); ++q) {
            const int i = bucket[q];
            const double d = wd[i];
            // An entry improved since (into an earlier bucket), a second entry of the same
            // cell, or one beyond the range: nothing to settle.
            if (settled[i] || static_cast<int>(std::floor(d)) != b || d > max_cells) continue;
            settled[i] = 1;
            // for_each_grid_step's steps: passable 8-neighbours, a diagonal one only where both
            // cells beside it are passable (the ring stands for the grid's edge).
            for (int k = 0; k < 8; ++k) {
                const int j = i + offset[k];
                if (!pass[j]) continue;
                if (k >= 4 && !(pass[i + kDx8[k]] && pass[i + kDy8[k] * stride])) continue;
                const double nd = d + (k < 4 ? 1.0 : diagonal);
                if (nd < wd[j]) {
                    if (wd[j] == kInf) out.window_touched.push_back(j);
                    wd[j] = nd;
                    const int nb = static_cast<int>(std::floor(nd));
                    if (nb <= last) out.buckets[nb].push_back(j);
                }
            }
        }
    }
    for (int w : out.window_touched) {
        const int i = out.window_index[w];
        if (per_cell) distance[i] = wd[w];
        out.touched.push_back(i);
        out.touched_distance.push_back(wd[w]);
    }
}

/// Settles cells in order of distance from start; settle(i, d) may return false to stop there.
GridDijkstra grid_dijkstra(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                           const std::function<bool(int, double)>& settle = {});

}  // namespace coex
