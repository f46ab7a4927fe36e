#include "coexplore/traj/piecewise_polynomial.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace coex {

TEST(PiecewisePolynomial, ABrakingStopDeceleratesAlongItsVelocityToRestWhereTheFormulaSays) {
    const Vec2 p{1.0, -2.0}, v{0.6, -0.8};  // 1 m/s
    const double decel = 2.0;
    const PiecewisePolynomial stop = braking_stop(p, v, decel);
    ASSERT_EQ(stop.pieces(), 1);
    EXPECT_NEAR(stop.duration(), 0.5, 1e-15);
    EXPECT_NEAR(stop.evaluate(0).x, p.x, 1e-15);
    EXPECT_NEAR(stop.evaluate(0).y, p.y, 1e-15);
    EXPECT_NEAR(stop.evaluate(0, 1).x, v.x, 1e-15);
    EXPECT_NEAR(stop.evaluate(0, 1).y, v.y, 1e-15);
    // At rest |v|^2 / (2 decel) = 0.25 m on along v.
    const Vec2 end = stop.evaluate(stop.duration());
    EXPECT_NEAR(end.x, p.x + 0.25 * 0.6, 1e-12);
    EXPECT_NEAR(end.y, p.y - 0.25 * 0.8, 1e-12);
    EXPECT_NEAR(std::hypot(stop.evaluate(stop.duration(), 1).x, stop.evaluate(stop.duration(), 1).y), 0.0, 1e-12);
    for (double t = 0; t <= stop.duration(); t += 0.05) {
        const Vec2 a = stop.evaluate(t, 2);
        EXPECT_NEAR(std::hypot(a.x, a.y), decel, 1e-12);
        EXPECT_NEAR(a.x * v.y - a.y * v.x, 0.0, 1e-12);  // against v
        EXPECT_LT(a.x * v.x + a.y * v.y, 0.0);
    }
}

TEST(PiecewisePolynomial, ABrakingStopAtRestIsEmptyAndABadDecelerationIsRefused) {
    EXPECT_EQ(braking_stop({1, 1}, {0, 0}, 2.0).pieces(), 0);
    EXPECT_THROW(braking_stop({1, 1}, {1, 0}, 0.0), std::exception);
}

}  // namespace coex
