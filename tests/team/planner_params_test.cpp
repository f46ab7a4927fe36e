#include "coexplore/team/planner_params.hpp"

#include <gtest/gtest.h>

#include "coexplore/sim/sim_config.hpp"

namespace coex {

// The planners' own defaults are `run`'s: the default configuration (configs/paper.yaml) turned
// into planner parameters gives the default-constructed parameters, field by field.
TEST(PlannerParams, TheDefaultConfigurationGivesTheLibraryDefaults) {
    const SimConfig c;
    const UgvPlannerParams ugv = ugv_planner_params(c.ugv), ugv0;
    EXPECT_DOUBLE_EQ(ugv.radius_m, ugv0.radius_m);
    EXPECT_EQ(ugv.solver, ugv0.solver);
    const BernsteinParams b = ugv_trajectory_params(c.ugv), b0;
    EXPECT_DOUBLE_EQ(b.max_speed_mps, b0.max_speed_mps);
    EXPECT_DOUBLE_EQ(b.max_accel_mps2, b0.max_accel_mps2);
    EXPECT_DOUBLE_EQ(b.allocation_fraction, b0.allocation_fraction);
    EXPECT_DOUBLE_EQ(b.max_piece_duration_s, b0.max_piece_duration_s);
    const UavPlannerParams u = uav_planner_params(c.uav, c.team, false, false), u0;
    EXPECT_DOUBLE_EQ(u.altitude_m, u0.altitude_m);
    EXPECT_DOUBLE_EQ(u.max_speed_mps, u0.max_speed_mps);
    EXPECT_DOUBLE_EQ(u.max_accel_mps2, u0.max_accel_mps2);
    EXPECT_DOUBLE_EQ(u.tau_s, u0.tau_s);
    EXPECT_DOUBLE_EQ(u.r_accel, u0.r_accel);
    EXPECT_DOUBLE_EQ(u.rho, u0.rho);
    EXPECT_DOUBLE_EQ(u.w_a, u0.w_a);
    EXPECT_DOUBLE_EQ(u.w_b, u0.w_b);
    EXPECT_DOUBLE_EQ(u.w_u, u0.w_u);
    EXPECT_DOUBLE_EQ(u.ugv_claim_radius_m, u0.ugv_claim_radius_m);
    EXPECT_EQ(u.claim_unknown, u0.claim_unknown);
    EXPECT_DOUBLE_EQ(u.global_rate_factor, u0.global_rate_factor);
    EXPECT_EQ(u.region_rate_targets, u0.region_rate_targets);  // off for the UAV alone
    EXPECT_DOUBLE_EQ(u.unseen_obstacle_height_m, u0.unseen_obstacle_height_m);
    EXPECT_DOUBLE_EQ(u.camera.altitude_m, u0.camera.altitude_m);
    EXPECT_DOUBLE_EQ(u.camera.fov_x_deg, u0.camera.fov_x_deg);
    EXPECT_DOUBLE_EQ(u.camera.fov_y_deg, u0.camera.fov_y_deg);
    const MinimumJerkParams m = uav_trajectory_params(c.uav), m0;
    EXPECT_DOUBLE_EQ(m.max_speed_mps, m0.max_speed_mps);
    EXPECT_DOUBLE_EQ(m.max_accel_mps2, m0.max_accel_mps2);
    EXPECT_DOUBLE_EQ(m.allocation_fraction, m0.allocation_fraction);
}

TEST(PlannerParams, TheTeamRulesAndTheConfigurationReachThePlanners) {
    SimConfig c;
    c.ugv.radius_m = 0.4;
    c.ugv.safety_margin_m = 0.2;
    c.ugv.field_solver = "sor";
    c.uav.primitive_duration_s = 0.6;
    c.uav.height_aware_prediction = true;
    c.uav.unseen_obstacle_height_m = 1.5;
    EXPECT_DOUBLE_EQ(ugv_planner_params(c.ugv).radius_m, 0.6);
    EXPECT_EQ(ugv_planner_params(c.ugv).solver, FieldSolver::Sor);
    const UavPlannerParams alone = uav_planner_params(c.uav, c.team, false, true), team = uav_planner_params(c.uav, c.team, true, true);
    EXPECT_DOUBLE_EQ(alone.tau_s, 0.6);
    EXPECT_DOUBLE_EQ(alone.unseen_obstacle_height_m, 1.5);
    EXPECT_TRUE(alone.airspace_free);
    EXPECT_FALSE(alone.region_rate_targets);
    EXPECT_TRUE(team.region_rate_targets);
}

}  // namespace coex
