#pragma once
// The aerial vehicle's trajectory (paper Sec. 3.3; Mellinger & Kumar 2011, Richter et al. 2016):
// quintic pieces through the waypoints minimising the integral of squared jerk, start state =
// the UAV's position, velocity and acceleration, end at rest. The optimum is continuous up to
// the 4th derivative at interior waypoints, so its coefficients solve one square linear system
// per axis (the closed form of the unconstrained problem). Durations come from a trapezoidal
// profile at a fraction of the limits from the current speed along the first segment; the
// pieces whose sampled speed or acceleration exceeds a limit are scaled up, each by its own
// factor, until all respect the limits.
#include <string>
#include <vector>

#include "coexplore/traj/piecewise_polynomial.hpp"

namespace coex {

struct MinimumJerkParams {
    double max_speed_mps = 1.4;
    double max_accel_mps2 = 2.0;
    double allocation_fraction = 0.9;
    int max_scalings = 12;
    int samples_per_piece = 16;  ///< feasibility check resolution
};

struct MinimumJerkResult {
    bool ok = false;
    std::string failure;
    PiecewisePolynomial trajectory;
    int scalings = 0;
    double max_speed_mps = 0.0, max_accel_mps2 = 0.0;
};

/// durations: optional initial allocation (one per segment, e.g. the timing of a motion
/// primitive); by default a trapezoidal profile. The pieces over a limit are then scaled until
/// feasible.
MinimumJerkResult plan_minimum_jerk(const std::vector<Vec2>& waypoints, Vec2 start_vel, Vec2 start_acc,
                                    const MinimumJerkParams& params = {}, const std::vector<double>& durations = {});

/// The optimum for fixed durations (one per segment).
PiecewisePolynomial minimum_jerk_for_durations(const std::vector<Vec2>& waypoints, const std::vector<double>& durations,
                                               Vec2 start_vel, Vec2 start_acc);

}  // namespace coex
