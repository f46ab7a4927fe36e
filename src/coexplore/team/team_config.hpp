#pragma once
// The parameters of the vehicles and of the team's rules (the `ugv`, `uav` and `team` sections
// of the YAML configuration, sim/sim_config.hpp; configs/paper.yaml lists the defaults). A value
// the planners take is declared once, as the default of the planner's own parameters (which are
// therefore `run`'s defaults too); the keys' units, ranges and descriptions are declared once in
// sim/sim_config.cpp, from which the loader, the validation and `coexplore params` come.
#include <string>

#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/minimum_jerk.hpp"
#include "coexplore/uav/uav_planner.hpp"

namespace coex {

/// One ground vehicle: its body, limits, laser and planning rules.
struct UgvConfig {
    double radius_m = 0.3;
    double safety_margin_m = 0.15;
    double max_speed_mps = BernsteinParams{}.max_speed_mps;
    double max_accel_mps2 = BernsteinParams{}.max_accel_mps2;
    double laser_range_m = LaserParams{}.range_m;
    double laser_resolution_deg = LaserParams{}.angular_resolution_deg;
    double replan_period_s = 2.0;
    double uav_claim_radius_m = 2.0;  ///< frontier-A cells this close to the UAV's target are left to the UAV
    double allocation_fraction = BernsteinParams{}.allocation_fraction;  ///< trajectory time allocation: trapezoid at this fraction of the limits
    double max_piece_duration_s = BernsteinParams{}.max_piece_duration_s;  ///< Bernstein pieces longer than this are split (0: one per corridor box)
    /// How the field is solved (UgvPlannerParams::solver): auto (multigrid where it resolves the field, the direct solve elsewhere), direct (sparse LDL' in double or long
    /// double, DirectField), multigrid (multigrid-corrected SOR) or sor (SOR alone).
    std::string field_solver = "direct";
    /// The obstacle inflation the UGV plans with: its radius plus the safety margin.
    double planning_radius_m() const { return radius_m + safety_margin_m; }
};

/// One aerial vehicle: its altitude, limits, camera and Eq. UAV_info_gain / cost weights.
struct UavConfig {
    double altitude_m = UavPlannerParams{}.altitude_m;
    double max_speed_mps = UavPlannerParams{}.max_speed_mps;
    double max_accel_mps2 = UavPlannerParams{}.max_accel_mps2;
    double fov_x_deg = CameraParams{}.fov_x_deg;
    double fov_y_deg = CameraParams{}.fov_y_deg;
    double replan_period_s = 1.0;
    double primitive_duration_s = UavPlannerParams{}.tau_s;
    /// A primitive that would end over the speed limit ends at the nearest velocity within it
    /// instead of being trimmed (UavPlannerParams::saturate_speed).
    bool saturate_primitive_speed = UavPlannerParams{}.saturate_speed;
    /// > 0, without declared free airspace: the UAV may take a primitive path on over unknown
    /// cells when its first commit_s + kCommitLate_s and a stop from there stay over flyable
    /// cells; on such a trajectory it replans every commit_s and brakes to that stop when the
    /// replan fails (UavPlannerParams::commit_s). 0: only over flyable cells.
    double commit_s = 0.5;
    /// [s] how late a replan due at commit_s may come (a frame of 10 Hz sensors): the stop is
    /// checked from commit_s plus this.
    static constexpr double kCommitLate_s = 0.1;
    double accel_weight = UavPlannerParams{}.r_accel;  ///< R = r I of Eq. cost
    double time_weight = UavPlannerParams{}.rho;       ///< rho of Eq. cost
    double ugv_claim_radius_m = UavPlannerParams{}.ugv_claim_radius_m;
    /// Eq. UAV_info_gain weights (UavPlannerParams::w_a, w_b, w_u).
    double weight_frontier_a = UavPlannerParams{}.w_a, weight_frontier_b = UavPlannerParams{}.w_b, weight_unknown = UavPlannerParams{}.w_u;
    double allocation_fraction = MinimumJerkParams{}.allocation_fraction;  ///< minimum-jerk time allocation: trapezoid at this fraction of the limits
    /// A global target replaces the best primitive when it gains this many times more per
    /// second (UavPlannerParams::global_rate_factor; 0: the paper's fallback-only rule).
    double global_rate_factor = UavPlannerParams{}.global_rate_factor;
    /// Predict what a pose sees with the cells' expected surface heights (an obstacle top
    /// close below the camera is seen in a narrow strip only; UavPlannerParams::
    /// unseen_obstacle_height_m). false: the flat ground footprint. The rule for giving up on
    /// cells as hopeless always uses the expected heights (Coordinator::observe).
    bool height_aware_prediction = false;
    double unseen_obstacle_height_m = 1.0;  ///< expected height of an obstacle only the laser has seen
    /// An unknown cell the camera missed where the ground would have been in view but a top of
    /// unseen_obstacle_height_m not is expected to be such a top: the planner predicts it seen
    /// only from that top's footprint, and the miss does not count towards giving it up
    /// (Coordinator::observe). false: the miss counts 1 / kOccludedMissWeight, the flat footprint.
    bool raise_missed_tops = true;
    /// An unknown cell expected at its neighbours' top (expected_surface_height) that the camera
    /// missed where that top was in view, but where a known obstacle hid the floor beneath it,
    /// may be floor between walls (a narrow corridor's, seen only from nearly above it or along
    /// it): the miss counts 1 / kOccludedMissWeight (Coordinator::observe). false: in full.
    bool hidden_floor_misses_occluded = false;
};

/// The rules of the team beyond the paper's split (team mode only).
struct TeamConfig {
    bool ground_frontiers_to_ugv = true;  ///< the paper's split: the UAV leaves every frontier-A cell the UGV can reach to it
    /// The UAV's global targets by the rate of clearing a whole unknown region
    /// (UavPlannerParams::region_rate_targets), in the team only.
    bool region_rate_targets = true;
    /// > 0: the UAV leaves to the UGV every cell its laser is expected to see
    /// (preview_laser_view) from the poses of its trajectory, each second, over the next
    /// laser_preview_m / ugv.max_speed_mps seconds. 0: off.
    double laser_preview_m = 3.0;
    double laser_preview_unknown_m = 3.0;  ///< the preview's rays stop after this much unknown space
    /// > 0: the UAV's gains weigh 1 + far_from_ugv_gain x min(d / far_from_ugv_distance_m, 1),
    /// d the UGV's driving distance to the cell (far_from_ugv_weights); obstacle tops weigh 1.
    double far_from_ugv_gain = 1.0;
    double far_from_ugv_distance_m = 8.0;
    /// Teams with several vehicles of a kind: a vehicle leaves to the others of its kind what lies
    /// within this of their targets (a UGV the frontier cells, a UAV every cell's gain).
    double same_kind_claim_radius_m = 3.0;
    /// Teams with several UGVs: each frontier-A cell belongs to the UGV nearest to it by driving
    /// over known free cells (a geodesic Voronoi partition, recomputed at every plan); a UGV's
    /// field uses its own cells first and all of them only when its own are out of reach. Off by
    /// default: on 40 m worlds it was faster on the maze and slower on random (README, teams).
    bool ugv_partition = false;
    /// Teams with several UAVs: every cell nearer (straight line) to another UAV than to this
    /// one gives this one no gain (a Voronoi partition of the airspace, recomputed at every
    /// plan); a UAV left without a target plans over the whole map instead. On by default: on
    /// 40 m worlds, seeds 101-103, 2 + 2 and 3 + 3 were 4 % faster in all (README, teams).
    bool uav_partition = true;
    /// Teams with several UAVs: the k-th (from 0) flies this much above uav.altitude_m, so that
    /// no two share an altitude.
    double uav_altitude_step_m = 0.5;
    /// The independent halves of the planning calls run on two threads: a UAV's (the
    /// far-from-UGV weights beside the cells left to others; the global selector's tables
    /// beside the primitives' scores), a UGV's (the field's two subtrees, the trajectory's two
    /// axes), and in the simulator the laser's rays. The same decisions, bit for bit, either
    /// way; false: one thread.
    bool parallel_planning = true;
};

}  // namespace coex
