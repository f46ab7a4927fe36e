#pragma once
// The team exploration simulator: simulated time with a fixed step, sensors at a set rate, a
// shared belief map, each vehicle following its optimised trajectory and replanning on arrival,
// on a lost target, on an unsafe trajectory and at a regular rate. Every executed step is checked
// against the ground truth; a collision is recorded, never ignored.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/sim/sim_config.hpp"
#include "coexplore/ugv/ugv_call_log.hpp"

namespace coex {

enum class TeamMode { Collab, UgvOnly, UavOnly };
enum class PlannerKind { Paper, Nearest };

TeamMode parse_team_mode(const std::string& s);      ///< collab | ugv | uav (InputError otherwise)
PlannerKind parse_planner_kind(const std::string& s); ///< paper | nearest
const char* to_string(TeamMode m);
const char* to_string(PlannerKind p);

struct RunOptions {
    TeamMode mode = TeamMode::Collab;
    PlannerKind planner = PlannerKind::Paper;
    SimConfig config;  ///< already adapted to the world (SimConfig::for_world)
    /// Called at every sensor frame with the simulated time and the progress (for a progress bar).
    std::function<void(double, double)> on_progress;
    /// When set, every UGV planning call of the paper's planner is recorded here (its belief,
    /// state and left-out cells), for the benchmark of real calls (ugv/ugv_call_log.hpp).
    UgvCallWriter* record_ugv_calls = nullptr;
    /// Start positions [m]; by default the world's start (World::start()), and the UAV's the UGV's.
    std::optional<Vec2> ugv_start, uav_start;
};

struct ProgressSample {
    double t_s = 0, total = 0, ugv = 0, uav = 0;  ///< fractions of the explorable cells
};

struct PlanningTimes {
    std::vector<double> ms;  ///< wall-clock per planning call
};

struct VehicleLog {
    bool active = false;
    std::vector<Vec2> track;  ///< positions every 0.1 s of simulated time
    double path_length_m = 0;
    PlanningTimes planning;
    int replans = 0;
    int plan_failures = 0;    ///< planning calls that produced no trajectory
    int emergency_stops = 0;  ///< no safe trajectory from the current state: the vehicle stopped
    std::map<std::string, int> failure_reasons;
};

/// One planning call, for the plans.csv log: what the vehicle decided and why.
struct PlanEvent {
    double t_s = 0;
    std::string vehicle;   ///< "ugv" or "uav"
    Vec2 position{};
    std::string selector;  ///< "field", "nearest", "primitive" or "global"
    std::string outcome;   ///< "followed", "kept" (the current trajectory stays: consistency) or "failed"
    Vec2 target{};
    double duration_s = 0;  ///< of the new trajectory (0 when failed)
    double ms = 0;          ///< wall-clock of the call
    std::string failure;
};

struct Collision {
    double t_s = 0;
    std::string vehicle;
    Vec2 position{};
};

struct RunResult {
    std::string world;
    std::optional<double> t95_s;  ///< first time progress reached 95 %
    double final_progress = 0;
    double sim_time_s = 0;
    std::string end_reason;
    Vec2 ugv_start, uav_start;  ///< where the vehicles started [m]
    std::vector<Collision> collisions;
    VehicleLog ugv, uav;
    double field_iterations_mean = 0;     ///< SOR sweeps per UGV field solve
    double field_cg_iterations_mean = 0;  ///< multigrid CG iterations before them
    std::vector<ProgressSample> progress;
    std::vector<PlanEvent> plans;  ///< every planning call of both vehicles, in time order
    BeliefMap final_belief;
};

RunResult run_exploration(const World& world, const RunOptions& options);

/// Whether a round body of radius r at p overlaps an obstacle or outside cell of the ground
/// truth, or leaves the map (the simulator's collision check for the UGV).
bool ugv_body_collides(const World& world, Vec2 p, double radius_m);

}  // namespace coex
