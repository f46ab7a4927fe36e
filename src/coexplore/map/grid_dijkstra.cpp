#include "coexplore/map/grid_dijkstra.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace coex {

GridDijkstra grid_dijkstra(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                           const std::function<bool(int, double)>& settle) {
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
        if (settle && !settle(i, d)) {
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

}  // namespace coex
