#pragma once
// Harmonic potential field of the paper's Sec. 2.2 / 3.1, solved by successive over-relaxation
// (Eq. SOR) with a warm start and two update orders: row by row, and the paper's spreading
// order (breadth-first outward from the cells whose boundary condition or domain changed).
//
// Representation: we store psi = -phi >= 0, so frontier cells hold +length of their line and
// obstacles / the UGV hold 0; the UGV descends phi, i.e. climbs psi. The semantics are the
// paper's boundary conditions unchanged.
//
// Numerics (see shared DESIGN "Numerical facts"): harmonic fields decay exponentially along
// corridors (by ~0.54 per cell in a 1 m corridor for a 0.3 m UGV), so far from frontiers psi is
// tiny but, in double precision, still resolved relative to itself down to 1e-300 (over a
// thousand cells of the narrowest corridor). What breaks naive solvers is the stopping rule: an
// absolute threshold stops while tiny values are still noise. We stop on the RELATIVE change:
// a cell's update counts as converged when |delta psi| <= tol * psi (tol = 1e-6 by default), and
// a cell whose neighbours all changed by less than that is not revisited. Both orders use the
// same rule, the same cells and the same omega, so their iteration counts are comparable.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coexplore/field/multigrid_correction.hpp"
#include "coexplore/map/grid.hpp"

namespace coex {

enum class UpdateOrder { RowWise, Spreading };

struct FieldParams {
    /// SOR relaxation parameter (1 = Gauss-Seidel, < 2 for convergence). 1.85 gives the fewest
    /// spreading-order iterations summed over the field-benches of maze, fence and random
    /// (3 seeds each) among 1.5, 1.8, 1.82, 1.85, 1.87 and 1.9 (see README).
    double omega = 1.85;
    /// Relative stopping tolerance per cell update.
    double relative_tolerance = 1e-6;
    /// Values below this are treated as zero (disconnected from every frontier).
    double zero_floor = 1e-300;
    int max_iterations = 20000;
    MultigridParams multigrid;  ///< for solve_multigrid
    /// solve_multigrid falls back to SOR alone when more than this fraction of the domain is
    /// positive but below HarmonicField::kMultigridReach of the largest value (before the solve).
    double multigrid_skip_fraction = 0.2;
};

enum class FieldCellKind : std::uint8_t { Outside = 0, Fixed = 1, Solved = 2 };

/// The preconditions of a boundary (HarmonicField::set_boundary, DirectField::solve): one kind
/// and one fixed value per cell of g (`kinds` kinds, `values` values), and no Solved cell on the grid border (the 5-point stencil
/// reads all four neighbours without bounds checks). PreconditionError otherwise.
void require_valid_boundary(const GridGeometry& g, const FieldCellKind* kind, std::size_t kinds, std::size_t values);

struct FieldSolveStats {
    int iterations = 0;          ///< sweeps until no cell changed by more than the tolerance
    long long cell_updates = 0;  ///< cell updates summed over the sweeps
    int seeds = 0;               ///< cells whose boundary condition or domain changed
    bool converged = false;
    int multigrid_iterations = 0;  ///< conjugate-gradient iterations of solve_multigrid (0 otherwise)
};

class HarmonicField {
public:
    HarmonicField() = default;
    explicit HarmonicField(const GridGeometry& g, FieldParams params = {});

    /// Sets the domain and boundary conditions: kind per cell and the fixed psi of Fixed cells.
    /// Records the cells whose kind or fixed value changed since the previous call. Cells new to
    /// the domain start from the mean of their already-valued 4-neighbours (0 if none).
    /// Kinds and values: a std::vector or a ZeroedArray of one per grid cell (sizes checked).
    template <class Kinds, class Values>
    void set_boundary(const Kinds& kind, const Values& fixed_psi) {
        require_valid_boundary(g_, kind.data(), kind.size(), fixed_psi.size());
        set_boundary_cells(kind.data(), fixed_psi.data());
    }
    /// Solves from the current field (warm start) with the given order, at the relative
    /// tolerance of the parameters or the one given.
    FieldSolveStats solve(UpdateOrder order);
    FieldSolveStats solve(UpdateOrder order, double relative_tolerance);
    /// The same fixed point under the same stopping rule, reached faster after a change: a
    /// multigrid-preconditioned CG correction over the whole domain (multigrid_correction.hpp),
    /// then SOR in the given order from the cells the correction changed. Where the corrected
    /// value is below kMultigridFloor of the largest value (round-off of an absolute solver) the
    /// cell keeps its warm start. When more than params().multigrid_skip_fraction of the domain
    /// is positive but below kMultigridReach of the largest value, multigrid cannot help and SOR
    /// runs alone.
    FieldSolveStats solve_multigrid(UpdateOrder order);
    /// Whether multigrid can resolve the field from the current warm start: at most
    /// params().multigrid_skip_fraction of the domain positive but below kMultigridReach of the
    /// largest value (solve_multigrid runs SOR alone otherwise).
    bool multigrid_resolves() const;
    /// Takes psi (solved elsewhere, e.g. by DirectField) as the field of the domain cells, the
    /// warm start of the next solve; values below zero_floor become 0.
    void assign_solution(const std::vector<double>& psi);
    /// Whether domain cell i is connected through the domain to a positive boundary value (as
    /// of the last set_boundary): where it is, the exact field is positive.
    bool connected_to_positive(int i) const { return !reached_.empty() && reached_[i] != 0; }
    static constexpr double kMultigridFloor = 1e-13;
    static constexpr double kMultigridReach = 1e-12;
    /// Marks every domain cell as changed, so that the next solve revisits them all (to refine
    /// a solved field at a tighter tolerance).
    void mark_all_changed();

    const GridGeometry& geometry() const { return g_; }
    const FieldParams& params() const { return params_; }
    double psi(int i) const { return psi_[i]; }
    /// phi = -psi, the paper's potential.
    double phi(int i) const { return -psi_[i]; }
    FieldCellKind kind(int i) const { return kind_[i]; }
    const std::vector<double>& values() const { return psi_; }

private:
    void set_boundary_cells(const FieldCellKind* kind, const double* fixed_psi);
    void build_order(UpdateOrder order);  // fills sweep_

    GridGeometry g_;
    FieldParams params_;
    std::vector<FieldCellKind> kind_;
    std::vector<double> psi_;
    std::vector<int> seeds_;
    std::vector<int> new_cells_, queue_;  // scratch of set_boundary
    std::vector<std::uint8_t> reached_;
    // Scratch kept between solves (allocation is not free on a small VM).
    std::vector<int> sweep_;
    std::vector<std::uint8_t> dirty_;
    std::vector<int> position_;           // of each cell in sweep_, -1 if not in it
    std::vector<std::uint8_t> dirty_at_;  // per position in sweep_ (sparse sweeps)
    MultigridCorrection multigrid_;
    std::vector<std::uint8_t> solved_mask_;
    std::vector<double> warm_;
};

}  // namespace coex
