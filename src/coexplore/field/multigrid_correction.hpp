#pragma once
// Multigrid-preconditioned conjugate gradient (MGPCG) for the correction of a warm-started
// harmonic field: it solves A e = r, with r = b - A psi the residual of the 5-point Laplace
// system over the solved cells (Dirichlet cells fixed), and adds e to psi.
//
// SOR (Eq. SOR) removes the low-frequency error of a moved Dirichlet point (the UGV cell) only in
// O(domain width) sweeps; a multigrid V-cycle removes it in a few. Geometric, vertex-centred
// multigrid: the coarse point (X, Y) is the fine cell (2X, 2Y) and is a coarse unknown when that
// cell is one (Dirichlet cells stay Dirichlet, with a zero correction); bilinear prolongation P,
// restriction P^T (4 times full weighting) and the same unscaled 5-point operator on every level,
// which makes the coarse equation consistent (Trottenberg, Oosterlee, Schuller, "Multigrid",
// 2001, Ch. 2). Red-black Gauss-Seidel smoothing, red-black before the coarse correction and
// black-red after, so the V-cycle is a symmetric positive definite preconditioner and CG applies
// (the MGPCG of McAdams, Sifakis, Teran, SCA 2010, on irregular domains). The coarsest level is
// solved exactly (dense Cholesky).
//
// Multigrid converges in the absolute sense: it cannot resolve values far below the largest one
// (machine precision is relative to max psi). The caller keeps its own value wherever the
// corrected value is tiny and finishes with SOR under the relative stopping rule.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "coexplore/map/grid.hpp"

namespace coex {

struct MultigridParams {
    /// Stop when max |r| <= residual_tolerance * max |psi| over the solved cells.
    double residual_tolerance = 1e-10;
    int max_iterations = 60;
    double smoother_omega = 1.15;  ///< over-relaxation of the red-black smoother
    int smoothing_sweeps = 2;      ///< red-black sweeps before and after each coarse correction
    int coarsest_size = 40;        ///< unknowns at which the hierarchy stops and solves directly
};

struct MultigridStats {
    int iterations = 0;  ///< conjugate-gradient iterations (one V-cycle each)
    int levels = 0;
    double final_residual = 0.0;  ///< max |r| at the end, relative to max |psi|
    bool converged = false;
};

class MultigridCorrection {
public:
    explicit MultigridCorrection(MultigridParams params = {});

    /// Corrects psi in place over the cells with solved[i] != 0 (the others are Dirichlet with
    /// their current values). Solved cells must not lie on the grid border.
    MultigridStats correct(const GridGeometry& g, const std::vector<std::uint8_t>& solved, std::vector<double>& psi);

private:
    // One level on a box with a one-cell inactive margin, stored row by row; the operator is
    // (A x)_i = 4 x_i - sum of the 4 neighbours on active cells, with x = 0 held on inactive ones.
    // The V-cycle runs in single precision (a preconditioner needs no more; it halves the memory
    // traffic, which bounds its speed); the conjugate-gradient iteration is in double.
    struct Level {
        int w = 0, h = 0;
        int active_count = 0;
        std::vector<float> colour;  // 0 inactive, 1 red (x + y even), 2 black
        std::vector<float> x, x_next, b, r;
    };

    void build_hierarchy(const GridGeometry& g, const std::vector<std::uint8_t>& solved);
    void smooth(std::size_t k, bool red_first);
    void v_cycle(std::size_t k);

    MultigridParams params_;
    std::vector<Level> levels_;
    std::size_t level_count_ = 0;
    // Empty until the first hierarchy is built: a default-constructed Eigen 3.4 LLT leaves its
    // info flag uninitialised, and copying one (the planner copies its field) reads it.
    std::optional<Eigen::LLT<Eigen::MatrixXd>> coarsest_;
    std::vector<int> coarsest_cells_;  // rows of the coarsest dense matrix
    int box_x0_ = 0, box_y0_ = 0;
    std::vector<double> mask_;           // level 0: 1 on active cells
    std::vector<double> r_, p_, q_, e_;  // conjugate-gradient vectors on level 0
    std::vector<float> row_;             // prolongation buffer
};

}  // namespace coex
