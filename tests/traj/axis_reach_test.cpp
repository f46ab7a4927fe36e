#include <gtest/gtest.h>

#include "coexplore/traj/axis_reach.hpp"

namespace coex {

namespace {

// One piece of degree 6 over T seconds in [lo, hi], from p0 at rest to p1 at rest.
AxisChain one_piece(double T, double lo, double hi, double p0, double p1, double vmax, double amax) {
    AxisChain c;
    c.degree = 6;
    c.duration_s = {T};
    c.box_lo = {lo};
    c.box_hi = {hi};
    c.max_speed_mps = {vmax};
    c.max_accel_mps2 = amax;
    c.p0 = p0;
    c.p1 = p1;
    return c;
}

}  // namespace

// Rest to rest over 5 m in one piece: the start fixes c0 = c1 = c2 = 0, the end c4 = c5 = c6 = 5,
// so only c3 is free, and the second differences c3, 5 - 2 c3 and c3 - 5 must lie within
// a T^2 / 30: with a = 100 / s^2 and T = 1 s, c3 in [1.67, 3.33] works; with a = 1 none does.
TEST(AxisReach, RestToRestInOnePieceIsDecidedByTheAccelerationBound) {
    EXPECT_FALSE(axis_chain_infeasible(one_piece(1.0, -10, 10, 0, 5, 100, 100)));
    EXPECT_TRUE(axis_chain_infeasible(one_piece(1.0, -10, 10, 0, 5, 100, 1)));
    // Ten seconds are enough at 1 m/s^2 (c3 = 2.5: second differences 2.5, 0, -2.5 within 3.33).
    EXPECT_FALSE(axis_chain_infeasible(one_piece(10.0, -10, 10, 0, 5, 100, 1)));
}

// The speed bound alone: 5 m in 1 s with differences of at most 0.5 / 6 m.
TEST(AxisReach, AGoalOutOfReachAtTheSpeedLimitIsInfeasible) {
    EXPECT_TRUE(axis_chain_infeasible(one_piece(1.0, -10, 10, 0, 5, 0.5, 100)));
}

// A start velocity towards a near wall: three pieces of 0.3 s in [0, 1] from 0.9 at 1 m/s
// towards 1, to 0.5 at rest. c1 = 0.95 and c2 = 1.0 (on the wall) are fixed; with a = 1 m/s^2 the
// difference can fall by only a T^2 / 30 = 0.003 m per control point, so c3 >= 1.047: beyond
// the wall. With a = 100 m/s^2 the vehicle can turn within the box.
TEST(AxisReach, AStartVelocityTowardsANearWallNeedsTheAccelerationToTurn) {
    AxisChain c;
    c.degree = 6;
    c.duration_s = {0.3, 0.3, 0.3};
    c.box_lo = {0, 0, 0};
    c.box_hi = {1, 1, 1};
    c.max_speed_mps = {2, 2, 2};
    c.p0 = 0.9;
    c.v0 = 1.0;
    c.p1 = 0.5;
    c.max_accel_mps2 = 1.0;
    EXPECT_TRUE(axis_chain_infeasible(c));
    c.max_accel_mps2 = 100.0;
    EXPECT_FALSE(axis_chain_infeasible(c));
}

// A fixed control point exactly on the box's edge is inside (the margin keeps every allocation
// within the QP's tolerance); 1e-3 m beyond it is not.
TEST(AxisReach, AStartPointOnTheEdgeIsInsideOneBeyondItIsNot) {
    AxisChain c = one_piece(0.6, 0, 1, 0.9, 0.9, 2, 100);
    c.v0 = 0.5;  // c1 = 0.9 + 0.5 x 0.6 / 6 = 0.95, c2 = 1.0
    EXPECT_FALSE(axis_chain_infeasible(c));
    c.box_hi = {0.999};
    EXPECT_TRUE(axis_chain_infeasible(c));
}

// Through a joint the difference scales with the durations (velocity continuity): two pieces
// whose boxes only meet in [0.9, 1.1] and a goal beyond the second box's reach in its time.
TEST(AxisReach, BoxesAndTheGoalAcrossAJoint) {
    AxisChain c;
    c.degree = 6;
    c.duration_s = {2.0, 2.0};
    c.box_lo = {0, 0.9};
    c.box_hi = {1.1, 3};
    c.max_speed_mps = {1, 1};
    c.max_accel_mps2 = 1;
    c.p0 = 0.1;
    c.p1 = 2.0;
    EXPECT_FALSE(axis_chain_infeasible(c));
    c.p1 = 10.0;  // outside the last box
    EXPECT_TRUE(axis_chain_infeasible(c));
    c.p1 = 2.0;
    c.box_hi = {0.8, 3};  // the boxes do not meet: c(0, 6) = c(1, 0) can lie in neither
    EXPECT_TRUE(axis_chain_infeasible(c));
}

TEST(AxisReach, AnInconsistentChainIsAnError) {
    AxisChain c = one_piece(1.0, 0, 1, 0.5, 0.5, 1, 1);
    c.box_hi.clear();
    EXPECT_THROW(axis_chain_infeasible(c), std::exception);
    c = one_piece(1.0, 0, 1, 0.5, 0.5, 1, 1);
    c.degree = 4;
    EXPECT_THROW(axis_chain_infeasible(c), std::exception);
}

}  // namespace coex
