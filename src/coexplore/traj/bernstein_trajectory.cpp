#include "coexplore/traj/bernstein_trajectory.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include "coexplore/traj/axis_reach.hpp"
#include "coexplore/traj/qp_solver.hpp"
#include "coexplore/traj/time_allocation.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;
}

}  // namespace

Eigen::MatrixXd bernstein_jerk_hessian(int n) {
    require(n >= 3, "bernstein_jerk_hessian: degree must be at least 3");
    // Jerk of sum c_i b_n^i (s) is n(n-1)(n-2) sum_{i <= n-3} (third difference of c)_i b_{n-3}^i(s),
    // and int_0^1 b_m^i b_m^j ds = C(m,i) C(m,j) / ((2m + 1) C(2m, i + j)).
    const int m = n - 3;
    Eigen::MatrixXd d3 = Eigen::MatrixXd::Zero(m + 1, n + 1);
    for (int i = 0; i <= m; ++i) {
        d3(i, i) = -1;
        d3(i, i + 1) = 3;
        d3(i, i + 2) = -3;
        d3(i, i + 3) = 1;
    }
    Eigen::MatrixXd gram(m + 1, m + 1);
    for (int i = 0; i <= m; ++i)
        for (int j = 0; j <= m; ++j) gram(i, j) = binomial(m, i) * binomial(m, j) / ((2 * m + 1) * binomial(2 * m, i + j));
    const double k = static_cast<double>(n) * (n - 1) * (n - 2);
    return k * k * d3.transpose() * gram * d3;
}

Eigen::VectorXd bernstein_to_monomial(const Eigen::VectorXd& c, double T) {
    const int n = static_cast<int>(c.size()) - 1;
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n + 1);
    for (int j = 0; j <= n; ++j) {
        double sum = 0.0;
        for (int i = 0; i <= j; ++i) sum += c[i] * binomial(n, i) * binomial(n - i, j - i) * ((j - i) % 2 ? -1.0 : 1.0);
        a[j] = sum / std::pow(T, j);
    }
    return a;
}

