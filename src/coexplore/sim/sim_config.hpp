#pragma once
// Parameters of a simulated exploration, loaded from YAML (configs/paper.yaml holds the
// paper's values, which are also the defaults) and validated: unknown keys and bad values are
// errors naming the file, the line and the key.
#include <string>
#include <vector>

#include "coexplore/team/team_config.hpp"

namespace coex {

struct SimConfig {
    struct Sim {
        double time_step_s = 0.05;
        double sensor_rate_hz = 10.0;
        double time_limit_s = 900.0;
        double stop_progress = 0.99;
    } sim;
    UgvConfig ugv;
    UavConfig uav;
    TeamConfig team;
    struct Outdoor {
        double ugv_max_speed_mps = 0.5;
        double camera_footprint_m = 2.0;
    } outdoor;

    /// The configuration for a world: the outdoor site gets its slower UGV and smaller footprint.
    SimConfig for_world(const std::string& world_name) const;
};

/// One key of the configuration as the reference lists it (sim/sim_config.cpp declares each
/// once: its place, range and meaning; its default is SimConfig's).
struct ConfigKey {
    std::string key;            ///< section.name
    std::string unit;           ///< from the name's suffix: m, s, m/s, m/s^2, deg, Hz; "-" without one
    std::string default_value;  ///< as YAML would write it
    std::string range;          ///< "> 0 and <= 10", "true or false", "auto, direct, ..."
    std::string doc;
};
/// Every key, sections in the order sim, ugv, uav, team, outdoor, keys by name; the values
/// (default_value) are those of `values`.
std::vector<ConfigKey> config_reference(const SimConfig& values = SimConfig{});
/// The reference as a Markdown table (`coexplore params`, the README's configuration reference).
std::string config_reference_markdown();

/// Reads and validates a YAML file; throws InputError "FILE:LINE: key 'a.b': ...".
SimConfig load_sim_config(const std::string& path);
/// Throws InputError naming the first invalid key (source names the origin in the message).
void validate(const SimConfig& c, const std::string& source);

}  // namespace coex
