#pragma once
// What the unknown cells of a map file are in the ground truth (issue 18, item 3).
//
// A map built by SLAM leaves cells unknown where no beam ended or passed: speckle and thin
// streaks inside rooms and along walls, the unmapped exterior, and rooms behind closed doors.
// The ground truth must never make a cell solid for the collision check yet invisible to the
// sensors and ignored by the planners' clearance. The rule, for every mode:
//   1. the mode settles some unknown cells as free or occupied (at the file's resolution);
//   2. the rest stays outside the explorable area;
//   3. at the planning resolution, every outside cell that touches a free cell (8-neighbours)
//      becomes an obstacle: the edge of the explorable area is a wall that the laser sees, the
//      planners keep their clearance from, and the collision check counts. Nothing else that is
//      outside can be reached or seen through that wall.
#include <cstdint>
#include <optional>
#include <string>

#include "coexplore/map/world.hpp"

namespace coex {

struct SourceGrid;

enum class UnknownCells : std::uint8_t {
    Auto,      ///< speckle and thin streaks take the state of their known border; the rest is outside
    Free,      ///< every unknown cell is free
    Occupied,  ///< every unknown cell is an obstacle
    Outside,   ///< every unknown cell is outside (its edge becomes a wall)
};

std::string to_string(UnknownCells u);
/// "auto", "free", "occupied" or "outside"; anything else throws InputError(where, line).
UnknownCells parse_unknown_cells(const std::string& text, const std::string& where, int line = 0);

/// The speckle rule of UnknownCells::Auto, at the file's resolution.
struct SpeckleRule {
    /// An unknown cell no farther than this from a known cell (chessboard distance, in whole
    /// cells) and not within it of an unknown cell farther away is part of a thin streak [m].
    /// 0.1 m: streaks up to 0.2 m wide, what a SLAM beam pattern leaves between rays.
    double thin_half_width_m = 0.1;
    /// An unknown blob enclosed by known cells (not touching the map's edge) with at most this
    /// area is speckle [m^2]: 1 m^2 holds no room worth exploring (two UGV planning disks).
    double max_blob_area_m2 = 1.0;
};

/// Settles the unknown cells of `grid` by `mode` (step 1 above), in place. Auto: an unknown
/// cell in a thin streak (see SpeckleRule) or in a small enclosed blob becomes free when at
/// least as many of its component's known 4-neighbours are free as occupied, else occupied;
/// other unknown cells stay unknown (outside). Heights of new obstacles: `obstacle_height_m`.
void settle_unknown_cells(SourceGrid& grid, UnknownCells mode, double obstacle_height_m, const SpeckleRule& rule = {});

/// Step 3 above, on a world at the planning resolution: every outside cell with a free
/// 8-neighbour becomes an obstacle of `obstacle_height_m`. Returns how many changed.
int wall_in_outside(World& world, double obstacle_height_m);

}  // namespace coex
