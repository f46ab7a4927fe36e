#include "coexplore/traj/bernstein_trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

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

constexpr int kTautSweeps = 8;  // bernstein_allocation_points: sweeps of the taut-string pull

// The QP of one axis for the given durations; returns the control points or an empty vector.
// share[k]: this axis's share of the speed limit on piece k (schedule_pieces).
Eigen::VectorXd solve_axis(const std::vector<Box>& boxes, const std::vector<double>& T, const std::vector<double>& share, int axis,
                           double p0, double v0, double a0, double p1, const BernsteinParams& prm, const Eigen::MatrixXd& q_unit,
                           QpStatus& status, int& iterations) {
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
    const QpResult r = solve_qp(qp, settings);
    status = r.status;
    iterations += r.iterations;
    return r.status == QpStatus::Solved ? r.x : Eigen::VectorXd();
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

}  // namespace

// From the overlap centres, each point is moved to the point of its overlap nearest the segment
// between its neighbours (its projection on that segment, clamped to the overlap), a few sweeps
// over the points, which pulls the polyline taut. The overlap centres alone zig-zag: over
// explorations the polyline through them was a median 1.3 times the length of the UGV's path
// (p90 1.8), and the allocation that long.
std::vector<Vec2> bernstein_allocation_points(const std::vector<Box>& boxes, Vec2 start, Vec2 goal) {
    std::vector<Box> overlaps;
    std::vector<Vec2> points{start};
    for (std::size_t k = 1; k < boxes.size(); ++k) {
        overlaps.push_back(boxes[k - 1].intersection(boxes[k]));
        points.push_back(overlaps.back().center());
    }
    points.push_back(goal);
    for (int sweep = 0; sweep < kTautSweeps; ++sweep)
        for (std::size_t k = 1; k + 1 < points.size(); ++k) {
            const Vec2 a = points[k - 1], b = points[k + 1], p = points[k];
            const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
            const double t = len2 > 1e-18 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
            const Box& o = overlaps[k - 1];
            points[k] = {std::clamp(a.x + t * dx, o.xmin, o.xmax), std::clamp(a.y + t * dy, o.ymin, o.ymax)};
        }
    return points;
}

BernsteinResult plan_bernstein_trajectory(const std::vector<Box>& boxes, Vec2 start, Vec2 start_vel, Vec2 start_acc, Vec2 goal,
                                          const BernsteinParams& prm) {
    const auto t0 = std::chrono::steady_clock::now();
    BernsteinResult out;
    require(prm.degree >= 5, "plan_bernstein_trajectory: degree must be at least 5 (position, velocity, acceleration at both ends)");
    require(prm.qp_stall_iterations >= 0, "plan_bernstein_trajectory: qp_stall_iterations must not be negative");
    require(prm.max_speed_mps > 0 && prm.max_accel_mps2 > 0, "plan_bernstein_trajectory: limits must be positive");
    if (boxes.empty()) {
        out.failure = "empty corridor";
        return out;
    }
    if (!boxes.front().contains(start) || !boxes.back().contains(goal)) {
        out.failure = "start must lie in the first box and goal in the last";
        return out;
    }
    for (std::size_t k = 1; k < boxes.size(); ++k)
        if (!boxes[k - 1].connects(boxes[k])) {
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
    std::vector<double> start_speeds{start_speed};
    if (start_speed > 0) start_speeds.push_back(0.0);
    for (const double v_start : start_speeds) {
        if (out.ok) break;
        const PieceSchedule schedule = schedule_pieces(boxes, points, prm, v_start);
        // Retries: at each stretch level (all durations x time_stretch^j) the first piece is also
        // tried at 1/2 and 1/4 of its duration: with the start velocity fixed, the first control
        // points move by v0 T_0 / n, so a start velocity towards a near wall needs a short first piece.
        std::vector<double> T = schedule.durations;
        for (int level = 0; level <= prm.max_retries && !out.ok; ++level)
            for (double first : {1.0, 0.5, 0.25}) {
                const double stretch = std::pow(prm.time_stretch, level);
                for (std::size_t k = 0; k < T.size(); ++k) T[k] = schedule.durations[k] * stretch * (k == 0 ? first : 1.0);
                QpStatus sx = QpStatus::NumericalError, sy = QpStatus::NumericalError;
                const Eigen::VectorXd cx =
                    solve_axis(schedule.boxes, T, schedule.share_x, 0, start.x, start_vel.x, start_acc.x, goal.x, prm, q_unit, sx, out.qp_iterations);
                const Eigen::VectorXd cy =
                    cx.size() ? solve_axis(schedule.boxes, T, schedule.share_y, 1, start.y, start_vel.y, start_acc.y, goal.y, prm, q_unit, sy, out.qp_iterations)
                              : Eigen::VectorXd();
                last = cx.size() ? sy : sx;
                if (!(cx.size() && cy.size())) {
                    ++out.retries;
                    continue;
                }
                const int nc = prm.degree + 1;
                std::vector<PolynomialPiece> pieces;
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
                break;
            }
    }
    if (!out.ok)
        out.failure = std::string("QP ") + to_string(last) + " for every time allocation tried (" + std::to_string(out.retries) + ")";
    out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace coex
