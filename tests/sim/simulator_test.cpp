#include "coexplore/sim/simulator.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/report/run_report.hpp"
#include "coexplore/util/atomic_file.hpp"

namespace coex {

namespace {
RunResult run(const std::string& env, TeamMode mode, double limit, PlannerKind planner = PlannerKind::Paper) {
    RunOptions o;
    o.mode = mode;
    o.planner = planner;
    o.config = SimConfig{}.for_world(env);
    o.config.sim.time_limit_s = limit;
    return run_exploration(generate_world(env, 1), o);
}
// The summary without its timing fields.
nlohmann::json untimed(nlohmann::json j) {
    j.erase("planning_ms");
    return j;
}
}  // namespace

TEST(Simulator, TeamExploresTheOutdoorSiteWithoutCollision) {
    const RunResult r = run("outdoor", TeamMode::Collab, 200);
    ASSERT_TRUE(r.t95_s.has_value()) << "final progress " << r.final_progress << ", " << to_string(r.end_reason);
    EXPECT_TRUE(r.collisions.empty());
    EXPECT_GT(r.ugv.path_length_m, 1.0);
    EXPECT_GT(r.uav.path_length_m, 1.0);
    // Progress never decreases and is split between the vehicles.
    for (std::size_t k = 1; k < r.progress.size(); ++k) ASSERT_GE(r.progress[k].total, r.progress[k - 1].total);
    const ProgressSample& last = r.progress.back();
    EXPECT_NEAR(last.ugv + last.uav, last.total, 1e-12);
    EXPECT_GT(last.ugv, 0.0);
    EXPECT_GT(last.uav, 0.0);
}

TEST(Simulator, SameSeedSameSummaryApartFromTimings) {
    for (TeamMode mode : {TeamMode::Collab, TeamMode::UavOnly}) {
        const nlohmann::json a = untimed(run_summary_json(run("maze", mode, 40), mode, PlannerKind::Paper, 1));
        const nlohmann::json b = untimed(run_summary_json(run("maze", mode, 40), mode, PlannerKind::Paper, 1));
        EXPECT_EQ(a.dump(), b.dump());
    }
}

TEST(Simulator, LaserPreviewAndFarFromUgvWeightsChangeTheTeamOnly) {
    // team.laser_preview_m and team.far_from_ugv_gain are read by the team's UAV, and by nothing else.
    auto summary = [](TeamMode mode, double preview_m, double far_gain) {
        RunOptions o;
        o.mode = mode;
        o.config = SimConfig{}.for_world("outdoor");
        o.config.sim.time_limit_s = 20;
        o.config.team.laser_preview_m = preview_m;
        o.config.team.far_from_ugv_gain = far_gain;
        return untimed(run_summary_json(run_exploration(generate_world("outdoor", 1), o), mode, PlannerKind::Paper, 1)).dump();
    };
    const std::string team = summary(TeamMode::Collab, 3.0, 1.0);
    EXPECT_NE(team, summary(TeamMode::Collab, 0.0, 1.0));
    EXPECT_NE(team, summary(TeamMode::Collab, 3.0, 0.0));
    EXPECT_EQ(summary(TeamMode::UavOnly, 3.0, 1.0), summary(TeamMode::UavOnly, 0.0, 0.0));
}

TEST(Simulator, ModesUseOnlyTheirVehicles) {
    const RunResult ugv = run("random", TeamMode::UgvOnly, 20);
    EXPECT_TRUE(ugv.ugv.active);
    EXPECT_FALSE(ugv.uav.active);
    EXPECT_DOUBLE_EQ(ugv.progress.back().uav, 0.0);
    const RunResult uav = run("random", TeamMode::UavOnly, 20);
    EXPECT_FALSE(uav.ugv.active);
    EXPECT_DOUBLE_EQ(uav.progress.back().ugv, 0.0);
    const RunResult nearest = run("random", TeamMode::Collab, 20, PlannerKind::Nearest);
    EXPECT_GT(nearest.final_progress, 0.05);
    EXPECT_TRUE(nearest.collisions.empty());
}

TEST(Simulator, CollisionCheckSeesTheBody) {
    World w(GridGeometry{50, 50, 0.1, 0, 0});
    w.set_obstacle(w.geometry().index(25, 25), 1.0);  // square [2.5, 2.6] x [2.5, 2.6]
    EXPECT_TRUE(ugv_body_collides(w, {2.3, 2.55}, 0.3));   // 0.2 m from the square
    EXPECT_FALSE(ugv_body_collides(w, {2.15, 2.55}, 0.3)); // 0.35 m from it
    EXPECT_TRUE(ugv_body_collides(w, {0.2, 2.5}, 0.3));    // leaves the map
}

// The generated worlds are connected at the clearance the UGV plans with; a change of the
// default radius or margin must change the generators too (else gaps close for the planner).
TEST(SimConfig, GeneratedWorldsKeepTheDefaultPlanningClearance) {
    EXPECT_DOUBLE_EQ(SimConfig{}.ugv.planning_radius_m(), kGeneratedWorldClearance);
}

TEST(SimConfig, TrueFalseKeysAreRead) {
    test::TempDir dir;
    write_file_atomically(dir.file("c.yaml"), "team:\n  ground_frontiers_to_ugv: false\n");
    EXPECT_FALSE(load_sim_config(dir.file("c.yaml")).team.ground_frontiers_to_ugv);
    EXPECT_TRUE(SimConfig{}.team.ground_frontiers_to_ugv);
    write_file_atomically(dir.file("c.yaml"), "team:\n  region_rate_targets: false\n");
    EXPECT_FALSE(load_sim_config(dir.file("c.yaml")).team.region_rate_targets);
    EXPECT_TRUE(SimConfig{}.team.region_rate_targets);
}

TEST(SimConfig, ShippedFileHoldsTheDefaults) {
    const SimConfig c = load_sim_config(std::string(COEX_TEST_DATA_DIR) + "/../../configs/paper.yaml");
    const SimConfig d;
    EXPECT_EQ(c.ugv.max_speed_mps, d.ugv.max_speed_mps);
    EXPECT_EQ(c.uav.max_speed_mps, d.uav.max_speed_mps);
    EXPECT_EQ(c.sim.time_step_s, d.sim.time_step_s);
    EXPECT_EQ(c.uav.accel_weight, d.uav.accel_weight);
    EXPECT_EQ(c.outdoor.ugv_max_speed_mps, 0.5);
    EXPECT_EQ(c.ugv.allocation_fraction, d.ugv.allocation_fraction);
    EXPECT_EQ(c.uav.allocation_fraction, d.uav.allocation_fraction);
    EXPECT_EQ(c.ugv.uav_claim_radius_m, d.ugv.uav_claim_radius_m);
    EXPECT_EQ(c.team.ground_frontiers_to_ugv, d.team.ground_frontiers_to_ugv);
    EXPECT_EQ(c.team.region_rate_targets, d.team.region_rate_targets);
    EXPECT_EQ(c.team.laser_preview_m, d.team.laser_preview_m);
    EXPECT_EQ(c.team.laser_preview_unknown_m, d.team.laser_preview_unknown_m);
    EXPECT_EQ(c.team.far_from_ugv_gain, d.team.far_from_ugv_gain);
    EXPECT_EQ(c.team.far_from_ugv_distance_m, d.team.far_from_ugv_distance_m);
    EXPECT_EQ(c.ugv.field_solver, d.ugv.field_solver);
    EXPECT_EQ(c.uav.weight_frontier_a, d.uav.weight_frontier_a);
    EXPECT_EQ(c.uav.weight_frontier_b, d.uav.weight_frontier_b);
    EXPECT_EQ(c.uav.weight_unknown, d.uav.weight_unknown);
    EXPECT_EQ(c.uav.height_aware_prediction, d.uav.height_aware_prediction);
    EXPECT_EQ(c.uav.unseen_obstacle_height_m, d.uav.unseen_obstacle_height_m);
    EXPECT_NEAR(d.for_world("outdoor").uav.fov_x_deg, 53.13, 0.01);  // 2 m x 2 m footprint at 2 m
}

TEST(SimConfig, BadValuesNameTheKeyAndLine) {
    test::TempDir dir;
    auto expect_error = [&](const std::string& yaml, const std::string& needle) {
        write_file_atomically(dir.file("c.yaml"), yaml);
        try {
            (void)load_sim_config(dir.file("c.yaml"));
            ADD_FAILURE() << yaml;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expect_error("ugv:\n  max_speed_mps: -1\n", "c.yaml:2: key 'ugv.max_speed_mps'");
    expect_error("sim:\n  time_step_s: 0\n", "key 'sim.time_step_s': must be > 0");
    expect_error("uav:\n  wings: 2\n", "c.yaml:2: unknown key 'uav.wings'");
    expect_error("robot:\n  x: 1\n", "unknown key 'robot'");
    expect_error("ugv:\n  radius_m: fast\n", "expected a number");
    expect_error("ugv:\n  allocation_fraction: 1.5\n", "key 'ugv.allocation_fraction': must be > 0");
    expect_error("team:\n  ground_frontiers_to_ugv: maybe\n", "c.yaml:2: key 'team.ground_frontiers_to_ugv': expected true or false");
    expect_error("uav:\n  height_aware_prediction: true\n  unseen_obstacle_height_m: -0.5\n", "c.yaml:3: key 'uav.unseen_obstacle_height_m'");
    expect_error("team:\n  laser_preview_m: -3\n", "c.yaml:2: key 'team.laser_preview_m': must be >= 0");
    expect_error("team:\n  laser_preview_unknown_m: many\n", "c.yaml:2: key 'team.laser_preview_unknown_m': expected a number");
    expect_error("team:\n  far_from_ugv_distance_m: 0\n", "c.yaml:2: key 'team.far_from_ugv_distance_m': must be > 0");
    SimConfig bad;
    bad.uav.max_accel_mps2 = 0;
    EXPECT_THROW(validate(bad, "test"), InputError);
}

}  // namespace coex
