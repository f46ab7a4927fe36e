#pragma once
// What the three nodes read from the parameter server, declared once: the world (as `coexplore
// run` takes it), the configuration file and the team. Private parameters (~name).
#include <optional>
#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "coexplore/map/world.hpp"
#include "coexplore/sim/sim_config.hpp"
#include "coexplore/sim/simulator.hpp"
#include "coexplore_ros/explorer_core.hpp"

namespace coex::ros1 {

struct NodeParams {
    // The world, as `run` takes it: a generated one or a map file.
    std::string env;           ///< ~env: maze | fence | random | outdoor
    int seed = 1;              ///< ~seed
    double size_w_m = 0, size_h_m = 0;  ///< ~size_w, ~size_h [m] of a generated world (0: the paper's)
    std::string map;           ///< ~map: a ROS map YAML or a MovingAI .map file
    double map_resolution_m = 0;  ///< ~map_resolution [m] per character of a MovingAI map
    bool airspace_free = false;   ///< ~airspace_free
    std::string unknown;          ///< ~unknown: auto, free, occupied or outside (empty: the map YAML's, else auto)
    std::string config;        ///< ~config: the YAML of `run --config` (empty: the defaults)
    std::string mode = "collab";  ///< ~mode: collab | ugv | uav
    int ugvs = 1, uavs = 1;    ///< ~ugvs, ~uavs
    std::string ugv_names, uav_names;  ///< ~ugv_names, ~uav_names: comma-separated, one per vehicle (default: as run names them)
    bool lockstep = true;      ///< ~lockstep: the sim waits for the explorer at every frame
    double time_limit_s = 0;   ///< ~time_limit [s] (0: sim.time_limit_s of the config)
    std::string planner = "paper";  ///< ~planner: paper | nearest
};

/// Reads the parameters; throws InputError naming the parameter when one is invalid.
NodeParams read_params(const ros::NodeHandle& private_nh);

/// The world of the parameters (generate_world or the map file), with the map file's start;
/// without ~env and ~map (robots) an empty one.
struct LoadedWorld {
    World world;
    std::optional<Vec2> start_from_file;
};
LoadedWorld load_world(const NodeParams& p);
/// The configuration of the parameters, adapted to the world and validated (time_limit applied).
SimConfig load_config(const NodeParams& p, const World& world);
/// RunOptions as `run` builds them (mode, team, starts for map files).
RunOptions run_options(const NodeParams& p, const LoadedWorld& w, const SimConfig& c);
/// The team: names and kinds as `run` names them.
std::vector<TeamMember> team_of(const NodeParams& p, const SimConfig& c);

}  // namespace coex::ros1
