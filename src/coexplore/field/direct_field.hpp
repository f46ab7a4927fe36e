#pragma once
// The harmonic field of the paper's Sec. 2.2 / 3.1 solved directly instead of by relaxation.
// The Dirichlet problem is HarmonicField's (same cell kinds and boundary values, psi = -phi):
// for every domain cell i, 4 psi_i - sum of its domain 4-neighbours = sum of its fixed
// 4-neighbours' values (the 5-point Laplace equation, Eq. SOR at its fixed point). The matrix A
// of that system is a symmetric M-matrix, factorised in double as A = L L' by the multifrontal
// method (multifrontal_laplace.hpp, fronts kept between solves), and where that is not enough
// as P A P' = L D L' in long double by a sparse LDL'.
//
// Why this is exact over the whole range of the field (DESIGN "Numerical facts": it decays by
// 0.27-0.71 per cell along corridors, to 1e-106 on the maze and below 1e-308 after ~90 m of a
// 1.2 m corridor):
// - For an M-matrix the factor L has no positive off-diagonal entries, and the right-hand side
//   is non-negative. Forward and back substitution then add up non-negative terms only: no
//   cancellation, so every component of psi comes out with a relative error of a few units of
//   round-off times the number of terms, however small it is. An iterative solver converges in
//   the absolute sense, or (SOR under a relative rule) takes hundreds to thousands of sweeps.
// - Tiny values do not underflow: the solve runs in double, and again with L, D and psi in long
//   double (x87 extended precision, 15 exponent bits) when a value comes within 1e-280 of the
//   largest one or underflows. Long double reaches 1e-4931: about 8600 cells of the narrowest (1 cell wide)
//   domain, 860 m at 0.1 m per cell, and 1450 m of a 1.2 m corridor at the 0.45 m planning
//   radius. The factorisation couples far ends of eliminated stretches with entries as small as
//   the field itself, so a double factor would lose them even with a wider solution vector.
//   Beyond that range the field is 0 and DirectField::underflow() tells it (the planner reports
//   it rather than a missing frontier).
// - Extended precision on x86-64 is x87 arithmetic without fused multiply-adds: the same bits on
//   every processor.
// Cost: both eliminate in the grid's nested-dissection order (George 1973), the multifrontal
// tree's, computed once per map and restricted to each solve's domain. The double solve
// refactorises only the fronts around the cells that changed; the long-double one assembles,
// analyses and factorises anew (docs/experiments.md: AMD on every solve cost more than it saved).
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "coexplore/field/harmonic_field.hpp"
#include "coexplore/field/multifrontal_laplace.hpp"
#include "coexplore/field/zero_components.hpp"
#include "coexplore/map/grid.hpp"

namespace coex {

struct DirectFieldStats {
    int unknowns = 0;               ///< domain cells
    long long factor_nonzeros = 0;  ///< nonzeros of L below the diagonal
    int fronts = 0;                 ///< fronts of the multifrontal factorisation
    int fronts_factorised = 0;      ///< of those, factorised in this solve (the others were kept)
};

/// Not thread-safe, also through its const accessors: they back-substitute when asked.
class DirectField {
public:
    DirectField() = default;
    explicit DirectField(const GridGeometry& g);
    /// A second thread for the factorisation (MultifrontalLaplace::use_worker: the same field,
    /// bit for bit). Null: one thread. The worker must outlive its use and run nothing else
    /// meanwhile.
    void use_worker(WorkerThread* worker) { worker_ = worker; }

    /// Solves the Dirichlet problem for these cell kinds and fixed values (as
    /// HarmonicField::set_boundary takes them: a solved cell never on the grid border, fixed
    /// values >= 0). The factorisation and the forward substitution are done here; the back
    /// substitution of each front when a value below it is first read. Kinds and values: a
    /// std::vector or a ZeroedArray of one per grid cell (sizes checked).
    template <class Kinds, class Values>
    DirectFieldStats solve(const Kinds& kind, const Values& fixed_psi) {
        return solve(kind, fixed_psi, GridBox::all(g_));
    }
    /// The same, told that every cell whose kind is not Outside lies in `window` (a
    /// precondition, not checked; the planner passes the box of the known cells): when the
    /// window holds the last solve's, the work outside it is skipped (the same bits).
    template <class Kinds, class Values>
    DirectFieldStats solve(const Kinds& kind, const Values& fixed_psi, const GridBox& window) {
        require_valid_boundary(g_, kind.data(), kind.size(), fixed_psi.size());
        return solve_cells(kind.data(), fixed_psi.data(), window);
    }

