#include "coexplore_ros/explorer_core.hpp"

#include <gtest/gtest.h>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sim/team_simulation.hpp"

namespace coex::ros1 {

TEST(ExplorerCore, DecidesWhatTheSimulatorsCoordinatorDecides) {
    // Ten seconds of a team on the maze: a TeamSimulation driven by ExplorerCore, which sees
    // only the belief and the positions and velocities (what crosses ROS), moves the vehicles
    // exactly as run_exploration does.
    const World w = generate_world("maze", 101);
    RunOptions o;
    o.config = SimConfig{}.for_world(w.name());
    o.config.sim.time_limit_s = 10;
    const RunResult direct = run_exploration(w, o);

    TeamSimulation sim(w, o);
    ExplorerCore core(o.config, PlannerKind::Paper, w.airspace_free(), default_team(1, 1, o.config));
    const double dt = sim.time_step_s();
    for (int step = 0; step <= 200; ++step) {  // frames up to and with t = 10 s, as run decides them
        if (step % sim.steps_per_frame() == 0) {
            sim.sense(step * dt);
            std::vector<std::optional<Vec2>> p, v;
            for (const VehicleState& s : sim.states()) {
                p.push_back(s.p);
                v.push_back(s.v);
            }
            const ExplorerCore::Result r = core.frame(sim.belief(), step, p, v);
            ASSERT_EQ(r.status, FrameStatus::Decided);
            for (std::size_t k = 0; k < r.commands.size(); ++k) {
                const Command& c = r.commands[k];
                if (c.plan) sim.record_plan(static_cast<int>(k), *c.plan);
                if (c.action == Action::Follow) sim.follow(static_cast<int>(k), c.samples);
                if (c.action == Action::Stop) sim.stop(static_cast<int>(k));
            }
        }
        if (step == 200) break;  // run stops at its time limit after deciding
        sim.move((step + 1) * dt, (step + 1) % 2 == 0);
    }
    for (std::size_t k = 0; k < std::min(direct.plans.size(), sim.result().plans.size()); ++k) {
        EXPECT_EQ(sim.result().plans[k].t_s, direct.plans[k].t_s);
        EXPECT_EQ(sim.result().plans[k].target, direct.plans[k].target);
        EXPECT_EQ(sim.result().plans[k].outcome, direct.plans[k].outcome);
        ASSERT_EQ(sim.result().plans[k].vehicle_index, direct.plans[k].vehicle_index) << k << " at " << direct.plans[k].t_s;
    }
    ASSERT_EQ(sim.result().plans.size(), direct.plans.size());
    for (std::size_t k = 0; k < direct.vehicles.size(); ++k) EXPECT_EQ(sim.result().vehicles[k].path_length_m, direct.vehicles[k].path_length_m);
    EXPECT_EQ(sim.progress(), direct.progress.back().total);
}

TEST(ExplorerCore, AVehicleWithoutOdometryIsStopped) {
    const World w = generate_world("fence", 2);
    const SimConfig c = SimConfig{}.for_world(w.name());
    ExplorerCore core(c, PlannerKind::Paper, w.airspace_free(), default_team(1, 1, c));
    BeliefMap b = BeliefMap::for_world(w);
    for (int i = 0; i < w.geometry().size(); ++i)
        if (w.geometry().center(i).x < 4 && w.geometry().center(i).y < 4 && w.is_free(i)) b.set(i, CellState::Free);
    const ExplorerCore::Result r = core.frame(b, 0, {w.start(), std::nullopt}, {Vec2{}, std::nullopt});
    ASSERT_EQ(r.commands.size(), 2u);
    EXPECT_TRUE(r.commands[1].no_odometry);
    EXPECT_EQ(r.commands[1].action, Action::Stop);
    EXPECT_FALSE(r.commands[0].no_odometry);
}

TEST(ExplorerCore, NamesTheTeamAsRunDoes) {
    const SimConfig c;
    const std::vector<TeamMember> one = default_team(1, 1, c), many = default_team(2, 3, c);
    EXPECT_EQ(one[0].name, "ugv");
    EXPECT_EQ(one[1].name, "uav");
    ASSERT_EQ(many.size(), 5u);
    EXPECT_EQ(many[1].name, "ugv2");
    EXPECT_EQ(many[4].name, "uav3");
    EXPECT_LT(many[2].z_m, many[4].z_m);  // the UAVs fly at different altitudes
}

}  // namespace coex::ros1
