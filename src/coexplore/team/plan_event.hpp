#pragma once
// What a vehicle of the team decided at one planning call and why, as typed values: the
// coordinator (team/coordinator.hpp) produces them, the simulator logs them, and they become
// words only when written out (plans.csv, summary.json).
#include <string>

#include "coexplore/map/grid.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/qp_solver.hpp"
#include "coexplore/uav/uav_planner.hpp"
#include "coexplore/ugv/ugv_planner.hpp"

namespace coex {

enum class VehicleKind { Ground, Aerial };
const char* to_string(VehicleKind k);  ///< "ugv", "uav"

/// The exploration strategy: the paper's planners, or the nearest-frontier baseline (Yamauchi 1997).
enum class PlannerKind { Paper, Nearest };
PlannerKind parse_planner_kind(const std::string& s);  ///< paper | nearest (InputError otherwise)
const char* to_string(PlannerKind p);

/// The rule that chose the target: the UGV's harmonic field (Sec. 3.1), the UAV's best
/// primitive or its global frontier target (Sec. 3.2), or the baseline's nearest frontier.
/// View: the UGV's next-best-view fallback when its field reaches no frontier (view_fallback.hpp).
/// Behind: another UGV's planning disk cuts this one off from every frontier its field could
/// reach; it drives along the field's path of the map without the other UGVs up to where the
/// path enters another's disk (Coordinator::ugv_behind_plan).
enum class Selector { Field, Nearest, Primitive, Global, View, Behind };
const char* to_string(Selector s);  ///< "field", "nearest", "primitive", "global", "view", "behind"

/// What became of the plan: followed; kept (the vehicle stays on its current trajectory, the
/// consistency rules); failed (no trajectory came out).
enum class Outcome { Followed, Kept, Failed };
const char* to_string(Outcome o);  ///< "followed", "kept", "failed"

/// Why a planning call gave no trajectory.
enum class PlanFailure {
    None,
    // The UGV planner (UgvFailure).
    NotOnFreeCell,
    DescentStalled,
    FieldUnderflow,
    NoReachableFrontier,
    InsideSafetyMargin,
    NoFrontierPath,  ///< the baseline found no frontier it can reach
    NoCorridor,      ///< the path reached a frontier but no corridor could be built along it
    // The UGV's Bernstein trajectory (BernsteinStatus, and the last QP's QpStatus).
    TrajectoryEmptyCorridor,
    TrajectoryEndsOutsideCorridor,
    TrajectoryBoxesDisjoint,
    TrajectoryPrimalInfeasible,
    TrajectoryDualInfeasible,
    TrajectoryIterationLimit,
    TrajectoryNumericalError,
    TrajectoryStalled,
    // The UAV.
    NoTarget,    ///< no target: nothing the UAV may fly to gains anything
    NotFlyable,  ///< the minimum-jerk trajectory broke its limits or crossed no-fly cells, every way tried
};
/// The message written to plans.csv and summary.json ("" for None).
const char* to_string(PlanFailure f);
PlanFailure plan_failure(UgvFailure f);
/// For a BernsteinResult that is not ok.
PlanFailure plan_failure(BernsteinStatus status, QpStatus last_qp);

/// One planning call, for the plans.csv log.
struct PlanEvent {
    double t_s = 0;
    VehicleKind vehicle = VehicleKind::Ground;
    int vehicle_index = 0;  ///< in the team, as the coordinator numbers its vehicles
    Vec2 position{};
    Selector selector = Selector::Field;
    Outcome outcome = Outcome::Failed;
    Vec2 target{};
    double duration_s = 0;  ///< of the new trajectory (0 when failed)
    double ms = 0;          ///< wall-clock of the call
    PlanFailure failure = PlanFailure::None;
};

}  // namespace coex