    const GridGeometry& geometry() const { return g_; }
    FieldCellKind kind(int i) const { return kind_[i]; }
    /// ln psi; -infinity where psi is 0 (outside, a zero boundary value, a domain component
    /// without a positive boundary value, or beyond the range of long double). Taken when asked
    /// (the descent reads a few hundred cells of tens of thousands): from the double solution
    /// while the values read lie within 1e-280 of the largest boundary value (psi never exceeds
    /// it), otherwise after the whole field was checked, as every value was before 2026-12-18,
    /// and solved again in long double where that check asks for it.
    double log_psi(int i) const;
    /// psi itself, 0 where it lies below the range of double (use log_psi to compare there).
    double psi(int i) const;
    /// Whether domain cells connected to a positive boundary value came out as 0 (the field
    /// fell below the range of long double along the way). Checks the whole field.
    bool underflow() const;
    /// Whether domain cell i lies in a component of the domain (4-connected solved cells)
    /// that touches no positive boundary value: psi is 0 on all of it (maximum principle), so
    /// log_psi answers -infinity there without the whole field's check, and a UGV in it has no
    /// reachable frontier rather than an underflowed field. False for any other cell
    /// (ZeroComponents).
    bool zero_component(int i) const { return zero_.zero(g_, kind_, fixed_, i); }
    /// Whether the values read since the last solve needed the long-double solve.
    bool long_double() const { return long_double_; }

private:
    // The double solve: the multifrontal factorisation (kept between solves) and the forward
    // substitution.
    DirectFieldStats solve_cells(const FieldCellKind* kind, const double* fixed_psi, const GridBox& window);
    void solve_multifrontal(const FieldCellKind* kind, const double* fixed_psi, DirectFieldStats& stats);
    // Every value of the double solve checked for its range; where one came near it or
    // underflowed, the long-double solve (log_psi_, underflow_). Once per solve.
    void ensure_exact() const;
    // log_psi_ and underflow_ from the solution value(k) of order_[k]; false when it came near
    // the range of double (for Scalar = double).
    template <class Scalar, class Value>
    bool store_solution(Value value) const;
    template <class Scalar>
    void solve_in() const;
    // order_ for this domain, over the grid or (nested) the window's rectangles.
    void update_order(const FieldCellKind* kind, bool nested, const GridBox& window);

    GridGeometry g_;
    ZeroedArray<FieldCellKind> kind_;  // the kinds of the last solve (zero pages: Outside, until written)
    ZeroedArray<double> fixed_;    // the boundary values of the last solve
    double max_fixed_ = 0.0;       // the largest of them next to the domain: psi <= it (maximum principle)
    mutable std::vector<double> log_psi_;  // of the long-double solve (long_double_), made by the first
    mutable bool long_double_ = false;
    mutable bool exact_checked_ = true;  // ensure_exact ran since the last solve
    mutable bool underflow_ = false;
    mutable ZeroComponents zero_;  // zero_component's answers for the last solve
    GridBox window_;             // of the last solve
    std::vector<int> order_;     // domain cells in elimination order
    std::vector<int> previous_order_;  // of the solve before: where mask_ and rhs_ are cleared
    mutable std::vector<int> position_;  // of the long-double solve: each cell's in order_, -1 when not in the domain
    std::vector<int> grid_order_;  // every cell of the grid in nested-dissection order
    std::vector<int> window_order_;  // the cells of the rectangles meeting the window, in that order
    GridBox window_order_box_;     // the window of window_order_
    mutable MultifrontalLaplace multifrontal_;
    WorkerThread* worker_ = nullptr;
    ZeroedArray<std::uint8_t> mask_;  // the domain, per grid cell (zero pages until written)
    ZeroedArray<double> rhs_;        // the right-hand side, per grid cell
};

}  // namespace coex
