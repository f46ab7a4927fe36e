#include "coexplore/team/plan_event.hpp"

#include "coexplore/util/error.hpp"

namespace coex {

const char* to_string(VehicleKind k) { return k == VehicleKind::Ground ? "ugv" : "uav"; }

PlannerKind parse_planner_kind(const std::string& s) {
    if (s == "paper") return PlannerKind::Paper;
    if (s == "nearest") return PlannerKind::Nearest;
    throw InputError("--planner", 0, "expected paper or nearest, got '" + s + "'");
}

const char* to_string(PlannerKind p) { return p == PlannerKind::Paper ? "paper" : "nearest"; }

const char* to_string(Selector s) {
    switch (s) {
        case Selector::Field: return "field";
        case Selector::Nearest: return "nearest";
        case Selector::Primitive: return "primitive";
        case Selector::Global: return "global";
        case Selector::View: return "view";
        case Selector::Behind: return "behind";
    }
    return "unknown";
}

const char* to_string(Outcome o) {
    switch (o) {
        case Outcome::Followed: return "followed";
        case Outcome::Kept: return "kept";
        case Outcome::Failed: return "failed";
    }
    return "unknown";
}

const char* to_string(PlanFailure f) {
    switch (f) {
        case PlanFailure::None: return "";
        case PlanFailure::NotOnFreeCell: return to_string(UgvFailure::NotOnFreeCell);
        case PlanFailure::DescentStalled: return to_string(UgvFailure::DescentStalled);
        case PlanFailure::FieldUnderflow: return to_string(UgvFailure::FieldUnderflow);
        case PlanFailure::NoReachableFrontier: return to_string(UgvFailure::NoReachableFrontier);
        case PlanFailure::InsideSafetyMargin: return to_string(UgvFailure::InsideSafetyMargin);
        case PlanFailure::NoFrontierPath: return "no reachable frontier";
        case PlanFailure::NoCorridor: return "no corridor along the path";
        case PlanFailure::TrajectoryEmptyCorridor: return "trajectory: empty corridor";
        case PlanFailure::TrajectoryEndsOutsideCorridor: return "trajectory: start must lie in the first box and goal in the last";
        case PlanFailure::TrajectoryBoxesDisjoint: return "trajectory: two consecutive boxes neither overlap nor share a face";
        case PlanFailure::TrajectoryPrimalInfeasible: return "trajectory: QP primal infeasible";
        case PlanFailure::TrajectoryDualInfeasible: return "trajectory: QP dual infeasible (unbounded)";
        case PlanFailure::TrajectoryIterationLimit: return "trajectory: QP iteration limit";
        case PlanFailure::TrajectoryNumericalError: return "trajectory: QP numerical error";
        case PlanFailure::TrajectoryStalled: return "trajectory: QP stalled (the equality residual stopped falling: infeasible, most likely)";
        case PlanFailure::NoTarget: return "no target";
        case PlanFailure::NotFlyable: return "trajectory not feasible or not flyable";
    }
    return "unknown";
}

PlanFailure plan_failure(UgvFailure f) {
    switch (f) {
        case UgvFailure::None: return PlanFailure::None;
        case UgvFailure::NotOnFreeCell: return PlanFailure::NotOnFreeCell;
        case UgvFailure::DescentStalled: return PlanFailure::DescentStalled;
        case UgvFailure::FieldUnderflow: return PlanFailure::FieldUnderflow;
        case UgvFailure::NoReachableFrontier: return PlanFailure::NoReachableFrontier;
        case UgvFailure::InsideSafetyMargin: return PlanFailure::InsideSafetyMargin;
    }
    return PlanFailure::None;
}

PlanFailure plan_failure(BernsteinStatus status, QpStatus last_qp) {
    switch (status) {
        case BernsteinStatus::Ok: return PlanFailure::None;
        case BernsteinStatus::EmptyCorridor: return PlanFailure::TrajectoryEmptyCorridor;
        case BernsteinStatus::EndsOutsideCorridor: return PlanFailure::TrajectoryEndsOutsideCorridor;
        case BernsteinStatus::BoxesDisjoint: return PlanFailure::TrajectoryBoxesDisjoint;
        case BernsteinStatus::QpFailed: break;
    }
    switch (last_qp) {
        case QpStatus::PrimalInfeasible: return PlanFailure::TrajectoryPrimalInfeasible;
        case QpStatus::DualInfeasible: return PlanFailure::TrajectoryDualInfeasible;
        case QpStatus::IterationLimit: return PlanFailure::TrajectoryIterationLimit;
        case QpStatus::Stalled: return PlanFailure::TrajectoryStalled;
        case QpStatus::Solved:  // a QP that solved but gave no trajectory: count it as numerical
        case QpStatus::NumericalError: return PlanFailure::TrajectoryNumericalError;
    }
    return PlanFailure::TrajectoryNumericalError;
}

}  // namespace coex
