#include "coexplore_ros/explorer_core.hpp"

#include "coexplore/team/planner_params.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/stopwatch.hpp"

namespace coex::ros1 {

const char* to_string(FrameStatus s) {
    switch (s) {
        case FrameStatus::Decided: return "decided";
        case FrameStatus::NoFrontierLeft: return "no frontier left";
        case FrameStatus::Exhausted: return "no frontier reachable by any vehicle";
    }
    return "unknown";
}

std::vector<TeamMember> default_team(int ugvs, int uavs, const SimConfig& c) {
    std::vector<TeamMember> out;
    for (int k = 0; k < ugvs; ++k) out.push_back({ugvs > 1 ? "ugv" + std::to_string(k + 1) : "ugv", VehicleKind::Ground, 0.0});
    for (int k = 0; k < uavs; ++k)
        out.push_back({uavs > 1 ? "uav" + std::to_string(k + 1) : "uav", VehicleKind::Aerial, aerial_config(c.uav, c.team, k).altitude_m});
    return out;
}

ExplorerCore::ExplorerCore(SimConfig config, PlannerKind planner, bool airspace_free, std::vector<TeamMember> team)
    : c_(std::move(config)), planner_(planner), airspace_free_(airspace_free), team_(std::move(team)), mirror_(team_.size()) {
    require(!team_.empty(), "ExplorerCore: a team of at least one vehicle");
}

ExplorerCore::Result ExplorerCore::frame(const BeliefMap& belief, int step, const std::vector<std::optional<Vec2>>& position,
                                         const std::vector<std::optional<Vec2>>& velocity) {
    require(position.size() == team_.size() && velocity.size() == team_.size(), "ExplorerCore::frame: one state per vehicle");
    const GridGeometry& g = belief.geometry();
    std::vector<int> changed;
    if (!coordinator_ || !(previous_.geometry() == g)) {
        // What run_exploration starts from: everything unknown but the cells outside the
        // explorable area; then this frame's known cells are its changes.
        previous_ = BeliefMap(g);
        for (int i = 0; i < g.size(); ++i)
            if (belief.state(i) == CellState::Outside) previous_.set(i, CellState::Outside);
        std::vector<VehicleKind> kinds;
        for (const TeamMember& m : team_) kinds.push_back(m.kind);
        coordinator_ = std::make_unique<Coordinator>(previous_, kinds, CoordinatorParams{c_.ugv, c_.uav, c_.team, planner_, airspace_free_, nullptr});
    }
    for (int i = 0; i < g.size(); ++i)
        if (belief.state(i) != previous_.state(i) || belief.height_m(i) != previous_.height_m(i)) changed.push_back(i);
    previous_ = belief;

    const double dt = c_.sim.time_step_s, now = step * dt;
    std::vector<VehicleState> states;
    Result out;
    out.commands.resize(team_.size());
    for (std::size_t k = 0; k < team_.size(); ++k) {
        MovingVehicle& m = mirror_[k];
        m.advance(now);
        if (!position[k] || !velocity[k]) {
            m.stop();
            out.commands[k].no_odometry = true;
        } else {
            m.p = *position[k];
            if (!m.moving) m.v = m.a = {};
            else m.v = *velocity[k];
        }
        states.push_back({team_[k].kind, m.p, m.v, m.a, m.moving ? &m.trajectory : nullptr, m.trajectory_start_s});
    }
    auto t0 = std::chrono::steady_clock::now();
    coordinator_->observe(belief, changed, states, now);
    out.observe_ms = ms_since(t0);
    if (coordinator_->frontiers().cells().empty()) out.status = FrameStatus::NoFrontierLeft;
    else if (coordinator_->exhausted(now)) out.status = FrameStatus::Exhausted;
    if (out.status != FrameStatus::Decided) return out;
    t0 = std::chrono::steady_clock::now();
    std::vector<Decision> decisions = coordinator_->decide(belief, states, now);
    out.decide_ms = ms_since(t0);
    for (std::size_t k = 0; k < team_.size(); ++k) {
        Command& c = out.commands[k];
        Decision& d = decisions[k];
        c.plan = d.plan;
        c.detail = std::move(d.detail);
        if (c.no_odometry) {
            c.action = Action::Stop;
            continue;
        }
        c.action = d.action;
        if (d.action == Action::Follow) {
            c.samples = sample_at_steps(d.trajectory, step, dt);
            c.duration_s = d.trajectory.duration();
            mirror_[k].follow(std::move(d.trajectory), now);
        } else if (d.action == Action::Stop) {
            mirror_[k].stop();
        }
    }
    return out;
}

}  // namespace coex::ros1
