#pragma once
// The UAV's horizontal motion model (paper Eq. state_space): x = [p, v], x' = A x + B a with
// A = [[0, I], [0, 0]], B = [0; I]. Its transition is exact in closed form:
// e^{At} = [[I, tI], [0, I]], x(t) = e^{At} x0 + [t^2/2 I; t I] a (constant a).
#include <Eigen/Core>

#include "coexplore/map/grid.hpp"

namespace coex {

struct UavState {
    Vec2 p{};
    Vec2 v{};
};

/// State after applying the constant acceleration a for t seconds.
inline UavState propagate(const UavState& s, Vec2 a, double t) {
    return {{s.p.x + s.v.x * t + 0.5 * a.x * t * t, s.p.y + s.v.y * t + 0.5 * a.y * t * t},
            {s.v.x + a.x * t, s.v.y + a.y * t}};
}

/// e^{At} for the 4-state double integrator, ordering [px, py, vx, vy].
inline Eigen::Matrix4d transition_matrix(double t) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m(0, 2) = t;
    m(1, 3) = t;
    return m;
}

/// The input response integral_0^t e^{A(t - s)} B ds = [t^2/2 I; t I].
inline Eigen::Matrix<double, 4, 2> input_matrix(double t) {
    Eigen::Matrix<double, 4, 2> m = Eigen::Matrix<double, 4, 2>::Zero();
    m(0, 0) = m(1, 1) = 0.5 * t * t;
    m(2, 0) = m(3, 1) = t;
    return m;
}

}  // namespace coex
