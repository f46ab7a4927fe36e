#pragma once
// Parameters of a simulated exploration, loaded from YAML (configs/paper.yaml holds the
// paper's values, which are also the defaults) and validated: unknown keys and bad values are
// errors naming the file, the line and the key.
#include <string>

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

/// Reads and validates a YAML file; throws InputError "FILE:LINE: key 'a.b': ...".
SimConfig load_sim_config(const std::string& path);
/// Throws InputError naming the first invalid key (source names the origin in the message).
void validate(const SimConfig& c, const std::string& source);

}  // namespace coex
