#include "coexplore/sim/simulator.hpp"
#include "coexplore/sim/team_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
    j.erase("decision_ms");
    j.erase("observable_ms");
    return j;
}
}  // namespace

TEST(Simulator, TeamExploresTheOutdoorSiteWithoutCollision) {
    const RunResult r = run("outdoor", TeamMode::Collab, 200);
    ASSERT_TRUE(r.t95_s.has_value()) << "final progress " << r.final_progress << ", " << to_string(r.end_reason);
    EXPECT_TRUE(r.collisions.empty());
    ASSERT_EQ(r.vehicles.size(), 2u);
    EXPECT_GT(r.first(VehicleKind::Ground)->path_length_m, 1.0);
    EXPECT_GT(r.first(VehicleKind::Aerial)->path_length_m, 1.0);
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

TEST(Simulator, TheSecondThreadChangesNoDecision) {
    // team.parallel_planning runs the independent halves of a UAV's planning call, and half of
    // each laser scan's rays, on a second thread: every plan (but its wall-clock ms) and every
    // progress sample are the same, bit for bit, as on one thread, for teams of one UGV and one
    // UAV, one UGV and two UAVs (which share the worker), two UGVs and one UAV (whose scans
    // share it too) and a UGV alone (the run's own worker, for its scans).
    struct Team {
        TeamMode mode;
        int ugvs, uavs;
    };
    auto run_with = [](bool parallel, const Team& t) {
        RunOptions o;
        o.mode = t.mode;
        o.ugvs = t.ugvs;
        o.uavs = t.uavs;
        o.config = SimConfig{}.for_world("maze");
        o.config.sim.time_limit_s = 40;
        o.config.team.parallel_planning = parallel;
        return run_exploration(generate_world("maze", 1), o);
    };
    for (const Team& t : {Team{TeamMode::Collab, 1, 1}, Team{TeamMode::Collab, 1, 2}, Team{TeamMode::Collab, 2, 1}, Team{TeamMode::UgvOnly, 1, 0}}) {
        const RunResult one = run_with(false, t), two = run_with(true, t);
        const std::string team = std::to_string(t.ugvs) + " + " + std::to_string(t.uavs);
        ASSERT_EQ(one.plans.size(), two.plans.size()) << team;
        int aerial = 0, ground = 0;
        for (std::size_t k = 0; k < one.plans.size(); ++k) {
            const PlanEvent &a = one.plans[k], &b = two.plans[k];
            aerial += a.vehicle == VehicleKind::Aerial;
            ground += a.vehicle == VehicleKind::Ground;
            ASSERT_TRUE(a.t_s == b.t_s && a.vehicle == b.vehicle && a.vehicle_index == b.vehicle_index && a.position.x == b.position.x &&
                        a.position.y == b.position.y && a.selector == b.selector && a.outcome == b.outcome && a.target.x == b.target.x &&
                        a.target.y == b.target.y && a.duration_s == b.duration_s && a.failure == b.failure)
                << "plan " << k << " of the team " << team;
        }
        EXPECT_GE(aerial, 10 * t.uavs) << team;
        EXPECT_GE(ground, 10 * t.ugvs) << team;
        ASSERT_EQ(one.progress.size(), two.progress.size()) << team;
        for (std::size_t k = 0; k < one.progress.size(); ++k) {
            const ProgressSample &a = one.progress[k], &b = two.progress[k];
            ASSERT_TRUE(a.t_s == b.t_s && a.total == b.total && a.ugv == b.ugv && a.uav == b.uav && a.coverage == b.coverage) << k << " " << team;
        }
    }
}

TEST(Simulator, ModesUseOnlyTheirVehicles) {
    const RunResult ugv = run("random", TeamMode::UgvOnly, 20);
    EXPECT_EQ(ugv.count(VehicleKind::Ground), 1);
    EXPECT_EQ(ugv.count(VehicleKind::Aerial), 0);
    EXPECT_DOUBLE_EQ(ugv.progress.back().uav, 0.0);
    const RunResult uav = run("random", TeamMode::UavOnly, 20);
    EXPECT_EQ(uav.count(VehicleKind::Ground), 0);
    EXPECT_EQ(uav.count(VehicleKind::Aerial), 1);
    EXPECT_DOUBLE_EQ(uav.progress.back().ugv, 0.0);
    const RunResult nearest = run("random", TeamMode::Collab, 20, PlannerKind::Nearest);
    EXPECT_GT(nearest.final_progress, 0.05);
    EXPECT_TRUE(nearest.collisions.empty());
}

TEST(Simulator, TeamsOfSeveralVehiclesNameEachAndNeverCollide) {
    RunOptions o;
    o.ugvs = 2;
    o.uavs = 2;
    o.config = SimConfig{}.for_world("maze");
    o.config.sim.time_limit_s = 40;
    const RunResult r = run_exploration(generate_world("maze", 1), o);
    ASSERT_EQ(r.vehicles.size(), 4u);
    EXPECT_EQ(r.vehicles[0].name, "ugv1");
    EXPECT_EQ(r.vehicles[1].name, "ugv2");
    EXPECT_EQ(r.vehicles[2].name, "uav1");
    EXPECT_EQ(r.vehicles[3].name, "uav2");
    EXPECT_TRUE(r.collisions.empty());
    const double apart = 2 * o.config.ugv.planning_radius_m() + 0.2;
    EXPECT_GE(std::hypot(r.vehicles[0].start.x - r.vehicles[1].start.x, r.vehicles[0].start.y - r.vehicles[1].start.y), apart - 1e-9);
    std::vector<int> plans(4, 0);
    for (const PlanEvent& e : r.plans) ++plans.at(static_cast<std::size_t>(e.vehicle_index));
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_GT(plans[k], 0) << r.vehicles[k].name;
        EXPECT_GT(r.vehicles[k].path_length_m, 0.5) << r.vehicles[k].name;
    }
    // The two UGVs keep apart at every recorded pose (0.1 s), by their bodies at least.
    const std::vector<Vec2>& a = r.vehicles[0].track;
    const std::vector<Vec2>& b = r.vehicles[1].track;
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) ASSERT_GE(std::hypot(a[k].x - b[k].x, a[k].y - b[k].y), 2 * o.config.ugv.radius_m) << k;
    // The team explores more in 40 s than one UGV and one UAV.
    RunOptions pair = o;
    pair.ugvs = pair.uavs = 1;
    EXPECT_GT(r.final_progress, run_exploration(generate_world("maze", 1), pair).final_progress);
}

TEST(Simulator, CollisionCheckSeesTheBody) {
    World w(GridGeometry{50, 50, 0.1, 0, 0});
    w.set_obstacle(w.geometry().index(25, 25), 1.0);  // square [2.5, 2.6] x [2.5, 2.6]
    EXPECT_TRUE(ugv_body_collides(w, {2.3, 2.55}, 0.3));   // 0.2 m from the square
    EXPECT_FALSE(ugv_body_collides(w, {2.15, 2.55}, 0.3)); // 0.35 m from it
    EXPECT_TRUE(ugv_body_collides(w, {0.2, 2.5}, 0.3));    // leaves the map
}

}  // namespace coex
