#include "coexplore/sim/nearest_frontier.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace coex {

std::vector<int> nearest_frontier_path(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                                       const std::function<bool(int)>& target) {
    std::vector<double> dist(static_cast<std::size_t>(g.size()), 1e300);
    std::vector<int> parent(static_cast<std::size_t>(g.size()), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[start] = 0;
    open.push({0.0, start});
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (d > dist[i]) continue;
        if (i != start && target(i)) {
            std::vector<int> path;
            for (int k = i; k != -1; k = parent[k]) path.push_back(k);
            std::reverse(path.begin(), path.end());
            return path;
        }
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (!passable(j)) continue;
            if (k >= 4 && !(passable(g.index(nx, c.y)) && passable(g.index(c.x, ny)))) continue;
            const double nd = d + (k < 4 ? 1.0 : std::sqrt(2.0));
            if (nd < dist[j]) {
                dist[j] = nd;
                parent[j] = i;
                open.push({nd, j});
            }
        }
    }
    return {};
}

}  // namespace coex
