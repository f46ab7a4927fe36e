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

/// The size of a generated world [m]; 0 x 0: the paper's (20 m x 20 m; outdoor 17 m x 8 m).
struct WorldSize {
    double width_m = 0, height_m = 0;
};
/// The paper's size of an environment.
WorldSize paper_size(const std::string& name);
/// Smallest side a generated world may have [m] (the start region and a maze cell), and the largest
/// (kMaxGridCells at 0.1 m).
inline constexpr double kMinWorldSide = 5.0, kMaxWorldSide = 500.0;

/// Throws InputError for an unknown name or a size out of range. At another size than the
/// paper's, the generators keep its density (obstacles per square metre, maze cells of 2.2 m,
/// the fences' and the outdoor site's margins) and its clearance; at the paper's size they give
/// the paper's worlds, bit for bit.
World generate_world(const std::string& name, std::uint64_t seed, WorldSize size = {});

World generate_maze(std::uint64_t seed, WorldSize size = {});
World generate_fence(std::uint64_t seed, WorldSize size = {});
World generate_random(std::uint64_t seed, WorldSize size = {});
World generate_outdoor(std::uint64_t seed, WorldSize size = {});

/// Turns every free cell farther than its radius + 0.2 m from every position that a round UGV
/// starting at world.start() can reach into an obstacle (of the height of a neighbouring obstacle), so that all free space is
/// reachable. Returns the number of cells filled.
int fill_unreachable_free_space(World& world, double ugv_radius_m);

}  // namespace coex
