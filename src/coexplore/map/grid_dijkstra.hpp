#pragma once
// Shortest grid paths (Dijkstra) over 8-connected cells, without cutting corners: a diagonal
// step needs both cells beside it passable. Step lengths 1 and sqrt 2, in cells.
#include <functional>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

struct GridDijkstra {
    std::vector<double> distance_cells;  ///< infinity where unreached
    std::vector<int> parent;             ///< -1 at the start and where unreached
    int stopped_at = -1;                 ///< the cell at which settle() returned false, if any
};

/// Settles cells in order of distance from start; settle(i, d) may return false to stop there.
GridDijkstra grid_dijkstra(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                           const std::function<bool(int, double)>& settle = {});

}  // namespace coex
