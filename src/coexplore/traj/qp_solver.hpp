#pragma once
// Convex quadratic programme: minimise 0.5 x'Px + q'x subject to l <= Ax <= u (rows with
// l = u are equalities, infinite bounds are absent), P symmetric positive semi-definite.
//
// Solved by a primal-dual interior-point method with Mehrotra's predictor-corrector (Nocedal &
// Wright, Numerical Optimization, Sec. 16.6; Vandenberghe, "The CVXOPT linear and quadratic cone
// program solvers", 2010), on the sparse regularised KKT system
//   [P + G'WG + dI   E' ] [dx]   [..]
//   [E              -dI ] [dy] = [..]
// factorised by Eigen's SimplicialLDLT (quasi-definite, so LDL' exists for any pivot order),
// with iterative refinement against the unregularised system. Singular P (minimum-jerk
// Hessians) and rank-deficient equalities are handled by the regularisation.
//
// Why not a packaged solver: Debian ships no OSQP, qpOASES or proxsuite; an interior-point
// method reaches the 1e-6 relative accuracy the Maros-Meszaros validation asks for, which ADMM
// only reaches with polishing. Infeasibility is detected by Farkas certificates checked on the
// iterates; an answer is "solved" only after its residuals are verified.
#include <Eigen/Sparse>

#include <limits>
#include <memory>
#include <string>

namespace coex {

struct QpProblem {
    Eigen::SparseMatrix<double> P;  ///< n x n, both triangles
    Eigen::VectorXd q;
    Eigen::SparseMatrix<double> A;  ///< m x n
    Eigen::VectorXd l, u;           ///< +-infinity (or |bound| >= 1e20) where absent
    double r = 0.0;                 ///< constant added to the objective
};

enum class QpStatus { Solved, PrimalInfeasible, DualInfeasible, IterationLimit, NumericalError, Stalled };

const char* to_string(QpStatus s);

struct QpSettings {
    double tolerance = 1e-9;   ///< relative residual and gap tolerance
    int max_iterations = 100;
    double regularisation = 1e-9;
    /// > 0: give up (Stalled) once the equality residual, still above 1e3 x tolerance,
    /// has not fallen by 10 % for this many iterations: an infeasible problem whose iterates
    /// approach its nearest point (no Farkas certificate shows before the KKT matrix breaks down,
    /// tens of iterations later). 0: off; some feasible problems plateau this long (Maros-Meszaros).
    int stall_iterations = 0;
    /// Iterative-refinement rounds per KKT solve against the unregularised system, at most
    /// (each stops earlier once the residual is at round-off). Range >= 0; 10 by default.
    int refinement_steps = 10;
};

struct QpResult {
    QpStatus status = QpStatus::NumericalError;
    Eigen::VectorXd x;      ///< primal solution
    Eigen::VectorXd y;      ///< multipliers of A x (positive for upper, negative for lower bounds)
    double objective = std::numeric_limits<double>::quiet_NaN();
    double primal_residual = 0.0;  ///< max violation of l <= Ax <= u
    double dual_residual = 0.0;    ///< ||Px + q + A'y||_inf
    int iterations = 0;
};

QpResult solve_qp(const QpProblem& problem, const QpSettings& settings = {});

/// What solve_qp keeps between problems with the same sparsity pattern (P, A and which rows are
/// equalities or inequalities; the values may differ): the KKT pattern, its AMD order and the
/// symbolic factorisation. The corridor QPs of one trajectory (every time allocation, both axes)
/// share one. The results are those of solve_qp without a workspace, bit for bit.
class QpWorkspace {
public:
    QpWorkspace();
    ~QpWorkspace();
    QpWorkspace(QpWorkspace&&) noexcept;
    QpWorkspace& operator=(QpWorkspace&&) noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    friend QpResult solve_qp(const QpProblem&, const QpSettings&, QpWorkspace&);
};

QpResult solve_qp(const QpProblem& problem, const QpSettings& settings, QpWorkspace& workspace);

}  // namespace coex
