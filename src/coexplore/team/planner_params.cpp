#include "coexplore/team/planner_params.hpp"

#include <algorithm>

namespace coex {

UgvPlannerParams ugv_planner_params(const UgvConfig& ugv) {
    UgvPlannerParams p;
    p.radius_m = ugv.planning_radius_m();
    p.solver = parse_field_solver(ugv.field_solver);
    return p;
}

BernsteinParams ugv_trajectory_params(const UgvConfig& ugv) {
    BernsteinParams p;
    p.max_speed_mps = ugv.max_speed_mps;
    p.max_accel_mps2 = ugv.max_accel_mps2;
    p.allocation_fraction = ugv.allocation_fraction;
    p.max_piece_duration_s = ugv.max_piece_duration_s;
    return p;
}

UavPlannerParams uav_planner_params(const UavConfig& uav, const TeamConfig& team, bool in_team, bool airspace_free) {
    UavPlannerParams p;
    p.altitude_m = uav.altitude_m;
    p.max_speed_mps = uav.max_speed_mps;
    p.max_accel_mps2 = uav.max_accel_mps2;
    p.tau_s = uav.primitive_duration_s;
    p.saturate_speed = uav.saturate_primitive_speed;
    p.r_accel = uav.accel_weight;
    p.rho = uav.time_weight;
    p.w_a = uav.weight_frontier_a;
    p.w_b = uav.weight_frontier_b;
    p.w_u = uav.weight_unknown;
    p.airspace_free = airspace_free;
    p.commit_s = airspace_free || uav.commit_s <= 0 ? 0.0 : std::min(uav.commit_s + UavConfig::kCommitLate_s, uav.primitive_duration_s);
    p.camera = CameraParams{uav.altitude_m, uav.fov_x_deg, uav.fov_y_deg};
    p.ugv_claim_radius_m = uav.ugv_claim_radius_m;
    p.claim_unknown = true;
    p.global_rate_factor = uav.global_rate_factor;
    p.region_rate_targets = team.region_rate_targets && in_team;
    p.unseen_obstacle_height_m = uav.height_aware_prediction ? uav.unseen_obstacle_height_m : -1.0;
    p.raised_top_m = uav.unseen_obstacle_height_m;
    return p;
}

UavConfig aerial_config(const UavConfig& uav, const TeamConfig& team, int k) {
    UavConfig c = uav;
    c.altitude_m += k * team.uav_altitude_step_m;
    return c;
}

MinimumJerkParams uav_trajectory_params(const UavConfig& uav) {
    MinimumJerkParams p;
    p.max_speed_mps = uav.max_speed_mps;
    p.max_accel_mps2 = uav.max_accel_mps2;
    p.allocation_fraction = uav.allocation_fraction;
    return p;
}

}  // namespace coex
