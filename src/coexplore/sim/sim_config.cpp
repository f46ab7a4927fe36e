#include "coexplore/sim/sim_config.hpp"

#include <yaml-cpp/yaml.h>

#include "coexplore/util/yaml_file.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <map>

#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

struct Field {
    double* value;
    double min;          // inclusive lower bound
    bool strict;         // min is exclusive
    double max;          // inclusive upper bound
    bool* flag = nullptr;  // a true / false key instead of a number
    std::string* text = nullptr;  // a word key instead of a number, one of choices
    std::vector<std::string> choices = {};
};

std::map<std::string, std::map<std::string, Field>> fields(SimConfig& c) {
    constexpr double inf = 1e300;
    return {
        {"sim",
         {{"time_step_s", {&c.sim.time_step_s, 0, true, 10}},
          {"sensor_rate_hz", {&c.sim.sensor_rate_hz, 0, true, 1000}},
          {"time_limit_s", {&c.sim.time_limit_s, 0, true, 1e7}},
          {"stop_progress", {&c.sim.stop_progress, 0, true, 1}}}},
        {"ugv",
         {{"radius_m", {&c.ugv.radius_m, 0, true, 10}},
          {"safety_margin_m", {&c.ugv.safety_margin_m, 0, false, 10}},
          {"max_speed_mps", {&c.ugv.max_speed_mps, 0, true, 100}},
          {"max_accel_mps2", {&c.ugv.max_accel_mps2, 0, true, 100}},
          {"laser_range_m", {&c.ugv.laser_range_m, 0, true, 1000}},
          {"laser_resolution_deg", {&c.ugv.laser_resolution_deg, 0, true, 90}},
          {"replan_period_s", {&c.ugv.replan_period_s, 0, true, inf}},
          {"uav_claim_radius_m", {&c.ugv.uav_claim_radius_m, 0, false, 1000}},
          {"allocation_fraction", {&c.ugv.allocation_fraction, 0, true, 1}},
          {"max_piece_duration_s", {&c.ugv.max_piece_duration_s, 0, false, 1e6}},
          {"field_solver", {nullptr, 0, false, 0, nullptr, &c.ugv.field_solver, {"auto", "direct", "multigrid", "sor"}}}}},
        {"uav",
         {{"altitude_m", {&c.uav.altitude_m, 0, true, 1000}},
          {"max_speed_mps", {&c.uav.max_speed_mps, 0, true, 100}},
          {"max_accel_mps2", {&c.uav.max_accel_mps2, 0, true, 100}},
          {"fov_x_deg", {&c.uav.fov_x_deg, 0, true, 179}},
          {"fov_y_deg", {&c.uav.fov_y_deg, 0, true, 179}},
          {"replan_period_s", {&c.uav.replan_period_s, 0, true, inf}},
          {"primitive_duration_s", {&c.uav.primitive_duration_s, 0, true, 100}},
          {"accel_weight", {&c.uav.accel_weight, 0, false, 1e6}},
          {"time_weight", {&c.uav.time_weight, 0, true, 1e6}},
          {"ugv_claim_radius_m", {&c.uav.ugv_claim_radius_m, 0, false, 1000}},
          {"weight_frontier_a", {&c.uav.weight_frontier_a, 0, false, 1e6}},
          {"weight_frontier_b", {&c.uav.weight_frontier_b, 0, false, 1e6}},
          {"weight_unknown", {&c.uav.weight_unknown, 0, false, 1e6}},
          {"allocation_fraction", {&c.uav.allocation_fraction, 0, true, 1}},
          {"global_rate_factor", {&c.uav.global_rate_factor, 0, false, 1e6}},
          {"height_aware_prediction", {nullptr, 0, false, 0, &c.uav.height_aware_prediction}},
          {"unseen_obstacle_height_m", {&c.uav.unseen_obstacle_height_m, 0, false, 1000}}}},
        {"team",
         {{"ground_frontiers_to_ugv", {nullptr, 0, false, 0, &c.team.ground_frontiers_to_ugv}},
          {"region_rate_targets", {nullptr, 0, false, 0, &c.team.region_rate_targets}},
          {"laser_preview_m", {&c.team.laser_preview_m, 0, false, 1000}},
          {"laser_preview_unknown_m", {&c.team.laser_preview_unknown_m, 0, false, 1000}},
          {"far_from_ugv_gain", {&c.team.far_from_ugv_gain, 0, false, 1000}},
          {"far_from_ugv_distance_m", {&c.team.far_from_ugv_distance_m, 0, true, 1e6}}}},
        {"outdoor",
         {{"ugv_max_speed_mps", {&c.outdoor.ugv_max_speed_mps, 0, true, 100}},
          {"camera_footprint_m", {&c.outdoor.camera_footprint_m, 0, true, 1000}}}},
    };
}

