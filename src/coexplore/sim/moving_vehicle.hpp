#pragma once
// A simulated vehicle's motion: it follows its trajectory exactly (the simulator's vehicles are
// ideal trackers of the planned trajectories) and is at rest where it has none.
#include <cmath>
#include <vector>

#include "coexplore/map/grid.hpp"
#include "coexplore/traj/piecewise_polynomial.hpp"

namespace coex {

/// A trajectory as the simulator's steps see it: the state at step start_step + k (time
/// (start_step + k) * dt) for k = 0 .. size - 1, then at rest at `end`. Sampled from a
/// polynomial with the simulator's own time arithmetic (sample_at_steps), following it gives the
/// same motion as following the polynomial, bit for bit. This is how a trajectory crosses a
/// middleware (the ROS nodes' trajectory_msgs/MultiDOFJointTrajectory).
struct SampledTrajectory {
    int start_step = 0;
    double dt = 0.05;
    std::vector<Vec2> p, v, a;
    Vec2 end{};
};

/// The samples of t begun at step start_step: sample k at s = (start_step + k) dt - start_step dt,
/// while s < its duration (MovingVehicle's rule), then the end at its duration.
inline SampledTrajectory sample_at_steps(const PiecewisePolynomial& t, int start_step, double dt) {
    SampledTrajectory out;
    out.start_step = start_step;
    out.dt = dt;
    const double t0 = start_step * dt;
    for (int k = 0;; ++k) {
        const double s = (start_step + k) * dt - t0;
        if (s >= t.duration()) break;
        out.p.push_back(t.evaluate(s));
        out.v.push_back(t.evaluate(s, 1));
        out.a.push_back(t.evaluate(s, 2));
    }
    out.end = t.evaluate(t.duration());
    return out;
}

// A vehicle moving along its current trajectory (a polynomial, or its samples); at rest where
// it has none.
struct MovingVehicle {
    Vec2 p{}, v{}, a{};
    PiecewisePolynomial trajectory;
    bool moving = false;
    double trajectory_start_s = 0;
    bool sampled = false;
    SampledTrajectory samples;

    void follow(PiecewisePolynomial t, double now) {
        trajectory = std::move(t);
        trajectory_start_s = now;
        moving = true;
        sampled = false;
    }
    void follow(SampledTrajectory t) {
        samples = std::move(t);
        trajectory_start_s = samples.start_step * samples.dt;
        moving = true;
        sampled = true;
    }
    void advance(double now) {
        if (!moving) return;
        if (sampled) {
            const long k = std::lround(now / samples.dt) - samples.start_step;
            if (k >= static_cast<long>(samples.p.size()) || k < 0) {
                p = samples.end;
                v = a = {};
                moving = false;
                return;
            }
            p = samples.p[static_cast<std::size_t>(k)];
            v = samples.v[static_cast<std::size_t>(k)];
            a = samples.a[static_cast<std::size_t>(k)];
            return;
        }
        const double s = now - trajectory_start_s;
        if (s >= trajectory.duration()) {
            p = trajectory.evaluate(trajectory.duration());
            v = a = {};
            moving = false;
            return;
        }
        p = trajectory.evaluate(s);
        v = trajectory.evaluate(s, 1);
        a = trajectory.evaluate(s, 2);
    }
    void stop() {
        moving = false;
        v = a = {};
    }
};

}  // namespace coex
