#pragma once
// Where a vehicle starts on a map that does not say: the free cell with room for the UGV nearest
// the map's lower-left corner, inside the largest region the UGV can drive in. The first free
// cell of the file (the old rule) is often a pocket of a few cells that the UGV cannot leave.
#include <optional>
#include <vector>

#include "coexplore/map/world.hpp"

namespace coex {

struct StartChoice {
    Vec2 position;             ///< centre of the chosen cell [m]
    int region_cells = 0;      ///< cells of the traversable region it lies in
    int regions = 0;           ///< traversable regions of the map (4-connected)
};

/// Traversable cells: free and explorable cells whose disk of clearance_m holds only free,
/// explorable cells (the configuration space of a round vehicle; the grid border counts as an
/// obstacle). Among the 4-connected regions of traversable cells the largest is taken (ties:
/// the first found scanning from the lower-left corner); in it, the cell whose centre is nearest
/// the lower-left corner of the map (ties: lowest y, then x). Nothing when no cell is
/// traversable.
std::optional<StartChoice> choose_start(const World& world, double clearance_m);

/// Starts for a team of `count` round vehicles beside `first` (which comes first): cells with
/// room for clearance_m whose centres lie at least spacing_m from every start chosen before,
/// taken in the order of their 4-connected grid distance from `first` (ties: index order), so
/// that all lie in its region and near it. Fewer than `count` when the region holds fewer.
std::vector<Vec2> spread_starts(const World& world, Vec2 first, int count, double clearance_m, double spacing_m);

}  // namespace coex
