#pragma once
// Per-cell arrays reset over a box of the grid only (the UAV's plan window, the last window of
// the unknown regions): a row at a time, so the cost is the box's area, not the map's.
#include <algorithm>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// values[i] = value for every cell i of box (an empty box changes nothing). values (a
/// std::vector or a ZeroedArray of T) holds one entry per cell of g, and box lies in g.
template <typename T, typename PerCell>
void fill_box(const GridGeometry& g, const GridBox& box, T value, PerCell& values) {
    if (box.empty()) return;
    for (int y = box.y0; y < box.y1; ++y) std::fill_n(values.data() + g.index(box.x0, y), box.x1 - box.x0, value);
}

}  // namespace coex
