#include "coexplore/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "coexplore/sim/team_simulation.hpp"
#include "coexplore/team/coordinator.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/stopwatch.hpp"

namespace coex {

TeamMode parse_team_mode(const std::string& s) {
    if (s == "collab") return TeamMode::Collab;
    if (s == "ugv") return TeamMode::UgvOnly;
    if (s == "uav") return TeamMode::UavOnly;
    throw InputError("--mode", 0, "expected collab, ugv or uav, got '" + s + "'");
}

const char* to_string(TeamMode m) { return m == TeamMode::Collab ? "collab" : (m == TeamMode::UgvOnly ? "ugv" : "uav"); }

const char* to_string(EndReason r) {
    switch (r) {
        case EndReason::StopProgress: return "stop_progress reached";
        case EndReason::Explored: return "explored";
        case EndReason::NoFrontierLeft: return "no frontier left";
        case EndReason::Exhausted: return "no frontier reachable by any vehicle";
        case EndReason::TimeLimit: return "time limit";
    }
    return "unknown";
}

namespace {

std::optional<EndReason> ended(const SimConfig& c, const TeamSimulation& sim, const Coordinator& team, double progress, double now) {
    if (progress >= c.sim.stop_progress - 1e-12) return EndReason::StopProgress;
    if (sim.explored()) return EndReason::Explored;
    if (team.frontiers().cells().empty()) return EndReason::NoFrontierLeft;
    if (team.exhausted(now)) return EndReason::Exhausted;
    return std::nullopt;
}

}  // namespace

// The loop of the paper's Sec. 4 simulation: sense, ask the coordinator, move, check.
RunResult run_exploration(const World& world, const RunOptions& o) {
    TeamSimulation sim(world, o);
    const SimConfig& c = sim.config();
    Coordinator team(sim.belief(), sim.kinds(), CoordinatorParams{c.ugv, c.uav, c.team, o.planner, world.airspace_free(), o.record_ugv_calls});
    // One second thread for the run (team.parallel_planning): the coordinator's, which the laser
    // scans of sense() share (it has one whenever there is a UGV). Two threads spinning for work
    // on two cores would slow the run.
    sim.use_worker(team.worker());
    RunResult& result = sim.result();
    const double dt = sim.time_step_s();
    const int sensor_every = sim.steps_per_frame();
    const int track_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
    double t = 0;
    for (int step = 0;; ++step) {
        t = step * dt;
        if (step % sensor_every == 0) {
            const std::vector<int>& changed = sim.sense(t);
            const auto t_observe = std::chrono::steady_clock::now();
            team.observe(sim.belief(), changed, sim.states(), t);
            result.observe_ms.push_back(ms_since(t_observe));
            const double progress = sim.progress();
            if (o.on_progress) o.on_progress(t, progress);
            if (!result.t95_s && progress >= 0.95) result.t95_s = t;
            if (const std::optional<EndReason> end = ended(c, sim, team, progress, t)) {
                result.end_reason = *end;
                break;
            }
            const auto t0 = std::chrono::steady_clock::now();
            const std::vector<VehicleState> states = sim.states();
            std::vector<Decision> decisions = team.decide(sim.belief(), states, t);
            result.decision_ms.push_back(ms_since(t0));
            if (o.on_frame) o.on_frame(FrameRecord{t, sim.belief(), team.frontiers(), states, decisions, result});
            sim.apply(std::move(decisions), t);
        }
        if (t >= c.sim.time_limit_s - 1e-9) {
            result.end_reason = EndReason::TimeLimit;
            break;
        }
        sim.move((step + 1) * dt, (step + 1) % track_every == 0);
    }
    result.sim_time_s = t;
    result.final_progress = sim.progress();
    result.field_iterations_mean = team.field_iterations_mean();
    result.field_cg_iterations_mean = team.field_cg_iterations_mean();
    result.final_belief = sim.belief();
    return std::move(result);
}

const VehicleLog* RunResult::first(VehicleKind kind) const {
    for (const VehicleLog& v : vehicles)
        if (v.kind == kind) return &v;
    return nullptr;
}

int RunResult::count(VehicleKind kind) const {
    return static_cast<int>(std::count_if(vehicles.begin(), vehicles.end(), [&](const VehicleLog& v) { return v.kind == kind; }));
}

}  // namespace coex
