#pragma once
// A simulated vehicle's motion: it follows its trajectory exactly (the simulator's vehicles are
// ideal trackers of the planned trajectories) and is at rest where it has none.
#include "coexplore/map/grid.hpp"
#include "coexplore/traj/piecewise_polynomial.hpp"

namespace coex {

// A vehicle moving along its current trajectory; at rest where it has none.
struct MovingVehicle {
    Vec2 p{}, v{}, a{};
    PiecewisePolynomial trajectory;
    bool moving = false;
    double trajectory_start_s = 0;

    void follow(PiecewisePolynomial t, double now) {
        trajectory = std::move(t);
        trajectory_start_s = now;
        moving = true;
    }
    void advance(double now) {
        if (!moving) return;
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
