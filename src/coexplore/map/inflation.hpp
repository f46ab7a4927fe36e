#pragma once
// Configuration space of a round ground vehicle: a cell is blocked when an obstacle cell (or
// the grid border) lies within the vehicle radius of its centre.
#include <cstdint>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// Offsets (dx, dy) of the cells whose centres lie within radius_m of a cell centre.
std::vector<Cell> disk_offsets(double radius_m, double resolution_m);

/// blocked: 1 for cells a vehicle centre may not occupy as obstacles. Returns the blocked mask
/// dilated by the disk of radius_m; cells within radius_m of the grid border are blocked too.
std::vector<std::uint8_t> inflate(const GridGeometry& g, const std::vector<std::uint8_t>& blocked, double radius_m);

/// 4-connected flood fill over cells with passable[i] != 0, from start. Returns 1 for reached.
std::vector<std::uint8_t> flood_fill(const GridGeometry& g, const std::vector<std::uint8_t>& passable, int start);

}  // namespace coex
