#pragma once
// The explorer node's logic without ROS: the team's Coordinator fed with beliefs and odometry
// as they arrive over a middleware, one sensor frame at a time, with a mirror of each vehicle's
// trajectory (its acceleration and whether it is still following it, which odometry does not
// carry). For the same beliefs and states it decides exactly what `coexplore run` decides.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coexplore/sim/moving_vehicle.hpp"
#include "coexplore/sim/sim_config.hpp"
#include "coexplore/team/coordinator.hpp"

namespace coex::ros1 {

struct TeamMember {
    std::string name;
    VehicleKind kind = VehicleKind::Ground;
    double z_m = 0;  ///< 0 for a UGV, the flight altitude for a UAV
};

/// What one vehicle is told at a frame.
struct Command {
    Action action = Action::Keep;
    SampledTrajectory samples;  ///< for Follow
    double duration_s = 0;      ///< of the trajectory, for Follow
    std::optional<PlanEvent> plan;
    PlanDetail detail;          ///< what the plan looked at, for display
    bool no_odometry = false;   ///< stopped because its odometry of this frame was missing or bad
};

/// Why a frame gave no decisions.
enum class FrameStatus { Decided, NoFrontierLeft, Exhausted };
const char* to_string(FrameStatus s);

class ExplorerCore {
public:
    /// config: adapted to the world (SimConfig::for_world) and validated.
    ExplorerCore(SimConfig config, PlannerKind planner, bool airspace_free, std::vector<TeamMember> team);

    const std::vector<TeamMember>& team() const { return team_; }
    double time_step_s() const { return c_.sim.time_step_s; }

    /// The frame at simulator step `step`: the belief as received and each vehicle's position
    /// and velocity (nullopt when its odometry of this frame is missing or bad: that vehicle is
    /// stopped). A belief of another geometry than before starts the coordinator afresh.
    struct Result {
        FrameStatus status = FrameStatus::Decided;
        std::vector<Command> commands;  ///< one per vehicle, in the team's order
        double observe_ms = 0, decide_ms = 0;  ///< wall-clock of Coordinator::observe and ::decide (timing only)
    };
    Result frame(const BeliefMap& belief, int step, const std::vector<std::optional<Vec2>>& position, const std::vector<std::optional<Vec2>>& velocity);

    const Coordinator* coordinator() const { return coordinator_.get(); }
    /// The vehicle's trajectory as the explorer last commanded it.
    const MovingVehicle& mirror(int k) const { return mirror_[k]; }

private:
    SimConfig c_;
    PlannerKind planner_;
    bool airspace_free_;
    std::vector<TeamMember> team_;
    std::unique_ptr<Coordinator> coordinator_;
    BeliefMap previous_;
    std::vector<MovingVehicle> mirror_;
};

/// The team's names and kinds as `run` names them: "ugv"/"uav" with one of a kind, else
/// "ugv1", "ugv2", ...; UGVs first.
std::vector<TeamMember> default_team(int ugvs, int uavs, const SimConfig& c);

}  // namespace coex::ros1
