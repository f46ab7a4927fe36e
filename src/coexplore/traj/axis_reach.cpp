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
using Polygon = std::vector<State>;  // convex, counter-clockwise; 1 or 2 vertices when degenerate

double cross(const State& o, const State& a, const State& b) { return (a.x - o.x) * (b.u - o.u) - (a.u - o.u) * (b.x - o.x); }

// Convex hull of the points (Andrew's monotone chain), counter-clockwise, collinear points dropped.
void hull(Polygon& pts, Polygon& out) {
    std::sort(pts.begin(), pts.end(), [](const State& a, const State& b) { return a.x < b.x || (a.x == b.x && a.u < b.u); });
    pts.erase(std::unique(pts.begin(), pts.end(), [](const State& a, const State& b) { return a.x == b.x && a.u == b.u; }), pts.end());
    out.clear();
    if (pts.size() <= 2) {
        out = pts;
        return;
    }
    out.resize(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        while (k >= 2 && cross(out[k - 2], out[k - 1], pts[i]) <= 0) --k;
        out[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(out[k - 2], out[k - 1], pts[i]) <= 0) --k;
        out[k++] = pts[i];
    }
    out.resize(k - 1);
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
    auto in_box = [&](std::size_t k) {
        clip(poly, a, 1.0, 0.0, ch.box_hi[k] + margin);
        clip(poly, a, -1.0, 0.0, -(ch.box_lo[k] - margin));
    };
    auto speed = [&](std::size_t k) {
        const double d = first_bound(k);
        clip(poly, a, 0.0, 1.0, d);
        clip(poly, a, 0.0, -1.0, d);
    };
    auto shear = [&] {
        for (State& s : poly) s.x += s.u;
    };
    // At rest at p1 from control point n - 2 of the last piece on.
    auto at_goal = [&](std::size_t k, int i) {
        if (k + 1 != K || i < n - 2) return;
        clip(poly, a, 1.0, 0.0, ch.p1 + margin);
        clip(poly, a, -1.0, 0.0, -(ch.p1 - margin));
        if (i < n - 1) return;
        clip(poly, a, 0.0, 1.0, margin);
        clip(poly, a, 0.0, -1.0, margin);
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
            const double w = second_bound(k);
            b.clear();
            for (const State& st : poly) {
                b.push_back({st.x, st.u - w});
                b.push_back({st.x, st.u + w});
            }
            hull(b, poly);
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
