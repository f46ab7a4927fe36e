#include "coexplore/field/harmonic_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// Calls f on cell s and its 4-neighbours in the grid. Seeds may lie on the border; solved cells
// never do, and need no bounds checks (the common case after a multigrid correction).
template <class F>
void for_cell_and_neighbours(const GridGeometry& g, const std::vector<FieldCellKind>& kind, int s, F&& f) {
    f(s);
    const int w = g.width;
    if (kind[s] == FieldCellKind::Solved) {
        f(s + 1);
        f(s - 1);
        f(s + w);
        f(s - w);
        return;
    }
    const Cell c = g.cell_of_index(s);
    if (c.x + 1 < g.width) f(s + 1);
    if (c.x > 0) f(s - 1);
    if (c.y + 1 < g.height) f(s + w);
    if (c.y > 0) f(s - w);
}

}  // namespace

HarmonicField::HarmonicField(const GridGeometry& g, FieldParams params)
    : g_(g),
      params_(params),
      kind_(static_cast<std::size_t>(g.size()), FieldCellKind::Outside),
      psi_(static_cast<std::size_t>(g.size()), 0.0),
      dirty_(static_cast<std::size_t>(g.size()), 0),
      multigrid_(params.multigrid) {
    require(params.omega > 0.0 && params.omega < 2.0, "HarmonicField: omega must be in (0, 2)");
    require(params.relative_tolerance > 0.0, "HarmonicField: tolerance must be positive");
}

void require_valid_boundary(const GridGeometry& g, const FieldCellKind* kind, std::size_t kinds, std::size_t values) {
    require(kinds == static_cast<std::size_t>(g.size()) && kinds == values, "harmonic field: boundary arrays differ from the grid");
    const int w = g.width, h = g.height;
    auto not_solved = [&](int x, int y) {
        require(kind[g.index(x, y)] != FieldCellKind::Solved,
                "harmonic field: a solved cell lies on the grid border (make the border Fixed or Outside)");
    };
    for (int x = 0; x < w; ++x) not_solved(x, 0), not_solved(x, h - 1);
    for (int y = 0; y < h; ++y) not_solved(0, y), not_solved(w - 1, y);
}

void HarmonicField::set_boundary_cells(const FieldCellKind* kind, const double* fixed_psi) {
    const int w = g_.width;
    seeds_.clear();
    new_cells_.clear();
    queue_.clear();  // positive boundary values: the sources of the fill below
    for (int i = 0; i < g_.size(); ++i) {
        const FieldCellKind k = kind[i];
        const bool was_domain = kind_[i] == FieldCellKind::Solved;
        if (k == FieldCellKind::Fixed) {
            if (kind_[i] != k || psi_[i] != fixed_psi[i]) seeds_.push_back(i);
            psi_[i] = fixed_psi[i];
            if (psi_[i] > 0.0) queue_.push_back(i);
        } else if (k == FieldCellKind::Solved) {
            if (!was_domain) {
                seeds_.push_back(i);
                new_cells_.push_back(i);
            }
        } else {
            if (kind_[i] != k) seeds_.push_back(i);
            psi_[i] = 0.0;
        }
        kind_[i] = k;
    }
    // A component of the domain that touches no positive boundary value (its frontiers are
    // gone) has the exact solution 0. Set it at once: relaxing there decays geometrically, and
    // the relative rule would follow the decay down to zero_floor (thousands of sweeps).
    // Breadth-first fill from the positive cells through the domain.
    reached_.assign(kind_.size(), 0);
    for (int s : queue_) reached_[s] = 1;
    auto enter = [&](int j) {
        if (kind_[j] == FieldCellKind::Solved && !reached_[j]) {
            reached_[j] = 1;
            queue_.push_back(j);
        }
    };
    for (std::size_t head = 0; head < queue_.size(); ++head) for_cell_and_neighbours(g_, kind_, queue_[head], enter);
    for (int i = 0; i < g_.size(); ++i)
        if (kind_[i] == FieldCellKind::Solved && !reached_[i]) psi_[i] = 0.0;
    // Cells new to the domain: the mean of their valued neighbours (a Jacobi step), a closer
    // start than zero where the field is tiny.
    for (int i : new_cells_) {
        double sum = 0.0;
        int n = 0;
        for (const int j : {i + 1, i - 1, i + w, i - w}) {
            if (kind_[j] == FieldCellKind::Outside) continue;
            sum += psi_[j];
            ++n;
        }
        psi_[i] = n > 0 ? sum / n : 0.0;
    }
}

