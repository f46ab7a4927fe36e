#pragma once
// Shortest grid paths (Dijkstra) over 8-connected cells, without cutting corners: a diagonal
// step needs both cells beside it passable. Step lengths 1 and sqrt 2, in cells.
#include <cmath>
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
};

/// Settles cells in order of distance from start; settle(i, d) may return false to stop there.
/// The template, for callers on a hot path (no call through std::function per neighbour).
template <typename Passable, typename Settle>
GridDijkstra grid_dijkstra_inline(const GridGeometry& g, int start, Passable&& passable, Settle&& settle) {
    GridDijkstra out;
    out.distance_cells.assign(static_cast<std::size_t>(g.size()), std::numeric_limits<double>::infinity());
    out.parent.assign(static_cast<std::size_t>(g.size()), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    out.distance_cells[start] = 0;
    open.push({0.0, start});
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (d > out.distance_cells[i]) continue;
        if (!settle(i, d)) {
            out.stopped_at = i;
            return out;
        }
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (!passable(j)) continue;
            if (k >= 4 && !(passable(g.index(nx, c.y)) && passable(g.index(c.x, ny)))) continue;
            const double nd = d + (k < 4 ? 1.0 : std::sqrt(2.0));
            if (nd < out.distance_cells[j]) {
                out.distance_cells[j] = nd;
                out.parent[j] = i;
                open.push({nd, j});
            }
        }
    }
    return out;
}

/// Settles cells in order of distance from start; settle(i, d) may return false to stop there.
GridDijkstra grid_dijkstra(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                           const std::function<bool(int, double)>& settle = {});

}  // namespace coex
