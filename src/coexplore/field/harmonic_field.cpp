#include "coexplore/field/harmonic_field.hpp"

#include <algorithm>
#include <cmath>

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
    }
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

void HarmonicField::build_order(UpdateOrder order, std::vector<int>& out) const {
    out.clear();
    if (order == UpdateOrder::RowWise) {
        for (int i = 0; i < g_.size(); ++i)
            if (kind_[i] == FieldCellKind::Solved) out.push_back(i);
        return;
    }
    // Spreading order (paper Fig. 2e): breadth-first over the domain from the changed cells.
    std::vector<std::uint8_t> seen(kind_.size(), 0);
    auto visit = [&](int j) {
        if (kind_[j] == FieldCellKind::Solved && !seen[j]) {
            seen[j] = 1;
            out.push_back(j);
        }
    };
    auto visit_neighbours = [&](int i) {
        const Cell c = g_.cell_of_index(i);
        for (int k = 0; k < 4; ++k)
            if (g_.contains(c.x + kDx4[k], c.y + kDy4[k])) visit(g_.index(c.x + kDx4[k], c.y + kDy4[k]));
    };
    for (int s : seeds_) {
        visit(s);
        visit_neighbours(s);
    }
    for (std::size_t head = 0; head < out.size(); ++head) visit_neighbours(out[head]);
    // Domain cells not reached from a seed (components without change) keep their values.
}

FieldSolveStats HarmonicField::solve(UpdateOrder order) {
    FieldSolveStats stats;
    stats.seeds = static_cast<int>(seeds_.size());
    std::vector<int> sweep;
    build_order(order, sweep);
    const int w = g_.width;
    const double omega = params_.omega, tol = params_.relative_tolerance, floor = params_.zero_floor;
    // Only cells next to a change are revisited: initially those in or beside the seeds.
    std::fill(dirty_.begin(), dirty_.end(), 0);
    auto mark_neighbours = [&](int i) {
        const Cell c = g_.cell_of_index(i);
        if (c.x + 1 < g_.width) dirty_[i + 1] = 1;
        if (c.x > 0) dirty_[i - 1] = 1;
        if (c.y + 1 < g_.height) dirty_[i + w] = 1;
        if (c.y > 0) dirty_[i - w] = 1;
    };
    for (int s : seeds_) {
        dirty_[s] = 1;
        mark_neighbours(s);
    }
    // Neighbour values outside the grid never occur: the border cells of any domain are Fixed
    // or Outside, and Outside cells are never read (they are not 4-neighbours of Solved cells:
    // a free cell beside an unknown one is a frontier, which is Fixed). Reading psi_ of an
    // Outside cell gives 0 all the same.
    while (stats.iterations < params_.max_iterations) {
        bool any_change = false;
        for (int i : sweep) {
            if (!dirty_[i]) continue;
            dirty_[i] = 0;
            const Cell c = g_.cell_of_index(i);
            const double right = c.x + 1 < g_.width ? psi_[i + 1] : 0.0;
            const double left = c.x > 0 ? psi_[i - 1] : 0.0;
            const double up = c.y + 1 < g_.height ? psi_[i + w] : 0.0;
            const double down = c.y > 0 ? psi_[i - w] : 0.0;
            const double old = psi_[i];
            double value = (1.0 - omega) * old + 0.25 * omega * (right + left + up + down);  // Eq. SOR
            if (value < floor) value = 0.0;  // over-relaxation may overshoot below zero near 0
            psi_[i] = value;
            ++stats.cell_updates;
            const double change = std::abs(value - old);
            if (change > tol * std::max(value, old) && change > 0.0) {
                mark_neighbours(i);
                dirty_[i] = 1;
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