void HarmonicField::build_order(UpdateOrder order) {
    sweep_.clear();
    position_.assign(kind_.size(), -1);
    auto visit = [&](int j) {
        if (kind_[j] == FieldCellKind::Solved && position_[j] < 0) {
            position_[j] = static_cast<int>(sweep_.size());
            sweep_.push_back(j);
        }
    };
    if (order == UpdateOrder::RowWise) {
        for (int i = 0; i < g_.size(); ++i) visit(i);
        return;
    }
    // Spreading order (paper Fig. 2e): breadth-first over the domain from the changed cells.
    for (int s : seeds_) for_cell_and_neighbours(g_, kind_, s, visit);
    for (std::size_t head = 0; head < sweep_.size(); ++head) for_cell_and_neighbours(g_, kind_, sweep_[head], visit);
    // Domain cells not reached from a seed (components without change) keep their values.
}

void HarmonicField::mark_all_changed() {
    seeds_.clear();
    for (int i = 0; i < g_.size(); ++i)
        if (kind_[i] == FieldCellKind::Solved) seeds_.push_back(i);
}

bool HarmonicField::multigrid_resolves() const {
    // Multigrid resolves values down to about its residual tolerance times the largest one.
    // Where much of the domain lies far below (long corridors, the maze), SOR under the relative
    // rule has to do that part alone anyway: then skip multigrid. A value of exactly 0 says
    // nothing (a cold start, a component without frontiers), only tiny positive ones count.
    double warm_scale = 0.0;
    for (double v : psi_) warm_scale = std::max(warm_scale, v);
    int domain = 0, unresolved = 0;
    for (std::size_t i = 0; i < psi_.size(); ++i)
        if (kind_[i] == FieldCellKind::Solved) {
            ++domain;
            if (psi_[i] > 0.0 && psi_[i] < kMultigridReach * warm_scale) ++unresolved;
        }
    return unresolved <= params_.multigrid_skip_fraction * domain;
}

void HarmonicField::assign_solution(const std::vector<double>& psi) {
    require(psi.size() == psi_.size(), "HarmonicField::assign_solution: size differs from the grid");
    for (std::size_t i = 0; i < psi_.size(); ++i)
        if (kind_[i] == FieldCellKind::Solved) psi_[i] = psi[i] < params_.zero_floor ? 0.0 : psi[i];
    seeds_.clear();
}

FieldSolveStats HarmonicField::solve_multigrid(UpdateOrder order) {
    if (seeds_.empty()) return solve(order);
    if (!multigrid_resolves()) return solve(order);
    solved_mask_.resize(kind_.size());
    for (std::size_t i = 0; i < kind_.size(); ++i) solved_mask_[i] = kind_[i] == FieldCellKind::Solved ? 1 : 0;
    warm_ = psi_;
    const MultigridStats mg = multigrid_.correct(g_, solved_mask_, psi_);
    double scale = 0.0;
    for (double v : psi_) scale = std::max(scale, v);
    // Keep the correction where multigrid resolves the value (above its noise); the cells it
    // changed join the seeds, so SOR revisits them and their neighbours (and no others).
    const double floor = kMultigridFloor * scale, tol = params_.relative_tolerance;
    for (std::size_t i = 0; i < psi_.size(); ++i) {
        if (!solved_mask_[i]) continue;
        if (!(psi_[i] >= floor)) psi_[i] = warm_[i];
        if (std::abs(psi_[i] - warm_[i]) > tol * std::max(psi_[i], warm_[i])) seeds_.push_back(static_cast<int>(i));
    }
    FieldSolveStats stats = solve(order);
    stats.multigrid_iterations = mg.iterations;
    return stats;
}

