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

}  // namespace coex
