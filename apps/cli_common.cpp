#include "cli_common.hpp"

#include <sstream>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex::cli {

void add_scene_options(CLI::App* cmd, SceneOptions& o, bool allow_belief) {
    auto* env = cmd->add_option("--env", o.env, "generated environment: maze, fence, random, outdoor");
    cmd->add_option("--seed", o.seed, "seed of the generated environment");
    add_size_option(cmd, o.size);
    auto* map = cmd->add_option("--map", o.map, "map file: ROS map_server .yaml or MovingAI .map");
    env->excludes(map);
    if (allow_belief) {
        auto* belief = cmd->add_option("--belief", o.belief, "belief map file (ROS .yaml or MovingAI .map), observed as is");
        belief->excludes(env);
        belief->excludes(map);
    }
    cmd->add_option("--map-resolution", o.map_options.map_resolution_m, "metres per MovingAI character");
    cmd->add_option("--obstacle-height", o.map_options.obstacle_height_m, "height of obstacles from 2D maps [m]")
        ->capture_default_str();
    cmd->add_option("--resolution", o.map_options.planning_resolution_m, "planning grid resolution [m/cell]")
        ->capture_default_str();
    cmd->add_option("--unknown", o.unknown,
                    "what the unknown cells of a map file are in the ground truth: auto (speckle and thin streaks take "
                    "their surroundings' state, the rest is outside behind a wall the sensors see), free, occupied or outside "
                    "(default: the map YAML's `unknown:`, else auto)");
    cmd->add_flag("--airspace-free", o.airspace_free,
                  "declare the airspace above a map file free (no obstacle reaches the UAV's altitude), so that the UAV "
                  "may fly over unknown cells; generated worlds always are");
}

WorldSize parse_world_size(const std::string& text) {
    if (text.empty()) return {};
    const Vec2 v = parse_xy(text, "--size");
    return {v.x, v.y};
}

void add_size_option(CLI::App* cmd, std::string& size) {
    cmd->add_option("--size", size, "W,H [m] of a generated world (default: the paper's, 20,20; outdoor 17,8), with the same density of obstacles");
}

SimConfig load_config_option(const std::string& path) { return path.empty() ? SimConfig{} : load_sim_config(path); }

SimConfig scene_config(const std::string& path, const Scene& scene) {
    SimConfig c = load_config_option(path);
    if (scene.world) c = c.for_world(scene.world->name());
    validate(c, path.empty() ? "default configuration" : path);
    return c;
}

void add_config_option(CLI::App* cmd, std::string& path) {
    cmd->add_option("--config", path, "YAML parameters of the vehicles (default: configs/paper.yaml; every key: coexplore params), as `run` takes them");
}

Scene load_scene(const SceneOptions& o) {
    if (!(o.map_options.planning_resolution_m > 0.0)) throw InputError("--resolution", 0, "must be positive");
    Scene scene;
    MapOptions map_options = o.map_options;
    if (!o.unknown.empty()) map_options.unknown = parse_unknown_cells(o.unknown, "--unknown");
    if (!o.env.empty()) {
        scene.world = generate_world(o.env, o.seed, parse_world_size(o.size));
    } else if (!o.map.empty()) {
        const SourceGrid source = load_source_grid(o.map, map_options);
        scene.start_from_file = source.start;
        scene.world = world_from_source(source, map_options);
    } else if (!o.belief.empty()) {
        scene.belief = belief_from_source(load_source_grid(o.belief, o.map_options), o.map_options);
        scene.airspace_free = o.airspace_free;
        return scene;
    } else {
        throw InputError("command line", 0, "give one of --env, --map" + std::string(" or --belief"));
    }
    if (o.airspace_free) scene.world->set_airspace_free(true);
    scene.belief = BeliefMap::for_world(*scene.world);
    scene.airspace_free = scene.world->airspace_free();
    return scene;
}

Vec2 parse_xy(const std::string& text, const std::string& option) {
    std::istringstream in(text);
    Vec2 p;
    char comma = 0;
    if (!(in >> p.x >> comma >> p.y) || comma != ',' || !(in >> std::ws).eof())
        throw InputError(option, 0, "expected X,Y in metres, got '" + text + "'");
    return p;
}

void check_pose(const Scene& scene, Vec2 p, const std::string& option) {
    const GridGeometry& g = scene.geometry();
    const Cell c = g.cell_at(p);
    if (!g.contains(c)) {
        std::ostringstream s;
        s << "pose (" << p.x << ", " << p.y << ") is outside the map [" << g.origin_x_m << ", " << g.origin_x_m + g.width_m()
          << "] x [" << g.origin_y_m << ", " << g.origin_y_m + g.height_m() << "]";
        throw InputError(option, 0, s.str());
    }
    const int i = g.index(c);
    const bool blocked = scene.world ? !scene.world->is_free(i)
                                     : (scene.belief.state(i) == CellState::Occupied || scene.belief.state(i) == CellState::Outside);
    if (blocked) throw InputError(option, 0, "pose is inside an obstacle or outside the explorable area");
}

void write_json(const std::string& path, const nlohmann::json& j) { write_file_atomically(path, j.dump(2) + "\n"); }

}  // namespace coex::cli
