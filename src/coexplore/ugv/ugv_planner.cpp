#include "coexplore/ugv/ugv_planner.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <limits>

#include "coexplore/map/inflation.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/stopwatch.hpp"

namespace coex {

const char* to_string(FieldSolver s) {
    switch (s) {
        case FieldSolver::Auto: return "auto";
        case FieldSolver::Direct: return "direct";
        case FieldSolver::Multigrid: return "multigrid";
        case FieldSolver::Sor: return "sor";
    }
    return "unknown";
}

const char* to_string(UgvFailure f) {
    switch (f) {
        case UgvFailure::None: return "";
        case UgvFailure::NotOnFreeCell: return "UGV position is not on a known free cell";
        case UgvFailure::DescentStalled: return "gradient descent stalled before a frontier";
        case UgvFailure::FieldUnderflow: return "the field underflows before it reaches the UGV (frontier too far along narrow corridors)";
        case UgvFailure::NoReachableFrontier: return "no reachable frontier (field is zero around the UGV)";
        case UgvFailure::InsideSafetyMargin: return "the UGV is inside the safety margin and no step leads out of it";
    }
    return "unknown";
}

FieldSolver parse_field_solver(const std::string& s) {
    for (FieldSolver f : {FieldSolver::Auto, FieldSolver::Direct, FieldSolver::Multigrid, FieldSolver::Sor})
        if (s == to_string(f)) return f;
    throw InputError("field solver '" + s + "': expected auto, direct, multigrid or sor");
}

UgvPlanner::UgvPlanner(UgvPlannerParams params) : params_(params) {
    require(params.radius_m >= 0.0, "UgvPlanner: radius must be non-negative");
}

void UgvPlanner::update_configuration_space(const BeliefMap& belief) {
    if (!(g_ == belief.geometry()) || known_.empty()) {
        g_ = belief.geometry();
        // The SOR field only where a solver or prepare() uses it (10 bytes a cell: on a
        // 1000 x 1000 map, 10 MB to map before the first plan).
        field_ = params_.solver == FieldSolver::Direct ? HarmonicField() : HarmonicField(g_, sor_params());
        used_ = params_.solver == FieldSolver::Direct ? FieldSolver::Direct : FieldSolver::Sor;
        direct_ = DirectField(g_);
        known_ = ZeroedArray<CellState>(static_cast<std::size_t>(g_.size()));  // Unknown, 0
        occ_near_ = ZeroedArray<int>(static_cast<std::size_t>(g_.size()));
        disk_ = disk_offsets(params_.radius_m, g_.resolution_m);
        border_cells_ = static_cast<int>(std::floor(params_.radius_m / g_.resolution_m + 1e-9));
        kind_ = ZeroedArray<FieldCellKind>(static_cast<std::size_t>(g_.size()));  // Outside
        fixed_ = ZeroedArray<double>(static_cast<std::size_t>(g_.size()));
        box_ = GridBox{};
        ugv_cell_ = -1;
    }
    // Incremental inflation: count occupied cells within the radius of each cell, updated
    // only where the occupancy changed since the previous call. A changed cell is known now or
    // was known before: it lies in the box of both.
    box_ = box_.united(belief.known_box());
    const auto& states = belief.states();
    for (int y = box_.y0; y < box_.y1; ++y)
        for (int x = box_.x0, i = g_.index(box_.x0, y); x < box_.x1; ++x, ++i) note_state(x, y, i, states[i]);
}

void UgvPlanner::update_configuration_space(const BeliefMap& belief, const std::vector<int>& changed) {
    if (!(g_ == belief.geometry()) || known_.empty()) {
        update_configuration_space(belief);
        return;
    }
    box_ = box_.united(belief.known_box());
    const auto& states = belief.states();
    for (const int i : changed) {
        const Cell c = g_.cell_of_index(i);
        note_state(c.x, c.y, i, states[i]);
    }
}

void UgvPlanner::note_state(int x, int y, int i, CellState state) {
    const CellState s = state == CellState::Outside ? CellState::Unknown : state;
    if (s == known_[i]) return;
    const bool was = known_[i] == CellState::Occupied, is = s == CellState::Occupied;
    if (was != is)
        for (const Cell& d : disk_) {
            const int nx = x + d.x, ny = y + d.y;
            if (g_.contains(nx, ny)) occ_near_[g_.index(nx, ny)] += is ? 1 : -1;
        }
    known_[i] = s;
}

FieldParams UgvPlanner::sor_params() const {
    FieldParams fp = params_.field;
    // Auto: SOR that has not converged after kAutoMaxSweeps goes to the direct solve instead
    // (a cold start along a 200 m corridor otherwise sweeps 20000 times first).
    if (params_.solver == FieldSolver::Auto) fp.max_iterations = std::min(fp.max_iterations, kAutoMaxSweeps);
    return fp;
}

void UgvPlanner::prepare(const BeliefMap& belief, const FrontierMap& frontiers, Vec2 ugv, const std::vector<std::uint8_t>* ignored) {
    update_configuration_space(belief);
    set_boundary_values(frontiers, ugv, ignored);
    if (!(field_.geometry() == g_)) field_ = HarmonicField(g_, sor_params());  // the Direct solver's planner makes it here
    field_.set_boundary(kind_, fixed_);
    used_ = FieldSolver::Sor;  // the field read now is this one (field-bench solves it, then extract_plan)
}

void UgvPlanner::set_boundary_values(const FrontierMap& frontiers, Vec2 ugv, const std::vector<std::uint8_t>* ignored) {
    // Boundary conditions of the paper: occupied (and inflated) cells and the UGV 0, frontier-A
    // cells minus the length of their line (psi = +length), unknown cells outside the domain.
    // One pass over the grid by rows: traversable_at needs no index division.
    // Outside box_ every cell is unknown: Outside, as set once (and the UGV's last cell again).
    const auto& lines = frontiers.lines();
    const Cell uc = g_.cell_at(ugv);
    field_pending_ = false;  // the kinds and values of an unsolved field are replaced
    zero_.reset();
    if (g_.contains(uc)) box_ = box_.with(uc.x, uc.y);
    if (ugv_cell_ >= 0) {
        kind_[ugv_cell_] = FieldCellKind::Outside;
        fixed_[ugv_cell_] = 0.0;
        ugv_cell_ = -1;
    }
    for (int y = box_.y0; y < box_.y1; ++y) {
        for (int x = box_.x0, i = g_.index(box_.x0, y); x < box_.x1; ++x, ++i) {
            const CellState s = known_[i];
            if (s == CellState::Unknown || s == CellState::Outside) {
                kind_[i] = FieldCellKind::Outside;
                fixed_[i] = 0.0;
            } else if (!traversable_at(x, y, i)) {
                kind_[i] = FieldCellKind::Fixed;
                fixed_[i] = 0.0;
            } else if (frontiers.type(i) == FrontierType::A && !(ignored && (*ignored)[i])) {
                kind_[i] = FieldCellKind::Fixed;
                fixed_[i] = lines[frontiers.line_of(i)].length_m;
            } else {
                kind_[i] = FieldCellKind::Solved;
                fixed_[i] = 0.0;
            }
        }
    }
    if (g_.contains(uc)) {
        ugv_cell_ = g_.index(uc);
        kind_[ugv_cell_] = FieldCellKind::Fixed;
        fixed_[ugv_cell_] = 0.0;
    }
}

void UgvPlanner::settle_field() const {
    if (!field_pending_) return;
    field_pending_ = false;
    solve_direct();
}

bool UgvPlanner::zero_around(int ugv_cell) {
    const Cell c = g_.cell_of_index(ugv_cell);
    for (int k = -1; k < 8; ++k) {
        const int nx = k < 0 ? c.x : c.x + kDx8[k], ny = k < 0 ? c.y : c.y + kDy8[k];
        if (!g_.contains(nx, ny)) continue;
        const int j = g_.index(nx, ny);
        if (kind_[j] == FieldCellKind::Fixed ? fixed_[j] > 0.0 : !zero_.zero(g_, kind_, fixed_, j)) return false;
    }
    return true;
}

double UgvPlanner::field_log_psi(int i) const {
    settle_field();
    if (used_ == FieldSolver::Direct) return direct_.log_psi(i);
    const double v = field_.psi(i);
    return v > 0.0 ? std::log(v) : -std::numeric_limits<double>::infinity();
}

FieldCellKind UgvPlanner::field_kind(int i) const {
    settle_field();
    return used_ == FieldSolver::Direct ? direct_.kind(i) : field_.kind(i);
}

DirectFieldStats UgvPlanner::solve_direct() const {
    direct_.use_worker(worker_);
    const DirectFieldStats ds = direct_.solve(kind_, fixed_, box_);
    used_ = FieldSolver::Direct;
    return ds;
}

UgvPlan UgvPlanner::plan(const BeliefMap& belief, const FrontierMap& frontiers, Vec2 ugv, const std::vector<std::uint8_t>* ignored) {
    const auto t0 = std::chrono::steady_clock::now();
    if (params_.solver == FieldSolver::Direct) {
        update_configuration_space(belief);  // the SOR field's boundary values are not needed
        set_boundary_values(frontiers, ugv, ignored);
        // Nothing positive around the UGV (no frontier next to its component of the domain):
        // the field is 0 there, exactly, so the descent cannot leave its cell. The plan that
        // extract_plan would make, without the solve; the field is solved if it is read.
        const Cell c = g_.cell_at(ugv);
        if (g_.contains(c) && known_[g_.index(c)] == CellState::Free && zero_around(g_.index(c))) {
            UgvPlan plan;
            plan.descent_path = {ugv};
            plan.failure = UgvFailure::NoReachableFrontier;
            field_pending_ = true;
            used_ = FieldSolver::Direct;
            plan.stats.solver = FieldSolver::Direct;
            plan.stats.field_skipped = true;
            plan.stats.ms_setup = ms_since(t0);
            plan.stats.ms_total = plan.stats.ms_setup;
            return plan;
        }
    } else {
        prepare(belief, frontiers, ugv, ignored);
    }
    const double ms_setup = ms_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    // Auto: where multigrid cannot resolve the field (much of it tiny, SOR would need hundreds
    // of sweeps under the relative rule), solve it directly and keep it as the next warm start.
    const bool direct_first = params_.solver == FieldSolver::Direct || (params_.solver == FieldSolver::Auto && !field_.multigrid_resolves());
    FieldSolveStats all;
    DirectFieldStats ds;
    if (direct_first) {
        ds = solve_direct();
    } else {
        all = params_.solver == FieldSolver::Sor ? field_.solve(params_.order) : field_.solve_multigrid(params_.order);
        used_ = params_.solver == FieldSolver::Sor ? FieldSolver::Sor : FieldSolver::Multigrid;
    }
    double ms_field = ms_since(t1);
    UgvPlan plan = extract_plan(frontiers, ugv);
    if (plan.stalled && used_ != FieldSolver::Direct) {
        // The tolerance rule bounds the update, not the error: where the field is still off by
        // more than its local slope, the ascent can meet a false maximum. Refine everywhere.
        const auto t2 = std::chrono::steady_clock::now();
        field_.mark_all_changed();
        const FieldSolveStats refine = field_.solve(params_.order, params_.field.relative_tolerance * 1e-2);
        ms_field += ms_since(t2);
        all.iterations += refine.iterations;
        all.cell_updates += refine.cell_updates;
        all.converged = refine.converged;
        plan = extract_plan(frontiers, ugv);
    }
    // Whether the field is zero around the UGV only because it underflowed double.
    auto underflowed = [&] {
        const Cell c = g_.cell_at(ugv);
        if (!g_.contains(c)) return false;
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (g_.contains(nx, ny) && field_.connected_to_positive(g_.index(nx, ny))) return true;
        }
        return false;
    };
    if (used_ != FieldSolver::Direct && params_.solver == FieldSolver::Auto &&
        (!all.converged || (!plan.reached_frontier && (plan.stalled || underflowed())))) {
        // SOR did not converge, or left no plan (a stall it could not refine away, or a field
        // that underflowed double along a long corridor): the exact solve decides.
        const auto t2 = std::chrono::steady_clock::now();
        ds = solve_direct();
        ms_field += ms_since(t2);
        plan = extract_plan(frontiers, ugv);
    }
    if (used_ == FieldSolver::Direct && params_.solver == FieldSolver::Auto) {
        std::vector<double>& warm = warm_;
        warm.resize(static_cast<std::size_t>(g_.size()));
        for (int i = 0; i < g_.size(); ++i) warm[i] = direct_.psi(i);
        field_.assign_solution(warm);
    }
    plan.stats.field = all;
    plan.stats.direct = ds;
    plan.stats.solver = used_;
    plan.stats.ms_setup = ms_setup;
    plan.stats.ms_field = ms_field;
    plan.stats.ms_total = ms_since(t0);
    return plan;
}

