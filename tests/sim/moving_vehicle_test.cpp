#include "coexplore/sim/moving_vehicle.hpp"

#include <gtest/gtest.h>

namespace coex {

namespace {
// 2 s from (0, 0) to (2, 1) at constant velocity (1, 0.5).
PiecewisePolynomial straight() {
    Eigen::VectorXd x(2), y(2);
    x << 0.0, 1.0;
    y << 0.0, 0.5;
    return PiecewisePolynomial({PolynomialPiece{2.0, x, y}});
}
}  // namespace

TEST(MovingVehicle, FollowsItsTrajectoryAndRestsAtItsEnd) {
    MovingVehicle v;
    v.follow(straight(), 10.0);
    v.advance(11.0);
    EXPECT_TRUE(v.moving);
    EXPECT_NEAR(v.p.x, 1.0, 1e-12);
    EXPECT_NEAR(v.p.y, 0.5, 1e-12);
    EXPECT_NEAR(v.v.x, 1.0, 1e-12);
    v.advance(13.0);  // past the end: at its end, at rest
    EXPECT_FALSE(v.moving);
    EXPECT_NEAR(v.p.x, 2.0, 1e-12);
    EXPECT_NEAR(v.p.y, 1.0, 1e-12);
    EXPECT_EQ(v.v.x, 0.0);
    v.advance(20.0);  // at rest it stays
    EXPECT_NEAR(v.p.x, 2.0, 1e-12);
}

TEST(MovingVehicle, StopHaltsWhereItIs) {
    MovingVehicle v;
    v.follow(straight(), 0.0);
    v.advance(0.5);
    v.stop();
    EXPECT_FALSE(v.moving);
    EXPECT_EQ(v.v.x, 0.0);
    EXPECT_EQ(v.a.y, 0.0);
    v.advance(1.5);
    EXPECT_NEAR(v.p.x, 0.5, 1e-12);
}

TEST(MovingVehicle, ItsSamplesAtTheStepsMoveItBitForBitAsThePolynomial) {
    // A curved two-piece trajectory begun at step 37 of a 0.05 s clock, followed once as the
    // polynomial and once as its samples (what crosses ROS): every step gives the same state.
    Eigen::VectorXd x(4), y(4), x2(2), y2(2);
    x << 0.0, 0.3, 0.1, -0.01;
    y << 0.0, 0.1, 0.05, 0.02;
    x2 << 0.7, 0.2;
    y2 << 0.4, -0.1;
    const PiecewisePolynomial t({PolynomialPiece{1.3, x, y}, PolynomialPiece{0.91, x2, y2}});
    const double dt = 0.05;
    const int start = 37;
    MovingVehicle exact, sampled;
    exact.follow(t, start * dt);
    const SampledTrajectory s = sample_at_steps(t, start, dt);
    EXPECT_EQ(s.p.size(), 45u);  // ceil(2.21 / 0.05) samples before the end
    sampled.follow(s);
    for (int step = start; step < start + 60; ++step) {
        exact.advance((step + 1) * dt);
        sampled.advance((step + 1) * dt);
        ASSERT_EQ(exact.p, sampled.p) << "step " << step;
        ASSERT_EQ(exact.v, sampled.v);
        ASSERT_EQ(exact.a, sampled.a);
        ASSERT_EQ(exact.moving, sampled.moving);
    }
    EXPECT_FALSE(sampled.moving);
}

}  // namespace coex