namespace {

constexpr int kTautSweeps = 50;  // bernstein_allocation_points: at most this many sweeps of the taut-string pull

// The QP of one axis for the given durations; returns the control points or an empty vector.
// share[k]: this axis's share of the speed limit on piece k (schedule_pieces).
Eigen::VectorXd solve_axis(const std::vector<Box>& boxes, const std::vector<double>& T, const std::vector<double>& share, int axis,
                           double p0, double v0, double a0, double p1, const BernsteinParams& prm, const Eigen::MatrixXd& q_unit,
                           QpStatus& status, int& iterations, QpWorkspace& workspace) {
    const int n = prm.degree, K = static_cast<int>(boxes.size()), nc = n + 1, nv = K * nc;
    std::vector<Eigen::Triplet<double>> pt, at;
    std::vector<double> lo, hi;
    for (int k = 0; k < K; ++k)
        for (int i = 0; i < nc; ++i)
            for (int j = 0; j < nc; ++j)
                if (q_unit(i, j) != 0.0) pt.emplace_back(k * nc + i, k * nc + j, q_unit(i, j) / std::pow(T[k], 5));
    int row = 0;
    auto add = [&](std::initializer_list<std::pair<int, double>> terms, double l, double u) {
        for (const auto& [col, v] : terms) at.emplace_back(row, col, v);
        lo.push_back(l);
        hi.push_back(u);
        ++row;
    };
    auto c = [&](int k, int i) { return k * nc + i; };
    const double n1 = n, n2 = static_cast<double>(n) * (n - 1);
    // Start and end states.
    add({{c(0, 0), 1.0}}, p0, p0);
    add({{c(0, 1), n1 / T[0]}, {c(0, 0), -n1 / T[0]}}, v0, v0);
    add({{c(0, 2), n2 / (T[0] * T[0])}, {c(0, 1), -2 * n2 / (T[0] * T[0])}, {c(0, 0), n2 / (T[0] * T[0])}}, a0, a0);
    const int L = K - 1;
    add({{c(L, n), 1.0}}, p1, p1);
    add({{c(L, n), n1 / T[L]}, {c(L, n - 1), -n1 / T[L]}}, 0, 0);
    add({{c(L, n), n2 / (T[L] * T[L])}, {c(L, n - 1), -2 * n2 / (T[L] * T[L])}, {c(L, n - 2), n2 / (T[L] * T[L])}}, 0, 0);
    // Continuity of position, velocity and acceleration at each joint.
    for (int k = 0; k + 1 < K; ++k) {
        const double ta = T[k], tb = T[k + 1];
        add({{c(k, n), 1.0}, {c(k + 1, 0), -1.0}}, 0, 0);
        add({{c(k, n), n1 / ta}, {c(k, n - 1), -n1 / ta}, {c(k + 1, 1), -n1 / tb}, {c(k + 1, 0), n1 / tb}}, 0, 0);
        add({{c(k, n), n2 / (ta * ta)}, {c(k, n - 1), -2 * n2 / (ta * ta)}, {c(k, n - 2), n2 / (ta * ta)},
             {c(k + 1, 2), -n2 / (tb * tb)}, {c(k + 1, 1), 2 * n2 / (tb * tb)}, {c(k + 1, 0), -n2 / (tb * tb)}},
            0, 0);
    }
    // Safety: position control points inside the box; feasibility: velocity and acceleration
    // control points within the limits (the first ones may carry the current state beyond them).
    for (int k = 0; k < K; ++k) {
        const double vmax = prm.max_speed_mps * share[k], amax = prm.max_accel_mps2 / std::sqrt(2.0);
        const double bl = axis == 0 ? boxes[k].xmin : boxes[k].ymin, bh = axis == 0 ? boxes[k].xmax : boxes[k].ymax;
        for (int i = 0; i < nc; ++i) add({{c(k, i), 1.0}}, bl, bh);
        for (int i = 0; i < n; ++i) {
            // The first two velocity control points are v0 and v0 + a0 T0 / (n - 1): fixed by the
            // start state, so a bound on them could only make the QP infeasible (a UGV at the
            // speed limit that is still accelerating by a rounding error).
            double lim = vmax;
            if (k == 0 && i == 0) lim = std::max(vmax, std::abs(v0));
            if (k == 0 && i == 1) lim = std::max(vmax, std::abs(v0 + a0 * T[0] / (n - 1)));
            add({{c(k, i + 1), n1 / T[k]}, {c(k, i), -n1 / T[k]}}, -lim, lim);
        }
        for (int i = 0; i + 1 < n; ++i) {
            const double lim = (k == 0 && i == 0) ? std::max(amax, std::abs(a0)) : amax;
            const double s = n2 / (T[k] * T[k]);
            add({{c(k, i + 2), s}, {c(k, i + 1), -2 * s}, {c(k, i), s}}, -lim, lim);
        }
    }
    QpProblem qp;
    qp.P.resize(nv, nv);
    qp.P.setFromTriplets(pt.begin(), pt.end());
    qp.q = Eigen::VectorXd::Zero(nv);
    qp.A.resize(row, nv);
    qp.A.setFromTriplets(at.begin(), at.end());
    qp.l = Eigen::Map<Eigen::VectorXd>(lo.data(), row);
    qp.u = Eigen::Map<Eigen::VectorXd>(hi.data(), row);
    QpSettings settings;
    settings.stall_iterations = prm.qp_stall_iterations;
    settings.refinement_steps = prm.qp_refinement_steps;
    const QpResult r = solve_qp(qp, settings, workspace);
    status = r.status;
    iterations += r.iterations;
    return r.status == QpStatus::Solved ? r.x : Eigen::VectorXd();
}

// Whether the start state puts a control point of the first piece outside its box, which makes
// the QP infeasible before it is built: the start constraints fix c_1 = c_0 + v0 T / n and
// c_2 = c_0 + 2 v0 T / n + a0 T^2 / (n (n - 1)) (velocity n / T (c_1 - c_0) and acceleration
// n (n - 1) / T^2 (c_2 - 2 c_1 + c_0) at t = 0), and every position control point must lie in the
// box. A margin of 1e-6 m keeps every allocation the QP's tolerance could accept.
bool start_points_leave_first_box(const Box& box, Vec2 p0, Vec2 v0, Vec2 a0, double T, int n) {
    constexpr double kMargin = 1e-6;
    auto outside = [&](double p, double lo, double hi) { return p < lo - kMargin || p > hi + kMargin; };
    const double c1 = T / n, c2v = 2 * T / n, c2a = T * T / (static_cast<double>(n) * (n - 1));
    const Vec2 q1{p0.x + v0.x * c1, p0.y + v0.y * c1};
    const Vec2 q2{p0.x + v0.x * c2v + a0.x * c2a, p0.y + v0.y * c2v + a0.y * c2a};
    for (const Vec2 q : {q1, q2})
        if (outside(q.x, box.xmin, box.xmax) || outside(q.y, box.ymin, box.ymax)) return true;
    return false;
}

// The pieces of one time allocation: a trapezoidal profile from v_start over start, the overlap
// centres and the goal gives each box its duration, and a box whose duration exceeds
// max_piece_duration_s gets several equal pieces (one degree-n piece over several seconds cannot
// hold a cruise between its ramps inside the convex-hull limits, so the QP needed stretched,
// slow allocations).
//
// Per-axis limits of each piece: the velocity control points of a piece are bounded by
// (v cos theta, v sin theta) on (x, y), a rectangle inside the disc of radius v, so the convex
// hull keeps the Euclidean speed within the limit. theta follows the direction of the box's
// allocation segment, clamped to [min, 90 deg - min] so that the cross axis keeps room for
// corrections; a fixed 45 deg (v / sqrt 2 on both axes) caps travel along an axis-aligned
// corridor at 0.71 v. Accelerations keep a / sqrt 2 per axis: turns need both axes.
struct PieceSchedule {
    std::vector<Box> boxes;
    std::vector<double> durations, share_x, share_y;
    std::vector<int> piece_box;
};

PieceSchedule schedule_pieces(const std::vector<Box>& boxes, const std::vector<Vec2>& points, const BernsteinParams& prm, double v_start) {
    const std::vector<double> T = trapezoidal_durations(points, prm.allocation_fraction * prm.max_speed_mps,
                                                        prm.allocation_fraction * prm.max_accel_mps2, prm.min_piece_duration_s, v_start);
    const double min_angle = prm.min_axis_angle_deg * std::numbers::pi / 180.0;
    PieceSchedule out;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        const double dx = std::abs(points[k + 1].x - points[k].x), dy = std::abs(points[k + 1].y - points[k].y);
        const double theta = std::clamp(dx + dy > 1e-9 ? std::atan2(dy, dx) : std::numbers::pi / 4, min_angle, std::numbers::pi / 2 - min_angle);
        const int m = prm.max_piece_duration_s > 0 ? std::max(1, static_cast<int>(std::ceil(T[k] / prm.max_piece_duration_s - 1e-9))) : 1;
        for (int j = 0; j < m; ++j) {
            out.boxes.push_back(boxes[k]);
            out.durations.push_back(T[k] / m);
            out.share_x.push_back(std::cos(theta));
            out.share_y.push_back(std::sin(theta));
            out.piece_box.push_back(static_cast<int>(k));
        }
    }
    return out;
}

