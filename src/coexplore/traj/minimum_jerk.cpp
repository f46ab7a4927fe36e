#include "coexplore/traj/minimum_jerk.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <vector>

#include "coexplore/traj/time_allocation.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// Row of the d-th derivative of t^0 .. t^5 at time t.
Eigen::Matrix<double, 1, 6> derivative_row(double t, int d) {
    Eigen::Matrix<double, 1, 6> r = Eigen::Matrix<double, 1, 6>::Zero();
    for (int j = d; j < 6; ++j) {
        double f = 1.0;
        for (int k = 0; k < d; ++k) f *= j - k;
        r[j] = f * std::pow(t, j - d);
    }
    return r;
}

// Both axes share the system matrix (it depends on the durations only): one factorisation,
// one right-hand side column per axis. The matrix is sparse (each row touches one or two
// pieces' 6 coefficients), so a sparse LU costs about linear time in the number of pieces;
// a dense one took seconds on a grid route of 300 cells (a fallback of the UAV's global flight).
Eigen::MatrixXd solve_axes(const std::vector<Vec2>& w, const std::vector<double>& T, Vec2 v0, Vec2 a0) {
    const int m = static_cast<int>(T.size()), n = 6 * m;
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(n) * 9);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 2);
    int row = 0;
    auto put = [&](int piece, const Eigen::Matrix<double, 1, 6>& r, double sign) {
        for (int j = 0; j < 6; ++j)
            if (r[j] != 0.0) entries.emplace_back(row, 6 * piece + j, sign * r[j]);
    };
    auto rhs = [&](double x, double y) {
        b(row, 0) = x;
        b(row, 1) = y;
        ++row;
    };
    for (int k = 0; k < m; ++k) {
        put(k, derivative_row(0.0, 0), 1.0);
        rhs(w[k].x, w[k].y);
        put(k, derivative_row(T[k], 0), 1.0);
        rhs(w[k + 1].x, w[k + 1].y);
    }
    put(0, derivative_row(0.0, 1), 1.0);
    rhs(v0.x, v0.y);
    put(0, derivative_row(0.0, 2), 1.0);
    rhs(a0.x, a0.y);
    put(m - 1, derivative_row(T[m - 1], 1), 1.0);
    rhs(0.0, 0.0);
    put(m - 1, derivative_row(T[m - 1], 2), 1.0);
    rhs(0.0, 0.0);
    for (int k = 0; k + 1 < m; ++k)
        for (int d = 1; d <= 4; ++d) {
            put(k, derivative_row(T[k], d), 1.0);
            put(k + 1, derivative_row(0.0, d), -1.0);
            rhs(0.0, 0.0);
        }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    a.makeCompressed();
    // The pattern depends on the number of pieces only (durations are positive): its analysis
    // (the COLAMD ordering, a function of the pattern alone) is kept for the last kAnalyses
    // patterns seen on this thread, and only the numbers are factorised anew, as compute() would
    // factorise them after the same analysis. (The UAV alternates between two or three piece
    // counts, a primitive's path with and without its braking piece and a global route: with one
    // kept analysis a fifth of its fits analysed the pattern anew.)
    struct Analysed {
        std::vector<int> outer, inner;
        Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
        std::uint64_t used = 0;  // the fit that last used it (0: never)
    };
    constexpr std::size_t kAnalyses = 4;
    thread_local std::array<Analysed, kAnalyses> analyses;
    thread_local std::uint64_t fits = 0;
    ++fits;
    const int* const outer = a.outerIndexPtr();
    const int* const inner = a.innerIndexPtr();
    const std::size_t nnz = static_cast<std::size_t>(a.nonZeros());
    auto same = [&](const Analysed& c) {
        return c.used > 0 && c.outer.size() == static_cast<std::size_t>(n) + 1 && c.inner.size() == nnz && std::equal(c.outer.begin(), c.outer.end(), outer) &&
               std::equal(c.inner.begin(), c.inner.end(), inner);
    };
    Analysed* hit = nullptr;
    for (Analysed& c : analyses)
        if (same(c)) hit = &c;
    if (!hit) {
        // The least recently used entry takes the new pattern.
        hit = &*std::min_element(analyses.begin(), analyses.end(), [](const Analysed& x, const Analysed& y) { return x.used < y.used; });
        hit->lu.analyzePattern(a);
        hit->outer.assign(outer, outer + n + 1);
        hit->inner.assign(inner, inner + nnz);
    }
    hit->used = fits;
    Analysed& cache = *hit;
    cache.lu.factorize(a);
    require(cache.lu.info() == Eigen::Success, "minimum_jerk: singular system (a zero duration?)");
    return cache.lu.solve(b);
}

}  // namespace

