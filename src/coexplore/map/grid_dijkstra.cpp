#include "coexplore/map/grid_dijkstra.hpp"

namespace coex {

GridDijkstra grid_dijkstra(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                           const std::function<bool(int, double)>& settle) {
    return grid_dijkstra_inline(g, start, passable, [&](int i, double d) { return !settle || settle(i, d); });
}

}  // namespace coex
