#include "coexplore/sim/sim_config.hpp"

#include <yaml-cpp/yaml.h>

#include "coexplore/util/yaml_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <vector>
#include <map>

#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// One key of the configuration, declared once: where its value lives (its default is the
// struct's), its range, and what it means.
struct Field {
    double* value = nullptr;
    double min = 0;        // inclusive lower bound
    bool strict = false;   // min is exclusive
    double max = 0;        // inclusive upper bound
    bool* flag = nullptr;  // a true / false key instead of a number
    std::string* text = nullptr;  // a word key instead of a number, one of choices
    std::vector<std::string> choices = {};
    std::string doc;
};

Field number(double* v, double min, bool strict, double max, std::string doc) {
    Field f;
    f.value = v;
    f.min = min;
    f.strict = strict;
    f.max = max;
    f.doc = std::move(doc);
    return f;
}

Field flag(bool* b, std::string doc) {
    Field f;
    f.flag = b;
    f.doc = std::move(doc);
    return f;
}

Field word(std::string* t, std::vector<std::string> choices, std::string doc) {
    Field f;
    f.text = t;
    f.choices = std::move(choices);
    f.doc = std::move(doc);
    return f;
}

std::map<std::string, std::map<std::string, Field>> fields(SimConfig& c) {
    constexpr double inf = 1e300;
    return {
        {"sim",
         {{"time_step_s", number(&c.sim.time_step_s, 0, true, 10, "fixed simulation step")},
          {"sensor_rate_hz", number(&c.sim.sensor_rate_hz, 0, true, 1000, "laser and camera frame rate (the team decides at every frame)")},
          {"time_limit_s", number(&c.sim.time_limit_s, 0, true, 1e7, "a run stops here at the latest")},
          {"stop_progress", number(&c.sim.stop_progress, 0, true, 1, "a run also stops once this fraction of the explorable cells is observed")}}},
        {"ugv",
         {{"radius_m", number(&c.ugv.radius_m, 0, true, 10, "body radius (collision check)")},
          {"safety_margin_m", number(&c.ugv.safety_margin_m, 0, false, 10, "added to the radius for planning: the inflation of the configuration space")},
          {"max_speed_mps", number(&c.ugv.max_speed_mps, 0, true, 100, "speed limit (Euclidean)")},
          {"max_accel_mps2", number(&c.ugv.max_accel_mps2, 0, true, 100, "acceleration limit (Euclidean)")},
          {"laser_range_m", number(&c.ugv.laser_range_m, 0, true, 1000, "range of the 360-degree laser")},
          {"laser_resolution_deg", number(&c.ugv.laser_resolution_deg, 0, true, 90, "angle between laser rays")},
          {"replan_period_s", number(&c.ugv.replan_period_s, 0, true, inf, "regular replanning; also on arrival, a lost target or an unsafe trajectory")},
          {"uav_claim_radius_m", number(&c.ugv.uav_claim_radius_m, 0, false, 1000, "frontier-A cells this close to the UAV's target are left to the UAV (0: off)")},
          {"allocation_fraction", number(&c.ugv.allocation_fraction, 0, true, 1, "Bernstein time allocation: a trapezoid at this fraction of the limits")},
          {"max_piece_duration_s", number(&c.ugv.max_piece_duration_s, 0, false, 1e6, "Bernstein pieces longer than this are split (0: one piece per corridor box)")},
          {"field_solver", word(&c.ugv.field_solver, {"auto", "direct", "multigrid", "sor"}, "how the harmonic field is solved: direct (multifrontal, fronts kept between plans), auto (multigrid where it resolves the field, else direct), multigrid, sor")}}},
        {"uav",
         {{"altitude_m", number(&c.uav.altitude_m, 0, true, 1000, "flight altitude; obstacles taller than it less 0.2 m are no-fly")},
          {"max_speed_mps", number(&c.uav.max_speed_mps, 0, true, 100, "speed limit (of the trajectories; the primitives' too with saturate_primitive_speed, else per axis)")},
          {"max_accel_mps2", number(&c.uav.max_accel_mps2, 0, true, 100, "acceleration limit; the primitives' levels span plus and minus it")},
          {"fov_x_deg", number(&c.uav.fov_x_deg, 0, true, 179, "camera field of view across x")},
          {"fov_y_deg", number(&c.uav.fov_y_deg, 0, true, 179, "camera field of view across y")},
          {"replan_period_s", number(&c.uav.replan_period_s, 0, true, inf, "regular replanning (also during a flight to a global target)")},
          {"primitive_duration_s", number(&c.uav.primitive_duration_s, 0, true, 100, "tau of one motion primitive (depth 2: a horizon of twice this)")},
          {"saturate_primitive_speed", flag(&c.uav.saturate_primitive_speed, "a motion primitive that would end over the speed limit ends at the nearest velocity within it (its end velocity scaled onto the limit) instead of being trimmed (the paper's Fig. 3)")},
          {"commit_s", number(&c.uav.commit_s, 0, false, 100, "without --airspace-free: a primitive path may go on over unknown cells when its first commit_s + 0.1 s and a stop from there stay over seen flyable cells; the UAV then replans every commit_s and brakes to that stop if the replan fails (at most primitive_duration_s - 0.1; 0: only over seen cells)")},
          {"accel_weight", number(&c.uav.accel_weight, 0, false, 1e6, "r of R = r I in Eq. cost")},
          {"time_weight", number(&c.uav.time_weight, 0, true, 1e6, "rho in Eq. cost")},
          {"ugv_claim_radius_m", number(&c.uav.ugv_claim_radius_m, 0, false, 1000, "frontier-A and unknown cells this close to the UGV's target give the UAV no gain")},
          {"weight_frontier_a", number(&c.uav.weight_frontier_a, 0, false, 1e6, "Eq. UAV_info_gain: weight of a frontier-A cell (free next to unknown)")},
          {"weight_frontier_b", number(&c.uav.weight_frontier_b, 0, false, 1e6, "Eq. UAV_info_gain: weight of a frontier-B cell (obstacle top next to unknown)")},
          {"weight_unknown", number(&c.uav.weight_unknown, 0, false, 1e6, "Eq. UAV_info_gain: weight of an unknown cell (the paper: 0.01)")},
          {"allocation_fraction", number(&c.uav.allocation_fraction, 0, true, 1, "minimum-jerk time allocation: a trapezoid at this fraction of the limits")},
          {"global_rate_factor", number(&c.uav.global_rate_factor, 0, false, 1e6, "the global target also wins when it gains this many times more per second than the best primitive (0: the paper, only as the fallback)")},
          {"height_aware_prediction", flag(&c.uav.height_aware_prediction, "predict what a pose sees with the cells' expected surface heights (the rule for giving up on cells as hopeless always uses them)")},
          {"unseen_obstacle_height_m", number(&c.uav.unseen_obstacle_height_m, 0, false, 1000, "expected height of an obstacle only the laser has seen (for height_aware_prediction and the hopeless rule)")},
          {"hidden_floor_misses_occluded", flag(&c.uav.hidden_floor_misses_occluded, "an unknown cell expected at its neighbours' top, missed where that top was in view but a known obstacle hid the floor beneath it, counts as an occluded miss (it may be floor between walls, seen only from nearer)")},
          {"raise_missed_tops", flag(&c.uav.raise_missed_tops, "an unknown cell the camera missed where the ground was in view but a top of unseen_obstacle_height_m was not is taken for such a top: predicted seen only from that top's footprint, and the miss does not count towards giving it up")}}},
        {"team",
         {{"ground_frontiers_to_ugv", flag(&c.team.ground_frontiers_to_ugv, "the paper's split: frontier-A cells the UGV can drive to give the UAV no gain")},
          {"region_rate_targets", flag(&c.team.region_rate_targets, "the UAV's global target: the unknown region it would clear fastest, not the best footprint per metre")},
          {"laser_preview_m", number(&c.team.laser_preview_m, 0, false, 1000, "the UAV leaves to the UGV what its laser is expected to see along the next this many metres of its trajectory (0: off)")},
          {"laser_preview_unknown_m", number(&c.team.laser_preview_unknown_m, 0, false, 1000, "the preview's rays stop after this much unknown space")},
          {"far_from_ugv_gain", number(&c.team.far_from_ugv_gain, 0, false, 1000, "the UAV's gains weigh 1 + this x min(d / far_from_ugv_distance_m, 1), d the UGV's driving distance (0: off)")},
          {"far_from_ugv_distance_m", number(&c.team.far_from_ugv_distance_m, 0, true, 1e6, "the driving distance at which that weight saturates")},
          {"same_kind_claim_radius_m", number(&c.team.same_kind_claim_radius_m, 0, false, 1000, "several vehicles of a kind: each leaves to the others what lies within this of their targets (UGVs: frontier cells; UAVs: gains)")},
          {"uav_altitude_step_m", number(&c.team.uav_altitude_step_m, 0, true, 100, "several UAVs: the k-th (from 0) flies k times this above uav.altitude_m")},
          {"ugv_partition", flag(&c.team.ugv_partition, "several UGVs: each frontier-A cell is the UGV's nearest by driving over known free cells, and a UGV plans to its own cells first")},
          {"uav_partition", flag(&c.team.uav_partition, "several UAVs: a cell nearer (straight line) to another UAV gives a UAV no gain, unless that leaves it without a target")},
          {"parallel_planning", flag(&c.team.parallel_planning, "the planning calls (and in the simulator each laser scan) run their independent halves on a second thread (the same decisions either way; false: one thread)")}}},
        {"outdoor",
         {{"ugv_max_speed_mps", number(&c.outdoor.ugv_max_speed_mps, 0, true, 100, "the UGV's speed limit on the outdoor site (Sec. 6.1)")},
          {"camera_footprint_m", number(&c.outdoor.camera_footprint_m, 0, true, 1000, "the camera footprint's side on the outdoor site (sets the field of view there)")}}},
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

std::string number_text(double v) {
    if (v >= 1e299) return "inf";
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

std::string unit_of(const std::string& key) {
    const std::pair<const char*, const char*> suffixes[] = {{"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_deg", "deg"}, {"_hz", "Hz"}, {"_m", "m"}, {"_s", "s"}};
    for (const auto& [suffix, unit] : suffixes) {
        const std::string s = suffix;
        if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return unit;
    }
    return "-";
}

}  // namespace

std::vector<ConfigKey> config_reference(const SimConfig& values) {
    SimConfig c = values;
    const auto table = fields(c);
    std::vector<ConfigKey> out;
    for (const char* section : {"sim", "ugv", "uav", "team", "outdoor"})
        for (const auto& [key, f] : table.at(section)) {
            ConfigKey k{std::string(section) + "." + key, unit_of(key), "", "", f.doc};
            if (f.flag) {
                k.default_value = *f.flag ? "true" : "false";
                k.range = "true or false";
            } else if (f.text) {
                k.default_value = *f.text;
                k.range = choices_text(f);
            } else {
                k.default_value = number_text(*f.value);
                k.range = (f.strict ? "> " : ">= ") + number_text(f.min) + (f.max >= 1e299 ? "" : " and <= " + number_text(f.max));
            }
            out.push_back(std::move(k));
        }
    return out;
}

std::string config_reference_markdown() {
    std::string s = "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
    for (const ConfigKey& k : config_reference())
        s += "| `" + k.key + "` | " + k.unit + " | " + k.default_value + " | " + k.range + " | " + k.doc + " |\n";
    return s;
}

namespace {
// The bounds that tie two keys together; `line`: where the error points (0: nowhere).
void check_keys_together(const SimConfig& config, const std::string& source, int line) {
    if (config.uav.commit_s > 0 && config.uav.commit_s + UavConfig::kCommitLate_s > config.uav.primitive_duration_s + 1e-12)
        throw InputError(source, line, "key 'uav.commit_s': must be at most uav.primitive_duration_s - 0.1 (or 0)");
}
}  // namespace

void validate(const SimConfig& config, const std::string& source) {
    SimConfig copy = config;
    for (const auto& [section, keys] : fields(copy))
        for (const auto& [key, f] : keys)
            if (f.text) {
                if (std::find(f.choices.begin(), f.choices.end(), *f.text) == f.choices.end())
                    throw InputError(source, 0, "key '" + section + "." + key + "': '" + *f.text + "' is not one of " + choices_text(f));
            } else if (!f.flag && !in_range(f, *f.value)) throw InputError(source, 0, "key '" + section + "." + key + "': " + bound_text(f));
    check_keys_together(config, source, 0);
}

SimConfig load_sim_config(const std::string& path) {
    const YAML::Node root = load_yaml_file(path);
    SimConfig c;
    if (root.IsNull()) return c;
    if (!root.IsMap()) throw InputError(path, 1, "expected a mapping of sections (sim, ugv, uav, team, outdoor)");
    auto table = fields(c);
    int commit_line = 0;  // the later of uav.commit_s and uav.primitive_duration_s, when given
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
            if (name == "uav" && (key == "commit_s" || key == "primitive_duration_s")) commit_line = std::max(commit_line, line);
        }
    }
    check_keys_together(c, path, commit_line);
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