PiecewisePolynomial minimum_jerk_for_durations(const std::vector<Vec2>& wp, const std::vector<double>& T, Vec2 v0, Vec2 a0) {
    require(wp.size() >= 2 && T.size() == wp.size() - 1, "minimum_jerk_for_durations: need n waypoints and n - 1 durations");
    const Eigen::MatrixXd c = solve_axes(wp, T, v0, a0);
    std::vector<PolynomialPiece> pieces;
    for (std::size_t k = 0; k < T.size(); ++k) {
        const Eigen::Index at = 6 * static_cast<Eigen::Index>(k);
        pieces.push_back({T[k], c.col(0).segment<6>(at), c.col(1).segment<6>(at)});
    }
    return PiecewisePolynomial(std::move(pieces));
}

MinimumJerkResult plan_minimum_jerk(const std::vector<Vec2>& waypoints, Vec2 v0, Vec2 a0, const MinimumJerkParams& prm,
                                    const std::vector<double>& durations) {
    MinimumJerkResult out;
    require(prm.max_speed_mps > 0 && prm.max_accel_mps2 > 0, "plan_minimum_jerk: limits must be positive");
    require(durations.empty() || durations.size() + 1 == waypoints.size(), "plan_minimum_jerk: one duration per segment");
    // Drop repeated waypoints: a zero-length segment has no meaningful duration (its time goes
    // to the next segment).
    std::vector<Vec2> wp;
    std::vector<double> given;
    double carried = 0.0;
    for (std::size_t k = 0; k < waypoints.size(); ++k) {
        const Vec2& p = waypoints[k];
        if (k > 0 && !durations.empty()) carried += durations[k - 1];
        if (!wp.empty() && std::hypot(p.x - wp.back().x, p.y - wp.back().y) <= 1e-9) continue;
        if (!wp.empty()) given.push_back(std::max(carried, 1e-3));
        carried = 0.0;
        wp.push_back(p);
    }
    if (wp.size() < 2) {
        out.failure = "need at least two distinct waypoints";
        return out;
    }
    // The profile starts at the current speed along the first segment (0 when flying away from
    // it): a vehicle that replans on the move is not allocated a ramp from rest.
    std::vector<double> T = durations.empty() ? trapezoidal_durations(wp, prm.allocation_fraction * prm.max_speed_mps,
                                                                      prm.allocation_fraction * prm.max_accel_mps2, 0.1,
                                                                      speed_along_first_segment(wp, v0))
                                              : given;
    const double v_start = std::hypot(v0.x, v0.y), a_start = std::hypot(a0.x, a0.y);
    // The start state is given: limits it already exceeds cannot be enforced.
    const double v_lim = std::max(prm.max_speed_mps, v_start), a_lim = std::max(prm.max_accel_mps2, a_start);
    std::vector<double> alpha(T.size());
    for (int s = 0; s <= prm.max_scalings; ++s) {
        out.trajectory = minimum_jerk_for_durations(wp, T, v0, a0);
        out.max_speed_mps = out.max_accel_mps2 = 0.0;
        for (int k = 0; k < out.trajectory.pieces(); ++k) {
            double vk = 0, ak = 0;
            for (int i = 0; i <= prm.samples_per_piece; ++i) {
                const double t = T[k] * i / prm.samples_per_piece;
                const Vec2 v = out.trajectory.evaluate_piece(k, t, 1), a = out.trajectory.evaluate_piece(k, t, 2);
                vk = std::max(vk, std::hypot(v.x, v.y));
                ak = std::max(ak, std::hypot(a.x, a.y));
            }
            out.max_speed_mps = std::max(out.max_speed_mps, vk);
            out.max_accel_mps2 = std::max(out.max_accel_mps2, ak);
            alpha[k] = std::max({1.0, vk / v_lim, std::sqrt(ak / a_lim)});
        }
        out.scalings = s;
        if (out.max_speed_mps <= v_lim * (1 + 1e-9) && out.max_accel_mps2 <= a_lim * (1 + 1e-9)) {
            out.ok = true;
            return out;
        }
        // Time scaling by alpha divides speeds by alpha and accelerations by alpha^2. Only the
        // pieces over a limit are scaled, each by its own factor: a start velocity against the
        // route needs a slow first piece, not a slow flight (scaling every piece by the worst
        // factor made global flights take a median 1.7 times their distance at full speed).
        for (std::size_t k = 0; k < T.size(); ++k)
            if (alpha[k] > 1.0) T[k] *= 1.02 * alpha[k];
    }
    out.failure = "speed or acceleration limits still exceeded after " + std::to_string(prm.max_scalings) + " time scalings";
    return out;
}

}  // namespace coex