// One axis of the QP that solve_axis builds for durations T, as the chain whose relaxation
// axis_chain_infeasible decides (the same limits: the axis's share of the speed, a / sqrt 2).
AxisChain axis_chain(const PieceSchedule& schedule, const std::vector<double>& T, int axis, double p0, double v0, double a0, double p1,
                     const BernsteinParams& prm) {
    AxisChain chain;
    chain.degree = prm.degree;
    chain.duration_s = T;
    const std::vector<double>& share = axis == 0 ? schedule.share_x : schedule.share_y;
    for (std::size_t k = 0; k < schedule.boxes.size(); ++k) {
        const Box& b = schedule.boxes[k];
        chain.box_lo.push_back(axis == 0 ? b.xmin : b.ymin);
        chain.box_hi.push_back(axis == 0 ? b.xmax : b.ymax);
        chain.max_speed_mps.push_back(prm.max_speed_mps * share[k]);
    }
    chain.max_accel_mps2 = prm.max_accel_mps2 / std::sqrt(2.0);
    chain.p0 = p0;
    chain.v0 = v0;
    chain.a0 = a0;
    chain.p1 = p1;
    return chain;
}

}  // namespace

namespace {
// The point p of box o that minimises |p - a| + |p - b|. Where the segment ab crosses o, every
// point of the crossing is a minimiser; the middle one is taken, so that a point lying on its
// neighbour (overlap centres often coincide) moves off it and the next sweep can straighten
// the neighbour as well. Otherwise the minimiser is on o's boundary: on each edge's line the
// sum is smallest where the segment from a to b (b mirrored when on a's side) crosses it,
// and being convex along the line, the edge's own minimiser is that point clamped to the edge.
Vec2 shortest_via_box(Vec2 a, Vec2 b, const Box& o) {
    double t0 = 0.0, t1 = 1.0;  // Liang-Barsky clip of a + t (b - a) to o
    bool crosses = true;
    for (int axis = 0; axis < 2 && crosses; ++axis) {
        const double p0 = axis == 0 ? a.x : a.y, d = axis == 0 ? b.x - a.x : b.y - a.y;
        const double lo = axis == 0 ? o.xmin : o.ymin, hi = axis == 0 ? o.xmax : o.ymax;
        if (std::abs(d) < 1e-12) {
            crosses = p0 >= lo && p0 <= hi;
            continue;
        }
        const double enter = std::min((lo - p0) / d, (hi - p0) / d), leave = std::max((lo - p0) / d, (hi - p0) / d);
        t0 = std::max(t0, enter);
        t1 = std::min(t1, leave);
        crosses = t0 <= t1;
    }
    auto clamp_to = [&o](Vec2 p) { return Vec2{std::clamp(p.x, o.xmin, o.xmax), std::clamp(p.y, o.ymin, o.ymax)}; };
    if (crosses) {
        const double t = (t0 + t1) / 2;
        return clamp_to({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
    auto cost = [&](Vec2 p) { return std::hypot(p.x - a.x, p.y - a.y) + std::hypot(p.x - b.x, p.y - b.y); };
    Vec2 best = clamp_to(a);
    double best_cost = cost(best);
    for (int axis = 0; axis < 2; ++axis)
        for (const double c : axis == 0 ? std::array{o.xmin, o.xmax} : std::array{o.ymin, o.ymax}) {
            // u: the coordinate across the edge's line, w: along it.
            const double ua = axis == 0 ? a.x : a.y, wa = axis == 0 ? a.y : a.x;
            double ub = axis == 0 ? b.x : b.y;
            const double wb = axis == 0 ? b.y : b.x;
            if ((ua - c) * (ub - c) > 0) ub = 2 * c - ub;
            const double w = std::abs(ub - ua) > 1e-12 ? wa + (c - ua) / (ub - ua) * (wb - wa) : (wa + wb) / 2;
            const Vec2 p = clamp_to(axis == 0 ? Vec2{c, w} : Vec2{w, c});
            const double pc = cost(p);
            if (pc < best_cost) {
                best = p;
                best_cost = pc;
            }
        }
    return best;
}
}  // namespace

// The shortest polyline from start through the boxes' successive overlaps to goal, by exact
// minimisation over one point at a time (shortest_via_box) until no point moves. The overlap
// centres alone zig-zag: over explorations the polyline through them was a median 1.3 times the
// length of the UGV's path (p90 1.8). A projection of each point on the segment between its
// neighbours, clamped to its overlap, stalled wherever two points coincided, and left the
// polyline a median 1.14 (outdoor) to 1.22 (maze) times the path (p90 1.45), the allocation that
// long and the UGV that much slower than allocated.
std::vector<Vec2> bernstein_allocation_points(const std::vector<Box>& boxes, Vec2 start, Vec2 goal) {
    std::vector<Box> overlaps;
    std::vector<Vec2> points{start};
    for (std::size_t k = 1; k < boxes.size(); ++k) {
        overlaps.push_back(boxes[k - 1].intersection(boxes[k]));
        points.push_back(overlaps.back().center());
    }
    points.push_back(goal);
    for (int sweep = 0; sweep < kTautSweeps; ++sweep) {
        double moved = 0.0;
        for (std::size_t k = 1; k + 1 < points.size(); ++k) {
            const Vec2 p = shortest_via_box(points[k - 1], points[k + 1], overlaps[k - 1]);
            moved = std::max(moved, std::hypot(p.x - points[k].x, p.y - points[k].y));
            points[k] = p;
        }
        if (moved < 1e-6) break;
    }
    return points;
}

BernsteinResult plan_bernstein_trajectory(const std::vector<Box>& boxes, Vec2 start, Vec2 start_vel, Vec2 start_acc, Vec2 goal,
                                          const BernsteinParams& prm, BernsteinWarmStart* warm_start, WorkerThread* worker) {
    const auto t0 = std::chrono::steady_clock::now();
    BernsteinResult out;
    require(prm.degree >= 5, "plan_bernstein_trajectory: degree must be at least 5 (position, velocity, acceleration at both ends)");
    require(prm.qp_stall_iterations >= 0, "plan_bernstein_trajectory: qp_stall_iterations must not be negative");
    require(prm.qp_refinement_steps >= 0, "plan_bernstein_trajectory: qp_refinement_steps must not be negative");
    require(prm.max_speed_mps > 0 && prm.max_accel_mps2 > 0, "plan_bernstein_trajectory: limits must be positive");
    if (boxes.empty()) {
        out.status = BernsteinStatus::EmptyCorridor;
        out.failure = "empty corridor";
        return out;
    }
    if (!boxes.front().contains(start) || !boxes.back().contains(goal)) {
        out.status = BernsteinStatus::EndsOutsideCorridor;
        out.failure = "start must lie in the first box and goal in the last";
        return out;
    }
    for (std::size_t k = 1; k < boxes.size(); ++k)
        if (!boxes[k - 1].connects(boxes[k])) {
            out.status = BernsteinStatus::BoxesDisjoint;
            out.failure = "boxes " + std::to_string(k - 1) + " and " + std::to_string(k) + " neither overlap nor share a face";
            return out;
        }
    const std::vector<Vec2> points = bernstein_allocation_points(boxes, start, goal);
    // The profile starts at the current speed along the first segment: a vehicle that replans on
    // the move keeps its speed instead of being allocated a ramp from rest. Where no stretch of
    // that allocation is feasible, the allocation from rest is tried as well.
    const double start_speed = speed_along_first_segment(points, start_vel);
    const Eigen::MatrixXd q_unit = bernstein_jerk_hessian(prm.degree);
    QpStatus last = QpStatus::NumericalError;
    // Every QP of this corridor has the same pattern: one workspace on one thread, one per axis
    // on two (the solutions do not depend on it).
    QpWorkspace workspaces[2];
    std::vector<double> start_speeds{start_speed};
    if (start_speed > 0) start_speeds.push_back(0.0);
    for (const double v_start : start_speeds) {
        if (out.ok) break;
        const PieceSchedule schedule = schedule_pieces(boxes, points, prm, v_start);
        // Retries: at each stretch level (all durations x time_stretch^j) the first piece is also
        // tried at 1/2 and 1/4 of its duration: with the start velocity fixed, the first control
        // points move by v0 T_0 / n, so a start velocity towards a near wall needs a short first piece.
        // Once a level j > 0 is feasible, stretch_refinements bisection steps (geometric, with the
        // first-piece factor that worked) look for a shorter feasible stretch between levels j - 1
        // and j: a 1.5 ladder alone left trajectories up to 1.5 times slower than they could be.
        double attempt_level = 0.0;
        int first_axis = 0;
        auto attempt = [&](double stretch, double first) {
            ++out.attempts;
            std::vector<double> T = schedule.durations;
            for (std::size_t k = 0; k < T.size(); ++k) T[k] *= stretch * (k == 0 ? first : 1.0);
            if (start_points_leave_first_box(schedule.boxes.front(), start, start_vel, start_acc, T.front(), prm.degree)) {
                last = QpStatus::PrimalInfeasible;  // as the QP would find, after 10 or more iterations
                ++out.retries;
                ++out.skipped;
                return false;
            }
            // Most allocations that fail are infeasible on one axis for want of acceleration
            // (an end at rest or a turn out of reach in the time given); the relaxation of
            // axis_reach.hpp proves it for almost all of them in a fraction of one QP's time
            // (95-99 % of the failing QPs of the recorded calls, never a solvable one).
            if (prm.refute_by_relaxation)
                for (const int axis : {first_axis, 1 - first_axis}) {
                    const AxisChain chain = axis == 0 ? axis_chain(schedule, T, 0, start.x, start_vel.x, start_acc.x, goal.x, prm)
                                                      : axis_chain(schedule, T, 1, start.y, start_vel.y, start_acc.y, goal.y, prm);
                    if (axis_chain_infeasible(chain)) {
                        last = QpStatus::PrimalInfeasible;
                        first_axis = axis;
                        ++out.retries;
                        ++out.skipped;
                        return false;
                    }
                }
            // The axes' QPs are independent, and an allocation needs both: the axis that failed
            // last in this call goes first, so that a failure costs one QP where it can (the
            // binding axis mostly stays the same along the ladder; the solutions do not depend
            // on the order).
            // With a worker both are solved at once (the second one there), and the outcome is
            // then read in the same order.
            Eigen::VectorXd c[2];
            QpStatus status[2] = {QpStatus::NumericalError, QpStatus::NumericalError};
            int iterations[2] = {0, 0};
            const auto solve = [&](int axis) {
                QpWorkspace& workspace = workspaces[worker ? axis : 0];
                c[axis] = axis == 0 ? solve_axis(schedule.boxes, T, schedule.share_x, 0, start.x, start_vel.x, start_acc.x, goal.x, prm, q_unit,
                                                 status[0], iterations[0], workspace)
                                    : solve_axis(schedule.boxes, T, schedule.share_y, 1, start.y, start_vel.y, start_acc.y, goal.y, prm, q_unit,
                                                 status[1], iterations[1], workspace);
            };
            if (worker) run_both(worker, [&] { solve(1 - first_axis); }, [&] { solve(first_axis); });
            for (const int axis : {first_axis, 1 - first_axis}) {
                if (!worker) solve(axis);
                out.qp_iterations += iterations[axis];
                last = status[axis];
                if (!c[axis].size()) {
                    first_axis = axis;
                    ++out.retries;
                    return false;
                }
            }
            const Eigen::VectorXd& cx = c[0];
            const Eigen::VectorXd& cy = c[1];
            const int nc = prm.degree + 1;
            std::vector<PolynomialPiece> pieces;
            out.control_points.clear();
            for (std::size_t k = 0; k < schedule.boxes.size(); ++k) {
                const Eigen::VectorXd px = cx.segment(static_cast<Eigen::Index>(k) * nc, nc), py = cy.segment(static_cast<Eigen::Index>(k) * nc, nc);
                pieces.push_back({T[k], bernstein_to_monomial(px, T[k]), bernstein_to_monomial(py, T[k])});
                std::vector<Vec2> cps;
                for (int i = 0; i < nc; ++i) cps.push_back({px[i], py[i]});
                out.control_points.push_back(cps);
            }
            out.trajectory = PiecewisePolynomial(std::move(pieces));
            out.piece_box = schedule.piece_box;
            out.ok = true;
            out.status = BernsteinStatus::Ok;
            out.stretch_level = attempt_level;
            return true;
        };
        // stretch_refinements bisection steps between `infeasible` and `feasible` (levels); a
        // failure leaves out as it was.
        auto bisect = [&](double infeasible, double feasible, double first) {
            for (int r = 0; r < prm.stretch_refinements; ++r) {
                const double mid = (infeasible + feasible) / 2;
                attempt_level = mid;
                (attempt(std::pow(prm.time_stretch, mid), first) ? feasible : infeasible) = mid;
            }
        };
        // One level of the ladder (stretch = time_stretch^level), each first-piece factor in turn;
        // once one is feasible, bisection towards `below` (taken as infeasible).
        auto try_level = [&](double level, double below, std::initializer_list<double> firsts = {1.0, 0.5, 0.25}) {
            for (double first : firsts) {
                attempt_level = level;
                if (!attempt(std::pow(prm.time_stretch, level), first)) continue;
                if (level > 0) bisect(below, level, first);
                return;
            }
        };
        // The ladder starts at the vehicle's last feasible level L (BernsteinWarmStart), bisecting
        // down to max(L - 1, 0); then goes up by whole levels, and only then tries the levels
        // below. Without a warm start: 0, 1, 2, ... (bisecting down to the level below).
        // At L with the whole first piece, the bisection goes first and L itself is solved only
        // when no level below it is feasible: L is feasible in most plans (the recorded calls of
        // tests/data/ugv_calls), and where the bisection finds a lower level, solving L first
        // was two QPs for a trajectory thrown away. The levels tried and the result are
        // those of L first then bisection wherever L is feasible.
        const bool warm = warm_start && warm_start->valid && v_start == start_speeds.front();
        const double first_level = warm ? std::clamp(warm_start->stretch_level, 0.0, static_cast<double>(prm.max_retries)) : 0.0;
        if (warm && first_level > 0) {
            bisect(std::max(first_level - 1.0, 0.0), first_level, 1.0);
            if (!out.ok) {
                attempt_level = first_level;
                attempt(std::pow(prm.time_stretch, first_level), 1.0);
            }
            if (!out.ok) try_level(first_level, std::max(first_level - 1.0, 0.0), {0.5, 0.25});
        }
        for (double level = first_level + (warm && first_level > 0 ? 1.0 : 0.0); level <= prm.max_retries + 1e-9 && !out.ok; level += 1.0)
            try_level(level, std::max(level - 1.0, level == first_level ? 0.0 : level - 1.0));
        for (int level = 0; level < first_level - 1e-9 && !out.ok; ++level) try_level(level, level - 1.0);
    }
    if (warm_start && out.ok) {
        warm_start->valid = true;
        warm_start->stretch_level = out.stretch_level;
    }
    out.qp_status = last;
    if (!out.ok)
        out.failure = std::string("QP ") + to_string(last) + " for every time allocation tried (" + std::to_string(out.retries) + ")";
    out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace coex