std::string bound_text(const Field& f) {
    std::string s = f.strict ? "must be > " : "must be >= ";
    s += std::to_string(f.min);
    s += " and <= " + std::to_string(f.max);
    return s;
}

std::string choices_text(const Field& f) {
    std::string s;
    for (const std::string& c : f.choices) s += (s.empty() ? "" : ", ") + c;
    return s;
}

bool in_range(const Field& f, double v) { return std::isfinite(v) && (f.strict ? v > f.min : v >= f.min) && v <= f.max; }

}  // namespace

void validate(const SimConfig& config, const std::string& source) {
    SimConfig copy = config;
    for (const auto& [section, keys] : fields(copy))
        for (const auto& [key, f] : keys)
            if (f.text) {
                if (std::find(f.choices.begin(), f.choices.end(), *f.text) == f.choices.end())
                    throw InputError(source, 0, "key '" + section + "." + key + "': '" + *f.text + "' is not one of " + choices_text(f));
            } else if (!f.flag && !in_range(f, *f.value)) throw InputError(source, 0, "key '" + section + "." + key + "': " + bound_text(f));
}

SimConfig load_sim_config(const std::string& path) {
    const YAML::Node root = load_yaml_file(path);
    SimConfig c;
    if (root.IsNull()) return c;
    if (!root.IsMap()) throw InputError(path, 1, "expected a mapping of sections (sim, ugv, uav, team, outdoor)");
    auto table = fields(c);
    // A key must be a plain word: a sequence or mapping as a key ("? [a, b]: 1") is refused.
    auto key_text = [&](const YAML::Node& key) {
        if (!key.IsScalar()) throw InputError(path, key.Mark().line + 1, "expected a key name");
        return key.Scalar();
    };
    for (const auto& section : root) {
        const std::string name = key_text(section.first);
        const auto it = table.find(name);
        if (it == table.end()) throw InputError(path, section.first.Mark().line + 1, "unknown key '" + name + "'");
        if (!section.second.IsMap()) throw InputError(path, section.second.Mark().line + 1, "key '" + name + "': expected a mapping");
        for (const auto& entry : section.second) {
            const std::string key = key_text(entry.first);
            const auto f = it->second.find(key);
            const int line = entry.first.Mark().line + 1;
            if (f == it->second.end()) throw InputError(path, line, "unknown key '" + name + "." + key + "'");
            if (f->second.flag) {
                try {
                    *f->second.flag = entry.second.as<bool>();
                } catch (const YAML::Exception&) {
                    throw InputError(path, line, "key '" + name + "." + key + "': expected true or false");
                }
                continue;
            }
            if (f->second.text) {
                std::string word;
                try {
                    word = entry.second.as<std::string>();
                } catch (const YAML::Exception&) {
                    throw InputError(path, line, "key '" + name + "." + key + "': expected one of " + choices_text(f->second));
                }
                const auto& ch = f->second.choices;
                if (std::find(ch.begin(), ch.end(), word) == ch.end())
                    throw InputError(path, line, "key '" + name + "." + key + "': '" + word + "' is not one of " + choices_text(f->second));
                *f->second.text = word;
                continue;
            }
            double v = 0;
            try {
                v = entry.second.as<double>();
            } catch (const YAML::Exception&) {
                throw InputError(path, line, "key '" + name + "." + key + "': expected a number");
            }
            if (!in_range(f->second, v)) throw InputError(path, line, "key '" + name + "." + key + "': " + bound_text(f->second));
            *f->second.value = v;
        }
    }
    return c;
}

SimConfig SimConfig::for_world(const std::string& world_name) const {
    SimConfig c = *this;
    if (world_name == "outdoor") {
        c.ugv.max_speed_mps = outdoor.ugv_max_speed_mps;
        c.uav.fov_x_deg = c.uav.fov_y_deg = fov_for_footprint_deg(outdoor.camera_footprint_m, uav.altitude_m);
    }
    return c;
}

}  // namespace coex