UgvPlan UgvPlanner::extract_plan(const FrontierMap& frontiers, Vec2 ugv) const {
    settle_field();
    UgvPlan plan;
    const auto t0 = std::chrono::steady_clock::now();
    const Cell start = g_.cell_at(ugv);
    if (!g_.contains(start) || known_[g_.index(start)] != CellState::Free) {
        plan.failure = UgvFailure::NotOnFreeCell;
        return plan;
    }
    // Steepest ascent of psi (descent of phi) over 8-neighbours; psi must strictly increase,
    // so the walk never revisits a cell and always terminates.
    // The ascent compares ln psi (the direct field's values lie below the range of double far
    // along corridors; ln is monotone, so the same steps are taken).
    constexpr double kZero = -std::numeric_limits<double>::infinity();
    auto value_of = [&](int i) { return field_log_psi(i); };
    auto is_target = [&](int i) { return field_kind(i) == FieldCellKind::Fixed && value_of(i) > kZero; };
    auto walkable = [&](int i) { return field_kind(i) == FieldCellKind::Solved || is_target(i); };
    int current = g_.index(start);
    std::vector<int> cells{current};
    double value = value_of(current);
    for (int step = 0; step < g_.size(); ++step) {
        if (is_target(current)) break;
        const Cell c = g_.cell_of_index(current);
        int best = -1;
        double best_value = value;
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (!g_.contains(nx, ny)) continue;
            const int j = g_.index(nx, ny);
            if (!walkable(j)) continue;
            if (k >= 4 && !(walkable(g_.index(nx, c.y)) && walkable(g_.index(c.x, ny)))) continue;  // no corner cutting
            const double vj = value_of(j);
            if (vj > best_value) {
                best_value = vj;
                best = j;
            }
        }
        if (best < 0) break;
        current = best;
        value = best_value;
        cells.push_back(current);
    }
    if (!is_target(current)) {
        for (int i : cells) plan.descent_path.push_back(g_.center(i));
        plan.descent_path.front() = ugv;
        plan.stalled = used_ == FieldSolver::Direct ? value > kZero : std::exp(value) > params_.field.zero_floor;
        // Not stalled: no cell around the UGV's has a positive value. Where all of them lie in
        // components of the domain without a positive boundary value that is exact (no
        // frontier), and the whole field need not be checked for an underflow.
        auto exactly_zero_around = [&] {
            const Cell c = g_.cell_of_index(current);
            for (int k = -1; k < 8; ++k) {
                const int nx = k < 0 ? c.x : c.x + kDx8[k], ny = k < 0 ? c.y : c.y + kDy8[k];
                if (!g_.contains(nx, ny)) continue;
                const int j = g_.index(nx, ny);
                if (field_kind(j) == FieldCellKind::Solved && !direct_.zero_component(j)) return false;
            }
            return true;
        };
        plan.failure = plan.stalled ? UgvFailure::DescentStalled
                       : used_ == FieldSolver::Direct && !exactly_zero_around() && direct_.underflow() ? UgvFailure::FieldUnderflow
                                                                                                     : UgvFailure::NoReachableFrontier;
        plan.stats.ms_path = ms_since(t0);
        return plan;
    }
    UgvPlan along = plan_along(cells, ugv);
    along.target_line = frontiers.line_of(current);
    along.stats.ms_path = ms_since(t0) - along.stats.ms_corridor;
    return along;
}

