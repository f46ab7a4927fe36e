#pragma once
// The terrestrial planner of the paper's Sec. 3.1: harmonic field over the free configuration
// space, gradient descent to a frontier, path shortcutting, safe corridor.
#include <string>
#include <vector>

#include "coexplore/field/direct_field.hpp"
#include "coexplore/field/harmonic_field.hpp"
#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/belief_map.hpp"
#include "coexplore/ugv/corridor.hpp"
#include "coexplore/util/zeroed_array.hpp"

namespace coex {

/// How the planner solves the harmonic field.
enum class FieldSolver {
    /// Multigrid where it resolves the field (HarmonicField::multigrid_resolves), the direct
    /// solve where it does not (long corridors: the maze) and wherever SOR leaves no plan.
    Auto,
    Direct,     ///< sparse LDL' in double, long double near the range of double (DirectField): exact down to 1e-4931
    Multigrid,  ///< multigrid-corrected warm start, then SOR (HarmonicField::solve_multigrid)
    Sor,        ///< SOR alone from the warm start (HarmonicField::solve), the paper's solver
};
const char* to_string(FieldSolver s);
/// auto | direct | multigrid | sor; InputError otherwise.
FieldSolver parse_field_solver(const std::string& s);

/// Why a plan reached no frontier (UgvPlan::failure).
enum class UgvFailure {
    None,
    NotOnFreeCell,        ///< the UGV's position is not a known free cell
    DescentStalled,       ///< the ascent met a maximum of the field that is not a frontier
    FieldUnderflow,       ///< the direct field fell below the range of long double before the UGV
    NoReachableFrontier,  ///< the field is zero around the UGV
    InsideSafetyMargin,   ///< the UGV is within the margin of an obstacle and no step leads out
};
/// The message for a failure ("" for None).
const char* to_string(UgvFailure f);

struct UgvPlannerParams {
    double radius_m = 0.45;  ///< obstacles are inflated by it: the UGV's radius (0.3 m) plus its safety margin (0.15 m), as `run` plans
    FieldParams field;      ///< of the SOR solvers
    UpdateOrder order = UpdateOrder::Spreading;  ///< of the SOR solvers
    FieldSolver solver = FieldSolver::Direct;
    CorridorParams corridor;
};

struct UgvPlanStats {
    FieldSolveStats field;    ///< the SOR solvers
    DirectFieldStats direct;  ///< the direct solver
    FieldSolver solver = FieldSolver::Auto;  ///< the solver that made the field of the plan (Direct, Multigrid or Sor)
    bool field_skipped = false;  ///< the direct solve was left out: no frontier next to the UGV's component (the field is 0 around it)
    double ms_setup = 0, ms_field = 0, ms_path = 0, ms_corridor = 0, ms_total = 0;
};

struct UgvPlan {
    bool reached_frontier = false;
    UgvFailure failure = UgvFailure::None;  ///< why no plan, when reached_frontier is false
    bool stalled = false;           ///< the ascent met a maximum of the field that is not a frontier
    std::vector<Vec2> descent_path; ///< cell centres of the gradient descent, UGV first
    std::vector<Vec2> path;         ///< shortcut path (UGV position first, target last)
    std::vector<Box> corridor;
    Vec2 target{};
    int target_line = -1;           ///< index into FrontierMap::lines()
    double path_length_m = 0.0;
    UgvPlanStats stats;
};

class UgvPlanner {
public:
    /// FieldSolver::Auto: SOR sweeps at most this many times before the direct solve takes over.
    static constexpr int kAutoMaxSweeps = 1000;
    explicit UgvPlanner(UgvPlannerParams params = {});

    /// Plans from the UGV position over the belief map (frontiers computed by the caller from
    /// the same map). Keeps the field between calls: the next solve is a warm start.
    /// ignored: optional per-cell flags of frontier-A cells the UGV has given up on (it reached
    /// them and they stayed frontiers): they are ordinary domain cells, not boundary values.
    UgvPlan plan(const BeliefMap& belief, const FrontierMap& frontiers, Vec2 ugv, const std::vector<std::uint8_t>* ignored = nullptr);
    /// A second thread for the direct field's factorisation (DirectField::use_worker: the same
    /// plans, bit for bit). Null: one thread. The worker must outlive the planner's use of it
    /// and run nothing else meanwhile.
    void use_worker(WorkerThread* worker) { worker_ = worker; }
#define COEX_HAS_UGV_PLANNER_WORKER 1

