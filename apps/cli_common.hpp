#pragma once
// Pieces shared by the coexplore sub-commands: where the world comes from, poses, JSON output.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>


#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/source_grid.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/sim/sim_config.hpp"

namespace coex::cli {

/// --env NAME [--seed N] | --map FILE [--map-resolution R] [--obstacle-height H] [--airspace-free] [--belief FILE]
struct SceneOptions {
    std::string env;
    std::uint64_t seed = 1;
    std::string size;  ///< --size W,H [m] of a generated world (empty: the paper's)
    std::string map;
    std::string belief;
    MapOptions map_options;
    std::string unknown;         ///< --unknown auto|free|occupied|outside (empty: the map's, else auto)
    bool airspace_free = false;  ///< --airspace-free: the UAV may fly over unknown cells of a map file
};

void add_scene_options(CLI::App* cmd, SceneOptions& o, bool allow_belief);

/// The scene: a ground-truth world (from --env or --map), or a belief map alone (--belief).
struct Scene {
    std::optional<World> world;
    BeliefMap belief;  ///< initial belief: for_world() of the world, or the --belief file
    GridGeometry geometry() const { return belief.geometry(); }
    bool airspace_free = false;
    std::optional<Vec2> start_from_file;  ///< the map file's `start: [x, y]`
};

Scene load_scene(const SceneOptions& o);

/// --config FILE as loaded (empty: the defaults, configs/paper.yaml), not yet adapted to a world.
SimConfig load_config_option(const std::string& path);
/// --config FILE (empty: the defaults, configs/paper.yaml), adapted to the scene's world
/// (SimConfig::for_world) and validated.
SimConfig scene_config(const std::string& path, const Scene& scene);
/// Adds --config to a planning command.
void add_config_option(CLI::App* cmd, std::string& path);

/// "X,Y" in metres; throws InputError naming the option.
Vec2 parse_xy(const std::string& text, const std::string& option);
/// --size W,H (empty: the paper's size).
WorldSize parse_world_size(const std::string& text);
/// Adds --size to a command that generates worlds.
void add_size_option(CLI::App* cmd, std::string& size);

/// Throws InputError when p is outside the map or inside an obstacle of the world (or an
/// occupied / outside cell of the belief map when there is no world).
void check_pose(const Scene& scene, Vec2 p, const std::string& option);

void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace coex::cli
