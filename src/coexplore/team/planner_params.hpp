#pragma once
// The planners' parameters from the vehicles' configuration (team/team_config.hpp), in one
// place: the coordinator of `run` and the single-plan commands (`field`, `uav-plan`, `traj`)
// plan with the same values for the same configuration.
#include "coexplore/team/team_config.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/minimum_jerk.hpp"
#include "coexplore/uav/uav_planner.hpp"
#include "coexplore/ugv/ugv_planner.hpp"

namespace coex {

/// The field planner: inflation by the planning radius (body plus safety margin), the solver.
UgvPlannerParams ugv_planner_params(const UgvConfig& ugv);
/// The UGV's Bernstein trajectory: its limits, allocation fraction and piece length.
BernsteinParams ugv_trajectory_params(const UgvConfig& ugv);
/// The primitive planner. in_team: the team's rules apply (team.region_rate_targets).
/// airspace_free: the UAV may fly over unknown cells.
UavPlannerParams uav_planner_params(const UavConfig& uav, const TeamConfig& team, bool in_team, bool airspace_free);
/// The configuration of the k-th aerial vehicle of a team (from 0): uav.altitude_m raised by
/// k x team.uav_altitude_step_m, so that no two fly at one altitude.
UavConfig aerial_config(const UavConfig& uav, const TeamConfig& team, int k);
/// The UAV's minimum-jerk trajectory: its limits and allocation fraction.
MinimumJerkParams uav_trajectory_params(const UavConfig& uav);

}  // namespace coex
