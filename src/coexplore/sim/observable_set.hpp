#pragma once
// The reference for what a team can explore (issue 18, item 1): from the ground truth, the
// cells each kind of vehicle could observe from some pose it can reach. Coverage is then
// observed / observable, a figure that reaches 1 on any map, unlike progress (observed /
// explorable), which stays below 1 where rooms are shut or obstacles hide cells.
//
// UGV: its poses are the cells of the 4-connected component of its start in which the body
// disk of the planning radius touches no obstacle, outside cell or the map's edge (the domain of
// the harmonic field, Sec. III-B). From poses spread over that component, no cell of it more
// than `pose_spacing_m` (chessboard) from one, the laser is cast as the simulator casts it, with
// rays at least as dense as one cell at full range. Every cell reported is truly observable
// (a lower bound of the set); the spacing and ray density only decide how tight it is.
//
// UAV: its poses are the cell centres of the 8-connected component of its start over which it
// may fly (explorable, and an obstacle at most altitude - no-fly margin tall). A cell of
// surface height z (0 for ground) is observable when z is below the camera and some pose lies
// within (h - z) tan(fov / 2) of it on both axes (DepthCamera::surface_in_view). Occlusion by
// other obstacles is ignored, so this is an upper bound of what the camera can see; a
// downward camera above a flyable cell sees that cell, so the bound is tight where everything
// low is flyable.
//
// Cost: the UGV part is one scan per pose (about one pose per 10 reachable cells with the
// default 0.3 m spacing), on two threads; the UAV part is linear in the map (a summed-area
// table of the poses).
#include <cstdint>
#include <vector>

#include "coexplore/map/world.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"

namespace coex {

struct UgvReach {
    double planning_radius_m = 0.45;  ///< the body disk that must be clear at a pose [m]
    LaserParams laser;
    double pose_spacing_m = 0.3;      ///< every reachable cell is within this of a pose [m]
    /// Threads that cast the poses' rays, 1 or 2 (the poses in two halves; the cells are the
    /// same, a union). Two from 64 poses on: 1.5 s of Berlin_1_256's 1.8 s at 0.3 m is the scans.
    int threads = 2;
};

struct UavReach {
    CameraParams camera;              ///< altitude and field of view
    double no_fly_margin_m = 0.2;     ///< obstacles taller than altitude - margin are not flown over [m]
};

/// Cells (flag per cell) observable by UGVs starting at `starts`.
std::vector<std::uint8_t> ugv_observable(const World& world, const std::vector<Vec2>& starts, const UgvReach& reach);

/// Cells (flag per cell) observable by UAVs starting at `starts`.
std::vector<std::uint8_t> uav_observable(const World& world, const std::vector<Vec2>& starts, const UavReach& reach);

/// Cells with a flag set.
int count_set(const std::vector<std::uint8_t>& flags);

}  // namespace coex
