#include "coexplore/field/direct_field.hpp"

#include <Eigen/OrderingMethods>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "coexplore/util/error.hpp"

namespace coex {

DirectField::DirectField(const GridGeometry& g)
    : g_(g),
      kind_(static_cast<std::size_t>(g.size())),   // every cell Outside
      fixed_(static_cast<std::size_t>(g.size())),  // at 0: the first solve is nested in its window too
      multifrontal_(g) {
}

double DirectField::psi(int i) const { return std::exp(log_psi(i)); }

void DirectField::update_order(const FieldCellKind* kind, bool nested, const GridBox& window) {
    // The grid's nested-dissection order restricted to the domain: its separators restricted to
    // any domain are separators of that domain, so one order computed once serves every solve.
    // It is the multifrontal factorisation's dissection, so both solves eliminate alike. Nested
    // in the last window: the rectangles that miss this window hold no domain cell, now or at
    // the last solve, so they are left out.
    const std::vector<int>* cells = &grid_order_;
    if (nested) {
        if (!(window == window_order_box_) || window_order_.empty()) {  // the same window: the same cells
            multifrontal_.elimination_order(window, window_order_);
            window_order_box_ = window;
        }
        cells = &window_order_;
    } else if (grid_order_.empty()) {
        grid_order_ = multifrontal_.elimination_order();
    }
    previous_order_.swap(order_);
    order_.clear();
    for (const int c : *cells)
        if (kind[c] == FieldCellKind::Solved) order_.push_back(c);
}

namespace {
// Values this far below the largest one (double reaches 1e-308) go to long double.
constexpr double kNearRange = 1e-280;
}  // namespace

template <class Scalar>
void DirectField::solve_in() const {
    const ZeroedArray<FieldCellKind>& kind = kind_;
    const ZeroedArray<double>& fixed_psi = fixed_;
    using Matrix = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
    using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
    const int w = g_.width, n = static_cast<int>(order_.size());
    // Each domain cell's position in order_ (-1 elsewhere), made here: only this rare solve needs it.
    position_.assign(static_cast<std::size_t>(g_.size()), -1);
    for (int k = 0; k < n; ++k) position_[order_[k]] = k;
    // Lower triangle of P A P' by columns, and the right-hand side: the fixed neighbours' values.
    Matrix a(n, n);
    a.reserve(Eigen::VectorXi::Constant(n, 5));
    Vector b = Vector::Zero(n);
    for (int k = 0; k < n; ++k) {
        const int c = order_[k];
        int rows[5], m = 0;
        rows[m++] = k;
        for (const int j : {c - w, c - 1, c + 1, c + w}) {
            const FieldCellKind kj = kind[j];
            if (kj == FieldCellKind::Solved) {
                if (position_[j] > k) rows[m++] = position_[j];
            } else if (kj == FieldCellKind::Fixed) {
                b[k] += static_cast<Scalar>(fixed_psi[j]);
            }
            // Outside cells never border solved ones (a free cell beside an unknown one is a
            // frontier, which is Fixed); were one to, it would count as 0.
        }
        for (int r = 1; r < m; ++r)  // insertion sort of at most 5 rows
            for (int q = r; q > 0 && rows[q - 1] > rows[q]; --q) std::swap(rows[q - 1], rows[q]);
        for (int r = 0; r < m; ++r) a.insert(rows[r], k) = rows[r] == k ? Scalar(4) : Scalar(-1);
    }
    a.makeCompressed();
    // The factor is not kept: Eigen's decompositions cannot be copied, and the next solve
    // factorises anew.
    Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
    ldlt.analyzePattern(a);
    ldlt.factorize(a);
    require(ldlt.info() == Eigen::Success, "DirectField: the LDL' factorisation failed (the Laplacian should be positive definite)");
    const Vector x = ldlt.solve(b);
    store_solution<Scalar>([&](int k) { return x[k]; });
}

template <class Scalar, class Value>
bool DirectField::store_solution(Value value) const {
    const ZeroedArray<FieldCellKind>& kind = kind_;
    const int w = g_.width, n = static_cast<int>(order_.size());
    constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
    const Scalar near_range = static_cast<Scalar>(kNearRange);
    Scalar largest = 0;
    for (int k = 0; k < n; ++k) largest = std::max(largest, static_cast<Scalar>(value(k)));
    for (int k = 0; k < n; ++k) {
        const Scalar v = static_cast<Scalar>(value(k));
        if constexpr (std::is_same_v<Scalar, long double>) {
            log_psi_[order_[k]] = v > 0 ? static_cast<double>(std::log(v)) : kMinusInf;
        } else {
            if (v > 0 && v < near_range * largest) return false;
        }
    }
    // Underflow: a domain cell at 0 next to a positive one means the value fell out of range (a
    // harmonic function is 0 on a whole component or positive on all of it).
    const double* x = nullptr;  // the double solve's values, complete (ensure_exact)
    if constexpr (!std::is_same_v<Scalar, long double>) x = multifrontal_.solution();
    auto positive = [&](int c) {
        if constexpr (std::is_same_v<Scalar, long double>) return log_psi_[c] != kMinusInf;
        else return x[c] > 0.0;
    };
    underflow_ = false;
    for (int k = 0; k < n && !underflow_; ++k) {
        const int c = order_[k];
        if (positive(c)) continue;
        for (const int j : {c - w, c - 1, c + 1, c + w})
            if (kind[j] == FieldCellKind::Solved && positive(j)) underflow_ = true;
    }
    return !underflow_ || std::is_same_v<Scalar, long double>;
}

void DirectField::solve_multifrontal(const FieldCellKind* kind, const double* fixed_psi, DirectFieldStats& stats) {
    const int w = g_.width;
    const std::size_t cells = static_cast<std::size_t>(g_.size());
    mask_.ensure_size(cells);
    rhs_.ensure_size(cells);
    for (const int c : previous_order_) {  // 0 outside the domain: cleared where it was
        mask_[c] = 0;
        rhs_[c] = 0.0;
    }
    max_fixed_ = 0.0;
    for (const int c : order_) {
        mask_[c] = 1;
        double b = 0.0;
        for (const int j : {c - w, c - 1, c + 1, c + w})
            if (kind[j] == FieldCellKind::Fixed) {
                b += fixed_psi[j];
                max_fixed_ = std::max(max_fixed_, fixed_psi[j]);
            }
        rhs_[c] = b;
    }
    multifrontal_.use_worker(worker_);
    const MultifrontalStats ms = multifrontal_.factorise(mask_, window_);
    stats.factor_nonzeros = ms.factor_entries;
    stats.fronts = ms.fronts;
    stats.fronts_factorised = ms.factorised;
    multifrontal_.forward(rhs_);
}

void DirectField::ensure_exact() const {
    if (exact_checked_) return;
    exact_checked_ = true;
    // Double precision first; long double when the field comes near the range of double (its
    // smallest values, or the factor's couplings between far ends, which are about as small).
    const double* x = multifrontal_.solution();
    if (store_solution<double>([&](int k) { return x[order_[k]]; })) return;
    constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
    log_psi_.resize(static_cast<std::size_t>(g_.size()));  // the first long-double solve makes it
    for (int i = 0; i < g_.size(); ++i) log_psi_[i] = kind_[i] == FieldCellKind::Fixed && fixed_[i] > 0.0 ? std::log(fixed_[i]) : kMinusInf;
    solve_in<long double>();
    long_double_ = true;
}

double DirectField::log_psi(int i) const {
    constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
    if (long_double_) return log_psi_[i];
    switch (kind_[i]) {
        case FieldCellKind::Fixed: return fixed_[i] > 0.0 ? std::log(fixed_[i]) : kMinusInf;
        case FieldCellKind::Solved: {
            const double v = multifrontal_.solution(i);
            // A value within range of the largest boundary value is exact in double whatever
            // the rest of the field (the substitutions add non-negative terms: one lost below
            // 1e-308 changes it by a relative 1e-28 at most). Others need the whole check.
            if (!(v > 0.0 && v >= kNearRange * max_fixed_) && !exact_checked_) {
                if (!(v > 0.0) && zero_component(i)) return kMinusInf;  // 0, not underflowed
                ensure_exact();
                if (long_double_) return log_psi_[i];
            }
            return v > 0.0 ? std::log(v) : kMinusInf;
        }
        default: return kMinusInf;
    }
}

bool DirectField::underflow() const {
    ensure_exact();
    return underflow_;
}

DirectFieldStats DirectField::solve_cells(const FieldCellKind* kind, const double* fixed_psi, const GridBox& window) {
    DirectFieldStats stats;
    const std::size_t cells = static_cast<std::size_t>(g_.size());
    // Nested: outside this window every cell is Outside with value 0, now and at the last solve
    // (whose window this one holds), so kind_ and fixed_ need copying inside it only.
    const bool nested = kind_.size() == cells && fixed_.size() == cells && window.contains(window_);
    window_ = window;
    update_order(kind, nested, window);
    kind_.ensure_size(cells);  // of this size already when nested
    fixed_.ensure_size(cells);
    const GridBox copied = nested ? window : GridBox::all(g_);
    copy_box(g_, copied, kind, kind_.data());
    copy_box(g_, copied, fixed_psi, fixed_.data());
    long_double_ = false;
    underflow_ = false;
    zero_.reset();
    const int n = static_cast<int>(order_.size());
    stats.unknowns = n;
    exact_checked_ = n == 0;
    if (n == 0) return stats;
    solve_multifrontal(kind, fixed_psi, stats);
    return stats;
}

}  // namespace coex
