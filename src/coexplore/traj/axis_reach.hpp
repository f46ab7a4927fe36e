#pragma once
// A cheap certificate that one axis of the corridor QP (plan_bernstein_trajectory) has no
// solution, checked before the QP is built (issue 17: no hopeless trajectory work).
//
// On one axis the QP's constraints on the control points c(k, i) of piece k (degree n,
// duration T_k) are: the start state fixes c(0, 0..2), the end state fixes c(K-1, n-2..n) = p1;
// each control point lies in its box; the first differences are bounded by v_k T_k / n (speed)
// and the second by a T_k^2 / (n (n - 1)) (acceleration); at a joint position, velocity and
// acceleration are continuous. Dropping the acceleration continuity at the joints leaves a
// chain that a forward sweep decides exactly: the set of reachable (position, last difference)
// pairs after each control point is a convex polygon, mapped by a shear (the next position),
// widened by the acceleration bound, clipped by the box and the speed bound. An empty polygon
// proves the relaxation, and so the QP, infeasible; every bound is widened by `margin` so that
// no allocation within the QP's tolerance is refused.
#include <vector>

namespace coex {

struct AxisChain {
    int degree = 6;
    std::vector<double> duration_s;  ///< T_k, one per piece
    std::vector<double> box_lo, box_hi;  ///< the piece's box on this axis [m]
    std::vector<double> max_speed_mps;   ///< the piece's speed limit on this axis
    double max_accel_mps2 = 1.0;          ///< acceleration limit on this axis (every piece)
    double p0 = 0, v0 = 0, a0 = 0;        ///< start state; the first control points may carry it beyond the limits
    double p1 = 0;                        ///< goal, reached at rest
};

/// True only when no control points satisfy the relaxed constraints above (so the QP is
/// infeasible); false when some may.
bool axis_chain_infeasible(const AxisChain& chain, double margin = 1e-6);

}  // namespace coex