    /// Updates configuration space and the SOR field's boundary conditions without solving
    /// (field-bench uses it to solve the same update with both orders).
    void prepare(const BeliefMap& belief, const FrontierMap& frontiers, Vec2 ugv, const std::vector<std::uint8_t>* ignored = nullptr);
    /// The SOR solvers' field (the Multigrid and Sor solvers, field-bench).
    HarmonicField& field() { return field_; }
    const HarmonicField& field() const { return field_; }
    /// The field of the last plan, whichever solver made it: ln psi (-infinity where psi = 0)
    /// and the cell kind. A plan that found no frontier next to the UGV's component left its
    /// field unsolved (UgvPlanStats::field_skipped); the first of these reads solves it.
    double field_log_psi(int i) const;
    FieldCellKind field_kind(int i) const;
    /// Whether a vehicle centre may be in cell i (free, known, not within the radius of an
    /// obstacle or of the map border).
    bool traversable(int i) const {
        if (known_[i] != CellState::Free || occ_near_[i] != 0) return false;  // most cells asked: no division
        const Cell c = g_.cell_of_index(i);
        return traversable_at(c.x, c.y, i);
    }
    /// traversable(i) with i's cell (x, y) given (no division).
    bool traversable_at(int x, int y, int i) const {
        const int r = border_cells_;
        return known_[i] == CellState::Free && occ_near_[i] == 0 && x >= r && y >= r && x < g_.width - r && y < g_.height - r;
    }
    const UgvPlannerParams& params() const { return params_; }

    /// Descent, shortcut and corridor on the current field (no solve).
    UgvPlan extract_plan(const FrontierMap& frontiers, Vec2 ugv) const;
    /// Shortcut and corridor along a given chain of cells (the UGV's cell first): used by the
    /// descent and by other target selectors (the nearest-frontier baseline).
    UgvPlan plan_along(const std::vector<int>& cells, Vec2 ugv) const;
    /// Brings the configuration space up to date with the belief map (incremental: the
    /// inflation follows the cells whose state differs from the last call's).
    void update_configuration_space(const BeliefMap& belief);
    /// The same, told which cells may differ from the belief of the last call (the others must
    /// not; BeliefMap::integrate's lists since then): costs those cells, not the known box.
    void update_configuration_space(const BeliefMap& belief, const std::vector<int>& changed);

private:
    DirectFieldStats solve_direct() const;  // direct_ from kind_, fixed_; used_ = Direct
    FieldParams sor_params() const;         // the SOR field's parameters (Auto: sweeps capped)
    // The plan left the field unsolved: solve it now (the readers of the field).
    void settle_field() const;
    // Whether no cell around the UGV's (its own and its 8-neighbours) is a positive boundary
    // value or lies in a domain component with one (zero_): the field is 0 around it.
    bool zero_around(int ugv_cell);
    void set_boundary_values(const FrontierMap& frontiers, Vec2 ugv, const std::vector<std::uint8_t>* ignored);  // fills kind_, fixed_
    void note_state(int x, int y, int i, CellState state);  // cell i = (x, y) of the belief is `state` now

    UgvPlannerParams params_;
    GridGeometry g_;
    HarmonicField field_;
    mutable DirectField direct_;
    WorkerThread* worker_ = nullptr;
    mutable FieldSolver used_ = FieldSolver::Sor;  // the solver of the current field
    mutable bool field_pending_ = false;  // kind_ and fixed_ are the last plan's, not yet solved
    ZeroComponents zero_;                 // of kind_ and fixed_ (set_boundary_values resets it)
    std::vector<double> warm_;             // the direct field as the SOR field's warm start
    ZeroedArray<CellState> known_;       // belief states at the last update (Unknown for Outside
                                         // cells outside box_: both are Outside to the field)
    // Every cell that was ever known here (the beliefs' known boxes, united: the multi-UGV view
    // adds and removes other UGVs' disks) and the UGV's cells: outside it known_ is Unknown and
    // kind_ Outside, so the passes of a plan stop at it.
    GridBox box_;
    int ugv_cell_ = -1;  // the cell set Fixed for the UGV by the last set_boundary_values
    ZeroedArray<int> occ_near_;      // occupied cells within the radius, per cell (zero pages until written)
    std::vector<Cell> disk_;
    int border_cells_ = 0;           // cells within radius_m of the map border are blocked
    ZeroedArray<FieldCellKind> kind_;  // the field's boundary, per cell (zero pages until written)
    ZeroedArray<double> fixed_;
};

}  // namespace coex
