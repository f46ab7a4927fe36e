#include "coexplore_ros/node_params.hpp"

#include <cctype>

#include "coexplore/map/source_grid.hpp"
#include "coexplore/map/start_pose.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/util/error.hpp"

namespace coex::ros1 {

NodeParams read_params(const ros::NodeHandle& nh) {
    NodeParams p;
    nh.param("env", p.env, p.env);
    nh.param("seed", p.seed, p.seed);
    nh.param("size_w", p.size_w_m, p.size_w_m);
    nh.param("size_h", p.size_h_m, p.size_h_m);
    nh.param("map", p.map, p.map);
    nh.param("map_resolution", p.map_resolution_m, p.map_resolution_m);
    nh.param("airspace_free", p.airspace_free, p.airspace_free);
    nh.param("unknown", p.unknown, p.unknown);
    nh.param("config", p.config, p.config);
    nh.param("mode", p.mode, p.mode);
    nh.param("ugvs", p.ugvs, p.ugvs);
    nh.param("uavs", p.uavs, p.uavs);
    nh.param("lockstep", p.lockstep, p.lockstep);
    nh.param("ugv_names", p.ugv_names, p.ugv_names);
    nh.param("uav_names", p.uav_names, p.uav_names);
    nh.param("time_limit", p.time_limit_s, p.time_limit_s);
    nh.param("planner", p.planner, p.planner);
    if (!p.env.empty() && !p.map.empty()) throw InputError("~env/~map", 0, "give at most one of ~env and ~map");
    if (p.seed < 0) throw InputError("~seed", 0, "must not be negative");
    if (p.ugvs < 0 || p.ugvs > 16 || p.uavs < 0 || p.uavs > 16) throw InputError("~ugvs/~uavs", 0, "expected 0 to 16 of each");
    if (p.time_limit_s < 0) throw InputError("~time_limit", 0, "must not be negative");
    parse_team_mode(p.mode);
    parse_planner_kind(p.planner);
    return p;
}

LoadedWorld load_world(const NodeParams& p) {
    LoadedWorld w;
    if (p.env.empty() && p.map.empty()) {
        w.world = World(GridGeometry{1, 1, 0.1, 0, 0});  // a robot's: no ground truth, only a name for the configuration
    } else if (!p.env.empty()) {
        w.world = generate_world(p.env, static_cast<std::uint64_t>(p.seed), WorldSize{p.size_w_m, p.size_h_m});
    } else {
        MapOptions o;
        o.map_resolution_m = p.map_resolution_m;
        if (!p.unknown.empty()) o.unknown = parse_unknown_cells(p.unknown, "~unknown");
        const SourceGrid source = load_source_grid(p.map, o);
        w.start_from_file = source.start;
        w.world = world_from_source(source, o);
    }
    if (p.airspace_free) w.world.set_airspace_free(true);
    return w;
}

SimConfig load_config(const NodeParams& p, const World& world) {
    SimConfig c = p.config.empty() ? SimConfig{} : load_sim_config(p.config);
    if (p.time_limit_s > 0) c.sim.time_limit_s = p.time_limit_s;
    c = c.for_world(world.name());
    validate(c, p.config.empty() ? "default configuration" : p.config);
    return c;
}

RunOptions run_options(const NodeParams& p, const LoadedWorld& w, const SimConfig& c) {
    RunOptions o;
    o.mode = parse_team_mode(p.mode);
    o.planner = parse_planner_kind(p.planner);
    o.config = c;
    o.ugvs = p.ugvs;
    o.uavs = p.uavs;
    if (w.start_from_file) {
        o.ugv_starts.push_back(*w.start_from_file);
        o.ugv_start_source = p.map + " (its start:)";
    }
    if (o.ugv_starts.empty() && !p.map.empty()) {
        const double clearance = o.mode == TeamMode::UavOnly ? 0.0 : c.ugv.planning_radius_m();
        const std::optional<StartChoice> s = choose_start(w.world, clearance);
        if (!s) throw InputError(p.map, 0, "no free cell with room for the UGV: nowhere to start");
        o.ugv_starts.push_back(s->position);
    }
    return o;
}

namespace {
std::vector<std::string> split_names(const std::string& text) {
    std::vector<std::string> out;
    std::size_t s = 0;
    while (s <= text.size()) {
        const std::size_t e = text.find(',', s);
        out.push_back(text.substr(s, e == std::string::npos ? std::string::npos : e - s));
        if (e == std::string::npos) break;
        s = e + 1;
    }
    return out;
}

// A name is a ROS graph name: letters, digits and underscores, beginning with a letter.
bool graph_name(const std::string& n) {
    if (n.empty() || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
    for (char ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') return false;
    return true;
}
}  // namespace

std::vector<TeamMember> team_of(const NodeParams& p, const SimConfig& c) {
    const TeamMode mode = parse_team_mode(p.mode);
    const int ugvs = mode == TeamMode::UavOnly ? 0 : p.ugvs, uavs = mode == TeamMode::UgvOnly ? 0 : p.uavs;
    std::vector<TeamMember> team = default_team(ugvs, uavs, c);
    const std::string* given[2] = {&p.ugv_names, &p.uav_names};
    const int counts[2] = {ugvs, uavs};
    const char* param[2] = {"~ugv_names", "~uav_names"};
    for (int kind = 0, offset = 0; kind < 2; offset += counts[kind], ++kind) {
        if (given[kind]->empty()) continue;
        const std::vector<std::string> names = split_names(*given[kind]);
        if (static_cast<int>(names.size()) != counts[kind])
            throw InputError(param[kind], 0, std::to_string(names.size()) + " names for " + std::to_string(counts[kind]) + " vehicles");
        for (int k = 0; k < counts[kind]; ++k) {
            if (!graph_name(names[k])) throw InputError(param[kind], 0, "'" + names[k] + "' is not a name of letters, digits and underscores");
            team[offset + k].name = names[k];
        }
    }
    for (std::size_t i = 0; i < team.size(); ++i)
        for (std::size_t j = i + 1; j < team.size(); ++j)
            if (team[i].name == team[j].name) throw InputError("~ugv_names/~uav_names", 0, "two vehicles are called '" + team[i].name + "'");
    return team;
}

}  // namespace coex::ros1