FieldSolveStats HarmonicField::solve(UpdateOrder order) { return solve(order, params_.relative_tolerance); }

FieldSolveStats HarmonicField::solve(UpdateOrder order, double relative_tolerance) {
    require(relative_tolerance > 0.0, "HarmonicField: tolerance must be positive");
    FieldSolveStats stats;
    stats.seeds = static_cast<int>(seeds_.size());
    build_order(order);
    const int w = g_.width;
    const double omega = params_.omega, tol = relative_tolerance, floor = params_.zero_floor;
    double* psi = psi_.data();
    std::uint8_t* dirty = dirty_.data();
    // Only cells next to a change are revisited: initially those in or beside the seeds.
    std::fill(dirty_.begin(), dirty_.end(), 0);
    for (int s : seeds_) for_cell_and_neighbours(g_, kind_, s, [dirty](int j) { dirty[j] = 1; });
    // Outside cells are never 4-neighbours of Solved cells (a free cell beside an unknown one is
    // a frontier, which is Fixed), and reading one would give 0 all the same.
    auto relax = [&](int i) {  // one update (Eq. SOR); true when it changed psi beyond the tolerance
        const double old = psi[i];
        double value = (1.0 - omega) * old + 0.25 * omega * (psi[i + 1] + psi[i - 1] + psi[i + w] + psi[i - w]);
        if (value < floor) value = 0.0;  // over-relaxation may overshoot below zero near 0
        psi[i] = value;
        ++stats.cell_updates;
        const double change = std::abs(value - old);
        return change > tol * std::max(value, old) && change > 0.0;
    };
    // Two representations of the same sweep. Dense: flags per cell, every cell of the order
    // checked. Sparse, once a sweep updates fewer than 1/16 of the cells: flags per position in
    // the order, skipped 8 at a time. Both update the same cells in the same order.
    const std::size_t cells = sweep_.size();
    bool sparse = false;
    long long updates_before = 0;
    while (stats.iterations < params_.max_iterations) {
        bool any_change = false;
        if (!sparse && stats.iterations > 0 && (stats.cell_updates - updates_before) * 16 < static_cast<long long>(cells)) {
            sparse = true;
            dirty_at_.resize(cells);
            for (std::size_t k = 0; k < cells; ++k) dirty_at_[k] = dirty[sweep_[k]];
        }
        updates_before = stats.cell_updates;
        if (!sparse) {
            for (const int i : sweep_) {
                if (!dirty[i]) continue;
                dirty[i] = 0;
                if (relax(i)) {
                    dirty[i] = dirty[i + 1] = dirty[i - 1] = dirty[i + w] = dirty[i - w] = 1;
                    any_change = true;
                }
            }
        } else {
            std::uint8_t* at = dirty_at_.data();
            const int* position = position_.data();
            auto mark = [&](int j) {
                if (position[j] >= 0) at[position[j]] = 1;
            };
            for (std::size_t k = 0; k < cells;) {
                if (k % 8 == 0 && k + 8 <= cells) {
                    std::uint64_t eight;
                    std::memcpy(&eight, at + k, sizeof eight);
                    if (eight == 0) {
                        k += 8;
                        continue;
                    }
                }
                if (at[k]) {
                    at[k] = 0;
                    const int i = sweep_[k];
                    if (relax(i)) {
                        mark(i);
                        mark(i + 1);
                        mark(i - 1);
                        mark(i + w);
                        mark(i - w);
                        any_change = true;
                    }
                }
                ++k;
            }
        }
        ++stats.iterations;
        if (!any_change) {
            stats.converged = true;
            break;
        }
    }
    seeds_.clear();
    return stats;
}

}  // namespace coex
