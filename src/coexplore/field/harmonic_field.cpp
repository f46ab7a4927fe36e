#include "coexplore/field/harmonic_field.hpp"

#include <algorithm>
#include <cmath>

#include "coexplore/map/inflation.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

HarmonicField::HarmonicField(const GridGeometry& g, FieldParams params)
    : g_(g),
      params_(params),
      kind_(static_cast<std::size_t>(g.size()), FieldCellKind::Outside),
      psi_(static_cast<std::size_t>(g.size()), 0.0),
      dirty_(static_cast<std::size_t>(g.size()), 0) {
    require(params.omega > 0.0 && params.omega < 2.0, "HarmonicField: omega must be in (0, 2)");
    require(params.relative_tolerance > 0.0, "HarmonicField: tolerance must be positive");
}

void HarmonicField::set_boundary(const std::vector<FieldCellKind>& kind, const std::vector<double>& fixed_psi) {
    require(static_cast<int>(kind.size()) == g_.size() && kind.size() == fixed_psi.size(),
            "HarmonicField: boundary arrays differ from the grid");
    seeds_.clear();
    std::vector<int> new_cells;
    for (int i = 0; i < g_.size(); ++i) {
        const FieldCellKind k = kind[i];
        const bool was_domain = kind_[i] == FieldCellKind::Solved;
        if (k == FieldCellKind::Fixed) {
            if (kind_[i] != k || psi_[i] != fixed_psi[i]) seeds_.push_back(i);
            psi_[i] = fixed_psi[i];
        } else if (k == FieldCellKind::Solved) {
            if (!was_domain) {
                seeds_.push_back(i);
                new_cells.push_back(i);
            }
        } else {
            if (kind_[i] != k) seeds_.push_back(i);
            psi_[i] = 0.0;
        }
        kind_[i] = k;
        if (k == FieldCellKind::Solved) {
            const Cell c = g_.cell_of_index(i);
            require(c.x > 0 && c.y > 0 && c.x + 1 < g_.width && c.y + 1 < g_.height,
                    "HarmonicField: a solved cell lies on the grid border (make the border Fixed or Outside)");
        }
    }
    // A component of the domain that touches no positive boundary value (its frontiers are
    // gone) has the exact solution 0. Set it at once: relaxing there decays geometrically, and
    // the relative rule would follow the decay down to zero_floor (thousands of sweeps).
    std::vector<std::uint8_t> domain(kind_.size(), 0);
    std::vector<int> positive;
    for (int i = 0; i < g_.size(); ++i) {
        domain[i] = kind_[i] == FieldCellKind::Solved ? 1 : 0;
        if (kind_[i] == FieldCellKind::Fixed && psi_[i] > 0.0) positive.push_back(i);
    }
    const std::vector<std::uint8_t> reached = flood_fill(g_, domain, positive);
    for (int i = 0; i < g_.size(); ++i)
        if (domain[i] && !reached[i]) psi_[i] = 0.0;
    // Cells new to the domain: the mean of their valued neighbours (a Jacobi step), a closer
    // start than zero where the field is tiny.
    for (int i : new_cells) {
        const Cell c = g_.cell_of_index(i);
        double sum = 0.0;
        int n = 0;
        for (int k = 0; k < 4; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            if (!g_.contains(nx, ny)) continue;
            const int j = g_.index(nx, ny);
            if (kind_[j] == FieldCellKind::Outside) continue;
            sum += psi_[j];
            ++n;
        }
        psi_[i] = n > 0 ? sum / n : 0.0;
    }
}

void HarmonicField::build_order(UpdateOrder order) {
    sweep_.clear();
    if (order == UpdateOrder::RowWise) {
        for (int i = 0; i < g_.size(); ++i)
            if (kind_[i] == FieldCellKind::Solved) sweep_.push_back(i);
        return;
    }
    // Spreading order (paper Fig. 2e): breadth-first over the domain from the changed cells.
    // Solved cells are never on the grid border (checked in set_boundary), so i +- 1 and
    // i +- width are always cells of the grid.
    const int w = g_.width;
    seen_.assign(kind_.size(), 0);
    auto visit = [&](int j) {
        if (kind_[j] == FieldCellKind::Solved && !seen_[j]) {
            seen_[j] = 1;
            sweep_.push_back(j);
        }
    };
    for (int s : seeds_) {
        visit(s);
        const Cell c = g_.cell_of_index(s);  // seeds may lie on the border
        if (c.x + 1 < g_.width) visit(s + 1);
        if (c.x > 0) visit(s - 1);
        if (c.y + 1 < g_.height) visit(s + w);
        if (c.y > 0) visit(s - w);
    }
    for (std::size_t head = 0; head < sweep_.size(); ++head) {
        const int i = sweep_[head];
        visit(i + 1);
        visit(i - 1);
        visit(i + w);
        visit(i - w);
    }
    // Domain cells not reached from a seed (components without change) keep their values.
}

void HarmonicField::mark_all_changed() {
    seeds_.clear();
    for (int i = 0; i < g_.size(); ++i)
        if (kind_[i] == FieldCellKind::Solved) seeds_.push_back(i);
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
    for (int s : seeds_) {
        dirty[s] = 1;
        const Cell c = g_.cell_of_index(s);
        if (c.x + 1 < g_.width) dirty[s + 1] = 1;
        if (c.x > 0) dirty[s - 1] = 1;
        if (c.y + 1 < g_.height) dirty[s + w] = 1;
        if (c.y > 0) dirty[s - w] = 1;
    }
    // Outside cells are never 4-neighbours of Solved cells (a free cell beside an unknown one is
    // a frontier, which is Fixed), and reading one would give 0 all the same.
    while (stats.iterations < params_.max_iterations) {
        bool any_change = false;
        for (const int i : sweep_) {
            if (!dirty[i]) continue;
            dirty[i] = 0;
            const double old = psi[i];
            double value = (1.0 - omega) * old + 0.25 * omega * (psi[i + 1] + psi[i - 1] + psi[i + w] + psi[i - w]);  // Eq. SOR
            if (value < floor) value = 0.0;  // over-relaxation may overshoot below zero near 0
            psi[i] = value;
            ++stats.cell_updates;
            const double change = std::abs(value - old);
            if (change > tol * std::max(value, old) && change > 0.0) {
                dirty[i] = dirty[i + 1] = dirty[i - 1] = dirty[i + w] = dirty[i - w] = 1;
                any_change = true;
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
