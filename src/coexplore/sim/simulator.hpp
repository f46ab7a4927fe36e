#pragma once
// The team exploration simulator: simulated time with a fixed step, sensors at a set rate, a
// shared belief map, each vehicle following the trajectory the team's coordinator
// (team/coordinator.hpp) gives it. The simulator senses, integrates, asks the coordinator,
// moves the vehicles and checks every executed step against the ground truth; a collision is
// recorded, never ignored.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/sim/sim_config.hpp"
#include "coexplore/team/coordinator.hpp"
#include "coexplore/team/plan_event.hpp"
#include "coexplore/ugv/ugv_call_log.hpp"

namespace coex {

enum class TeamMode { Collab, UgvOnly, UavOnly };

TeamMode parse_team_mode(const std::string& s);  ///< collab | ugv | uav (InputError otherwise)
const char* to_string(TeamMode m);

/// Why a run ended.
enum class EndReason {
    StopProgress,    ///< sim.stop_progress reached
    Explored,        ///< every cell of the observable reference observed (TeamSimulation::explored)
    NoFrontierLeft,  ///< the belief has no frontier cell
    Exhausted,       ///< every vehicle at rest, each failing to plan (Coordinator::exhausted)
    TimeLimit,       ///< sim.time_limit_s
};
const char* to_string(EndReason r);  ///< the words of summary.json

struct RunResult;
struct FrameRecord;

struct RunOptions {
    TeamMode mode = TeamMode::Collab;
    PlannerKind planner = PlannerKind::Paper;
    SimConfig config;  ///< already adapted to the world (SimConfig::for_world)
    /// The team: this many UGVs and UAVs (mode ugv leaves out the UAVs, mode uav the UGVs).
    int ugvs = 1, uavs = 1;
    /// Called at every sensor frame with the simulated time and the progress (for a progress bar).
    std::function<void(double, double)> on_progress;
    /// Called at every sensor frame that the team decides, after the decisions and before the
    /// vehicles move (the vehicles' states are those the decisions were made from).
    std::function<void(const FrameRecord&)> on_frame;
    /// When set, every UGV planning call of the paper's planner is recorded here (its belief,
    /// state and left-out cells), for the benchmark of real calls (ugv/ugv_call_log.hpp); the
    /// first UGV's.
    UgvCallWriter* record_ugv_calls = nullptr;
    /// Start positions [m], the first UGV's first. By default the first UGV starts at the
    /// world's start (World::start()) and the others beside it (spread_starts: 2 planning radii
    /// and 0.2 m apart); the k-th UAV where the k-th UGV starts, or with the first.
    std::vector<Vec2> ugv_starts, uav_starts;
    /// Where ugv_starts came from, named by the error when one leaves no room for the UGV:
    /// "--ugv-start", or the map file whose YAML has `start:`.
    std::string ugv_start_source = "--ugv-start";
};

struct ProgressSample {
    double t_s = 0, total = 0, ugv = 0, uav = 0;  ///< fractions of the explorable cells (by the kind that saw them first)
    /// Fractions of the observable cells (sim/observable_set.hpp) observed: by anyone of the
    /// team's observable set, by the UGVs of theirs, by the UAVs of theirs (0 without the kind).
    double coverage = 0, coverage_ugv = 0, coverage_uav = 0;
};

/// The reference of what the team can observe (sim/observable_set.hpp), in cells.
struct ObservableCounts {
    int ugv = 0, uav = 0, team = 0;  ///< 0 for a kind the team does not have
    double ms = 0;                   ///< wall-clock of computing it, a timing field
};

struct PlanningTimes {
    std::vector<double> ms;  ///< wall-clock per planning call
};

struct VehicleLog {
    std::string name;  ///< "ugv" / "uav" with one of a kind, else "ugv1", "ugv2", ...
    VehicleKind kind = VehicleKind::Ground;
    Vec2 start{};
    std::vector<Vec2> track;  ///< positions every 0.1 s of simulated time
    double path_length_m = 0;
    PlanningTimes planning;
    int replans = 0;
    int plan_failures = 0;    ///< planning calls that produced no trajectory
    int emergency_stops = 0;  ///< no safe trajectory from the current state: the vehicle stopped
    std::map<PlanFailure, int> failure_reasons;
};

struct Collision {
    double t_s = 0;
    int vehicle = 0;  ///< index into RunResult::vehicles
    int other = -1;   ///< the other vehicle (two UGVs closer than their radii), -1 for an obstacle
    Vec2 position{};
};

struct RunResult {
    std::string world;
    std::optional<double> t95_s;  ///< first time progress reached 95 %
    double final_progress = 0;
    ObservableCounts observable;
    std::vector<std::uint8_t> observable_cells;  ///< the team's observable reference, a flag per cell
    double sim_time_s = 0;
    EndReason end_reason = EndReason::TimeLimit;
    std::vector<VehicleLog> vehicles;  ///< the UGVs, then the UAVs (the coordinator's order)
    std::vector<Collision> collisions;
    double field_iterations_mean = 0;     ///< SOR sweeps per UGV field solve
    double field_cg_iterations_mean = 0;  ///< multigrid CG iterations before them
    std::vector<ProgressSample> progress;
    std::vector<PlanEvent> plans;  ///< every planning call of every vehicle, in time order
    std::vector<double> decision_ms;  ///< wall-clock of each Coordinator::decide (every sensor frame), a timing field
    std::vector<double> observe_ms;   ///< wall-clock of each Coordinator::observe (every sensor frame), a timing field
    BeliefMap final_belief;

    /// The first vehicle of a kind; null when the team has none.
    const VehicleLog* first(VehicleKind kind) const;
    int count(VehicleKind kind) const;
};

/// One sensor frame of a run as the team decided it, for recorders (the ROS bag of `run --bag`).
struct FrameRecord {
    double t_s = 0;
    const BeliefMap& belief;             ///< with the frame's observations
    const FrontierMap& frontiers;        ///< the coordinator's, after them
    const std::vector<VehicleState>& vehicles;  ///< the states the decisions were made from
    const std::vector<Decision>& decisions;     ///< one per vehicle, before they are applied
    const RunResult& result;                    ///< the run so far (vehicle names, collisions, progress)
};

RunResult run_exploration(const World& world, const RunOptions& options);

}  // namespace coex
