#pragma once
// The paper's simulation environments (Sec. 6.2): 20 m x 20 m at 0.1 m (outdoor: 17 m x 8 m),
// seeded and deterministic. Start region in the lower-left corner free, every free cell
// reachable by a UGV that keeps 0.45 m from obstacles (the simulator's radius 0.3 m plus its
// safety margin 0.15 m), obstacle heights 0.3 to 1.8 m, airspace at 2 m free.
#include <cstdint>
#include <string>
#include <vector>

#include "coexplore/map/world.hpp"

namespace coex {

/// Clearance [m] at which the generators keep all free space connected to the start: the
/// simulator's UGV radius plus its safety margin (UgvConfig::planning_radius_m; a test ties
/// the two, since the map layer cannot depend on the simulator's configuration).
inline constexpr double kGeneratedWorldClearance = 0.45;

/// Names accepted by generate_world(): maze, fence, random, outdoor.
const std::vector<std::string>& environment_names();

/// Throws InputError for an unknown name.
World generate_world(const std::string& name, std::uint64_t seed);

World generate_maze(std::uint64_t seed);
World generate_fence(std::uint64_t seed);
World generate_random(std::uint64_t seed);
World generate_outdoor(std::uint64_t seed);

/// Turns every free cell farther than its radius + 0.2 m from every position that a round UGV
/// starting at world.start() can reach into an obstacle (of the height of a neighbouring obstacle), so that all free space is
/// reachable. Returns the number of cells filled.
int fill_unreachable_free_space(World& world, double ugv_radius_m);

}  // namespace coex
