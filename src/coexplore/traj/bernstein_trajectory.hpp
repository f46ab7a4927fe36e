#pragma once
// The ground vehicle's trajectory (paper Sec. 3.3, after Gao et al., "Online safe trajectory
// generation for quadrotors using fast marching method and Bernstein basis polynomial", ICRA
// 2018): Bernstein polynomial pieces of degree n, one per corridor box (or several of at most
// max_piece_duration_s each, all in that box),
// p_k(t) = sum_i c_{k,i} b_n^i(t / T_k), b_n^i(s) = C(n, i) s^i (1 - s)^{n - i},
// minimising the integral of squared jerk subject to: start position, velocity, acceleration =
// the current state; end position = the goal, end velocity and acceleration 0; continuity of
// position, velocity and acceleration at the joints; every position control point inside its box
// (safety) and every velocity / acceleration control point within the limits (feasibility), both
// by the convex-hull property. Axis-aligned boxes decouple x and y: one QP per axis, so the
// Euclidean limits become per-axis ones: a / sqrt 2 for accelerations, and for velocities a
// split (v cos theta, v sin theta) that follows the direction of travel in the box.
// With the start state fixed, the first control points are start + v0 T_0 / n (and a0 = 0 puts
// the third at start + 2 v0 T_0 / n), so a start velocity towards a near wall of the first box
// needs a short first piece: the retries also shorten it.
#include <string>
#include <vector>

#include "coexplore/traj/piecewise_polynomial.hpp"
#include "coexplore/traj/qp_solver.hpp"
#include "coexplore/ugv/corridor.hpp"
#include "coexplore/util/worker_thread.hpp"

namespace coex {

struct BernsteinParams {
    int degree = 6;
    double max_speed_mps = 1.0;   ///< Euclidean limit; control points are bounded per axis by a share of it
    double max_accel_mps2 = 1.0;  ///< same
    double allocation_fraction = 0.9;  ///< trapezoidal profile at this fraction of the limits
    double time_stretch = 1.5;    ///< factor applied to all durations when the QP is infeasible
    int max_retries = 6;          ///< stretch levels; each also tries the first piece at 1/2 and 1/4
    /// Bisection steps between the last infeasible and the first feasible stretch level (in
    /// levels, geometric): 2 lands within time_stretch^(1/4) of the shortest feasible stretch.
    int stretch_refinements = 2;
    double min_piece_duration_s = 0.3;  ///< floor of the allocated durations
    /// Per-axis limits follow each piece's direction, at least this angle from an axis
    /// (plan_bernstein_trajectory); 45 gives the fixed v / sqrt 2 on both axes.
    double min_axis_angle_deg = 30.0;
    /// > 0: longer pieces are split into pieces of at most this duration in the same box (a
    /// larger QP, but cruising between the ramps fits the hull limits); 0: one piece per box.
    double max_piece_duration_s = 1.0;
    /// QpSettings::stall_iterations of the QPs: most allocations that fail are infeasible (an
    /// end at rest or a turn out of reach in the time given) and the stall test ends them after
    /// about 10 interior-point iterations instead of 30 to 80 (same trajectories; 0: off).
    int qp_stall_iterations = 5;
    /// QpSettings::refinement_steps of the QPs (iterative refinement rounds per KKT solve).
    /// Range >= 0; 2 by default: the corridor QPs' directions need no more (the same plans on
    /// the recorded calls of tests/data/ugv_calls as with 10), at half the time per iteration.
    int qp_refinement_steps = 2;
    /// Refuse an allocation before its QPs when an axis's relaxation has no solution
    /// (axis_reach.hpp): the same trajectories with about one QP per plan instead of three.
    /// A switch for the tests, which compare it with solving every QP.
    bool refute_by_relaxation = true;
};

/// What one plan tells the next of the same vehicle: the stretch level (in steps of
/// time_stretch) of its last feasible allocation. The next plan starts its ladder at the level
/// below or at it (floor), not at 0: on the maze the unstretched allocation was feasible in 0 of
/// 493 plans, and each failed level costs three attempts. Levels below the start are tried too
/// when none above it is feasible.
struct BernsteinWarmStart {
    bool valid = false;
    double stretch_level = 0.0;
};
#define COEX_HAS_BERNSTEIN_WARM_START 1

/// Why plan_bernstein_trajectory gave no trajectory (BernsteinResult::status).
enum class BernsteinStatus {
    Ok,
    EmptyCorridor,
    EndsOutsideCorridor,  ///< the start is not in the first box or the goal not in the last
    BoxesDisjoint,        ///< two consecutive boxes neither overlap nor share a face
    QpFailed,             ///< no time allocation tried gave a solution (BernsteinResult::qp_status says how the last failed)
};

struct BernsteinResult {
    bool ok = false;
    BernsteinStatus status = BernsteinStatus::QpFailed;
    QpStatus qp_status = QpStatus::Solved;  ///< of the last QP solved
    std::string failure;  ///< the same in words, with the details (which boxes, how many attempts)
    PiecewisePolynomial trajectory;
    std::vector<std::vector<Vec2>> control_points;  ///< per piece
    std::vector<int> piece_box;  ///< per piece, the index of its corridor box
    int retries = 0;  ///< QP attempts that failed (before the one that succeeded, and in its refinement)
    int attempts = 0;  ///< allocations tried (each one or two QPs)
    /// Of the failed attempts, those refused before a QP: the start state puts a control point
    /// outside the first box, or an axis's relaxation has no solution (axis_reach.hpp).
    int skipped = 0;
    double stretch_level = 0.0;  ///< of the trajectory returned, in steps of time_stretch
    /// Interior-point iterations over the QPs the attempts needed (both axes, every attempt; the
    /// second axis's QP after a failed first one is not counted, also when a worker solved it
    /// alongside: the same count on one thread and two).
    int qp_iterations = 0;
    double solve_ms = 0.0;
};

/// The polyline the time allocation follows: start, one point in each overlap of consecutive
/// boxes (where the joints of the trajectory lie), goal, pulled taut as the vehicle will drive it.
std::vector<Vec2> bernstein_allocation_points(const std::vector<Box>& boxes, Vec2 start, Vec2 goal);

/// The boxes must form a chain in which consecutive boxes overlap or share a face, start in the
/// first box, goal in the last.
/// warm_start: when given, the ladder starts from its level and the level of the result is
/// written back (a vehicle keeps one across its plans).
/// worker: when given, the two axes' QPs of each attempt are solved at once, one there (the
/// same result, bit for bit; WorkerThread: the worker runs nothing else meanwhile).
#define COEX_HAS_TRAJECTORY_WORKER 1
BernsteinResult plan_bernstein_trajectory(const std::vector<Box>& boxes, Vec2 start, Vec2 start_vel, Vec2 start_acc,
                                          Vec2 goal, const BernsteinParams& params = {}, BernsteinWarmStart* warm_start = nullptr,
                                          WorkerThread* worker = nullptr);

/// Jerk-cost Hessian of one Bernstein piece of degree n on [0, 1] (scale by 1 / T^5).
Eigen::MatrixXd bernstein_jerk_hessian(int degree);

/// Monomial coefficients (in local time on [0, T]) of the Bernstein polynomial with these
/// control points.
Eigen::VectorXd bernstein_to_monomial(const Eigen::VectorXd& control_points, double duration_s);

}  // namespace coex
