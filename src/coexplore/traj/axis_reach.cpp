#include "coexplore/traj/axis_reach.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// A state of the sweep: x the control point, u its difference to the previous one.
struct State {
    double x, u;
};
using Polygon = std::vector<State>;  // convex, counter-clockwise, vertices may repeat or lie on an edge; 1 or 2 when degenerate

// The polygon widened along u by [-w, w] (its Minkowski sum with that segment), in linear time:
// from the lowest-leftmost vertex to the highest-rightmost one (the lower chain, counter-
// clockwise) shifted down by w, then the rest of the way round shifted up. A polygon of one or
// two points (a point, a segment) gives a segment or a parallelogram the same way.
void widen(const Polygon& poly, double w, Polygon& out) {
    out.clear();
    const std::size_t m = poly.size();
    if (m == 0) return;
    std::size_t lo = 0, hi = 0;
    for (std::size_t k = 1; k < m; ++k) {
        const State& p = poly[k];
        if (p.x < poly[lo].x || (p.x == poly[lo].x && p.u < poly[lo].u)) lo = k;
        if (p.x > poly[hi].x || (p.x == poly[hi].x && p.u > poly[hi].u)) hi = k;
    }
    for (std::size_t k = lo;; k = (k + 1) % m) {
        out.push_back({poly[k].x, poly[k].u - w});
        if (k == hi) break;
    }
    for (std::size_t k = hi;; k = (k + 1) % m) {
        out.push_back({poly[k].x, poly[k].u + w});
        if (k == lo) break;
    }
}

// Keeps the part of the polygon where a x + b u <= c (Sutherland-Hodgman against one line).
void clip(Polygon& poly, Polygon& scratch, double a, double b, double c) {
    scratch.clear();
    const std::size_t m = poly.size();
    for (std::size_t i = 0; i < m; ++i) {
        const State& p = poly[i];
        const State& q = poly[(i + 1) % m];
        const double fp = a * p.x + b * p.u - c, fq = a * q.x + b * q.u - c;
        if (fp <= 0) scratch.push_back(p);
        if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
            const double t = fp / (fp - fq);
            scratch.push_back({p.x + t * (q.x - p.x), p.u + t * (q.u - p.u)});
        }
    }
    poly.swap(scratch);
}

}  // namespace

bool axis_chain_infeasible(const AxisChain& ch, double margin) {
    const int n = ch.degree;
    const std::size_t K = ch.duration_s.size();
    require(n >= 5 && K > 0 && ch.box_lo.size() == K && ch.box_hi.size() == K && ch.max_speed_mps.size() == K && margin >= 0,
            "axis_chain_infeasible: inconsistent chain");
    const double nn = n, n2 = static_cast<double>(n) * (n - 1);
    auto first_bound = [&](std::size_t k) { return ch.max_speed_mps[k] * ch.duration_s[k] / nn + margin; };
    auto second_bound = [&](std::size_t k) { return ch.max_accel_mps2 * ch.duration_s[k] * ch.duration_s[k] / n2 + margin; };
    thread_local Polygon poly, a, b;  // working memory, reused by the next call on this thread
    poly.clear();
    // The polygon's part with the control point x, or the difference u, in [lo, hi].
    auto keep_x = [&](double lo, double hi) {
        clip(poly, a, 1.0, 0.0, hi);
        clip(poly, a, -1.0, 0.0, -lo);
    };
    auto keep_u = [&](double lo, double hi) {
        clip(poly, a, 0.0, 1.0, hi);
        clip(poly, a, 0.0, -1.0, -lo);
    };
    auto in_box = [&](std::size_t k) { keep_x(ch.box_lo[k] - margin, ch.box_hi[k] + margin); };
    auto speed = [&](std::size_t k) { keep_u(-first_bound(k), first_bound(k)); };
    auto shear = [&] {
        for (State& s : poly) s.x += s.u;
    };
    // At rest at p1 from control point n - 2 of the last piece on.
    auto at_goal = [&](std::size_t k, int i) {
        if (k + 1 != K || i < n - 2) return;
        keep_x(ch.p1 - margin, ch.p1 + margin);
        if (i >= n - 1) keep_u(-margin, margin);
    };
    // The start state fixes c(0, 0..2) (solve_axis): c1 = c0 + v0 T / n, c2 = 2 c1 - c0 + a0 T^2 / (n (n - 1));
    // their speed and acceleration bounds hold by construction.
    const double T0 = ch.duration_s[0];
    const double c0 = ch.p0, c1 = c0 + ch.v0 * T0 / nn, c2 = 2 * c1 - c0 + ch.a0 * T0 * T0 / n2;
    for (const double c : {c0, c1, c2})
        if (c > ch.box_hi[0] + margin || c < ch.box_lo[0] - margin) return true;
    poly.push_back({c2, c2 - c1});
    for (std::size_t k = 0; k < K; ++k) {
        int i = 0;
        if (k == 0) {
            i = 2;
        } else {
            // The joint: c(k, 0) = c(k - 1, n) in box k; velocity continuity scales the difference
            // by T_k / T_(k-1); acceleration continuity is dropped (the relaxation).
            in_box(k);
            const double s = ch.duration_s[k] / ch.duration_s[k - 1];
            for (State& st : poly) st.u *= s;
            speed(k);
            shear();
            in_box(k);
            i = 1;
        }
        at_goal(k, i);
        if (poly.empty()) return true;
        for (++i; i <= n; ++i) {
            // The next difference within the acceleration bound of the last one.
            widen(poly, second_bound(k), b);
            poly.swap(b);
            speed(k);
            shear();
            in_box(k);
            at_goal(k, i);
            if (poly.empty()) return true;
        }
    }
    return false;
}

}  // namespace coex
