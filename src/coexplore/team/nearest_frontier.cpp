#include "coexplore/team/nearest_frontier.hpp"

#include <algorithm>

#include "coexplore/map/grid_dijkstra.hpp"

namespace coex {

std::vector<int> nearest_frontier_path(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                                       const std::function<bool(int)>& target) {
    const GridDijkstra d = grid_dijkstra(g, start, passable, [&](int i, double) { return i == start || !target(i); });
    if (d.stopped_at < 0) return {};
    std::vector<int> path;
    for (int k = d.stopped_at; k != -1; k = d.parent[k]) path.push_back(k);
    std::reverse(path.begin(), path.end());
    return path;
}

}  // namespace coex