UgvPlan UgvPlanner::plan_along(const std::vector<int>& cells, Vec2 ugv) const {
    UgvPlan plan;
    require(!cells.empty(), "UgvPlanner::plan_along: empty cell path");
    for (int i : cells) plan.descent_path.push_back(g_.center(i));
    plan.descent_path.front() = ugv;
    plan.reached_frontier = true;
    plan.target = g_.center(cells.back());
    // Shortcut: from each kept point jump to the farthest later point in line of sight through
    // traversable cells.
    auto visible = [&](Vec2 a, Vec2 b) { return segment_clear(g_, a, b, [this](int k) { return traversable(k); }); };
    const std::vector<Vec2>& raw = plan.descent_path;
    // Escape: the UGV's own cell may lie outside the configuration space (an obstacle seen late
    // within radius_m of it). The first step of the descent enters the domain; a box of those two
    // cells then leads the corridor, which starts at the second.
    const bool escape = !traversable(cells[0]);
    if (escape && (cells.size() < 2 || !traversable(cells[1]))) {
        plan.reached_frontier = false;
        plan.failure = UgvFailure::InsideSafetyMargin;
        return plan;
    }
    plan.path = shortcut_path(raw, visible);
    for (std::size_t k = 1; k < plan.path.size(); ++k)
        plan.path_length_m += std::hypot(plan.path[k].x - plan.path[k - 1].x, plan.path[k].y - plan.path[k - 1].y);
    const auto t1 = std::chrono::steady_clock::now();
    if (escape) {
        const Cell a = g_.cell_of_index(cells[0]), b = g_.cell_of_index(cells[1]);
        const std::vector<Vec2> rest(plan.path.begin() + 1, plan.path.end());
        std::vector<Box> boxes = build_corridor(g_, [this](int k) { return traversable(k); }, rest, params_.corridor);
        if (!boxes.empty()) {
            plan.corridor.push_back(cell_range_box(g_, {std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}));
            plan.corridor.insert(plan.corridor.end(), boxes.begin(), boxes.end());
        }
    } else {
        plan.corridor = build_corridor(g_, [this](int k) { return traversable(k); }, plan.path, params_.corridor);
    }
    plan.stats.ms_corridor = ms_since(t1);
    return plan;
}

}  // namespace coex
