#pragma once
// The baseline planner for comparison (Yamauchi 1997): the shortest 8-connected grid path
// (Dijkstra) from the vehicle to the closest frontier cell it may enter.
#include <functional>
#include <vector>

#include "coexplore/frontier/frontier_map.hpp"

namespace coex {

/// passable(i): the vehicle may move through cell i; target(i): cell i is a frontier it wants.
/// Returns the cell chain from start to the closest target, empty when none is reachable.
std::vector<int> nearest_frontier_path(const GridGeometry& g, int start, const std::function<bool(int)>& passable,
                                       const std::function<bool(int)>& target);

}  // namespace coex
