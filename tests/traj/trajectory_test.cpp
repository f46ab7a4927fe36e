#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/minimum_jerk.hpp"
#include "coexplore/traj/time_allocation.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {

double analytic_min_jerk(double x0, double x1, double s) { return x0 + (x1 - x0) * (10 * s * s * s - 15 * s * s * s * s + 6 * std::pow(s, 5)); }

// A random staircase of overlapping boxes from (0.5, 0.5) up and to the right.
std::vector<Box> random_corridor(Rng& rng, int count, Vec2& goal) {
    std::vector<Box> boxes;
    double x = 0.0, y = 0.0;
    for (int k = 0; k < count; ++k) {
        const bool horizontal = k % 2 == 0;
        const double len = rng.uniform(1.0, 3.0), width = rng.uniform(0.6, 1.2);
        Box b = horizontal ? Box{x, y, x + len, y + width} : Box{x, y, x + width, y + len};
        boxes.push_back(b);
        if (horizontal) x = b.xmax - width * 0.5 - 0.3;
        else y = b.ymax - width * 0.5 - 0.3;
        if (horizontal) y = b.ymin;
        else x = b.xmin;
    }
    const Box& last = boxes.back();
    goal = last.center();
    return boxes;
}

// A random corridor of 2 + trial % 5 boxes, a start inside its first box with a velocity of up
// to 1 m/s either way on each axis, and parameters whose allocation is from feasible to three
// times too fast.
struct StartCase {
    std::vector<Box> boxes;
    Vec2 start, v, goal;
    BernsteinParams params;
};
StartCase random_start_case(Rng& rng, int trial) {
    StartCase c;
    c.boxes = random_corridor(rng, 2 + trial % 5, c.goal);
    const Box& first = c.boxes.front();
    c.start = {rng.uniform(first.xmin + 0.1, first.xmax - 0.1), rng.uniform(first.ymin + 0.1, first.ymax - 0.1)};
    c.v = {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    c.params.allocation_fraction = rng.uniform(0.9, 3.0);
    return c;
}

// Two results with the same control points, bit for bit (and the same level and piece count).
void expect_same_control_points(const BernsteinResult& a, const BernsteinResult& b, int trial) {
    EXPECT_EQ(a.stretch_level, b.stretch_level) << "trial " << trial;
    ASSERT_EQ(a.control_points.size(), b.control_points.size()) << "trial " << trial;
    for (std::size_t k = 0; k < a.control_points.size(); ++k)
        for (std::size_t i = 0; i < a.control_points[k].size(); ++i) {
            EXPECT_EQ(a.control_points[k][i].x, b.control_points[k][i].x) << "trial " << trial;
            EXPECT_EQ(a.control_points[k][i].y, b.control_points[k][i].y) << "trial " << trial;
        }
}

}  // namespace

TEST(Bernstein, SingleRestToRestPieceIsTheAnalyticMinimumJerkProfile) {
    BernsteinParams p;
    p.max_speed_mps = 100;
    p.max_accel_mps2 = 100;
    const BernsteinResult r = plan_bernstein_trajectory({Box{-10, -10, 10, 10}}, {0, 0}, {0, 0}, {0, 0}, {2, 1}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    const double T = r.trajectory.duration();
    for (int i = 0; i <= 50; ++i) {
        const double s = i / 50.0;
        const Vec2 q = r.trajectory.evaluate(s * T);
        EXPECT_NEAR(q.x, analytic_min_jerk(0, 2, s), 1e-6);
        EXPECT_NEAR(q.y, analytic_min_jerk(0, 1, s), 1e-6);
    }
}

// The allocation polyline lies in the overlaps and is pulled taut: along a straight chain of
// boxes it is the straight line; in a staircase it is shorter than the polyline through the
// overlap centres, never shorter than the straight start-goal distance.
TEST(Bernstein, AllocationPointsArePulledTautInsideTheOverlaps) {
    const std::vector<Box> line{{0, 0, 2, 2}, {1.5, 0, 4, 2}, {3.5, 0, 6, 2}};
    const std::vector<Vec2> straight = bernstein_allocation_points(line, {0.5, 0.5}, {5.5, 1.5});
    ASSERT_EQ(straight.size(), 4u);
    for (const Vec2& p : straight) EXPECT_NEAR(p.y, 0.5 + (p.x - 0.5) / 5.0, 1e-3);
    const std::vector<Box> stairs{{0, 0, 2, 1}, {1, 0, 2, 3}, {1, 2, 4, 3}, {3, 2, 4, 5}};
    const Vec2 start{0.5, 0.5}, goal{3.5, 4.5};
    const std::vector<Vec2> taut = bernstein_allocation_points(stairs, start, goal);
    ASSERT_EQ(taut.size(), stairs.size() + 1);
    auto length = [](const std::vector<Vec2>& p) {
        double l = 0;
        for (std::size_t k = 1; k < p.size(); ++k) l += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
        return l;
    };
    std::vector<Vec2> centres{start};
    for (std::size_t k = 1; k < stairs.size(); ++k) {
        const Box& a = stairs[k - 1];
        const Box& b = stairs[k];
        EXPECT_TRUE(a.contains(taut[k]) && b.contains(taut[k])) << "point " << k;
        centres.push_back(a.intersection(b).center());
    }
    centres.push_back(goal);
    EXPECT_LT(length(taut), 0.9 * length(centres));
    EXPECT_GE(length(taut), std::hypot(goal.x - start.x, goal.y - start.y) - 1e-9);
}

TEST(MinimumJerk, SingleRestToRestSegmentIsTheAnalyticProfile) {
    const PiecewisePolynomial t = minimum_jerk_for_durations({{0, 0}, {3, -1}}, {2.0}, {0, 0}, {0, 0});
    for (int i = 0; i <= 50; ++i) {
        const double s = i / 50.0;
        EXPECT_NEAR(t.evaluate(2.0 * s).x, analytic_min_jerk(0, 3, s), 1e-12);
        EXPECT_NEAR(t.evaluate(2.0 * s).y, analytic_min_jerk(0, -1, s), 1e-12);
    }
}

TEST(Bernstein, RandomCorridorsStayInsideWithinLimitsAndContinuous) {
    Rng rng(42);
    int ok = 0;
    for (int trial = 0; trial < 20; ++trial) {
        Vec2 goal;
        const std::vector<Box> boxes = random_corridor(rng, 2 + trial % 9, goal);
        BernsteinParams p;
        p.max_piece_duration_s = trial % 2 ? 1.0 : 0.0;  // odd trials split long pieces
        // Start velocities point into the corridor, as a UGV following its previous trajectory
        // does (towards a wall 0.3 m away the hull constraints can be infeasible: see the header).
        const Vec2 start{0.3, 0.3}, v0{rng.uniform(0.0, 0.4), rng.uniform(0.0, 0.3)};
        const BernsteinResult r = plan_bernstein_trajectory(boxes, start, v0, {0, 0}, goal, p);
        ASSERT_TRUE(r.ok) << "trial " << trial << ": " << r.failure;
        ++ok;
        const PiecewisePolynomial& t = r.trajectory;
        // Long pieces are split: every piece names its box, in corridor order, each box used.
        ASSERT_EQ(static_cast<int>(r.piece_box.size()), t.pieces());
        EXPECT_EQ(r.piece_box.front(), 0);
        EXPECT_EQ(r.piece_box.back(), static_cast<int>(boxes.size()) - 1);
        for (std::size_t k = 1; k < r.piece_box.size(); ++k) EXPECT_LE(r.piece_box[k] - r.piece_box[k - 1], 1);
        for (std::size_t k = 1; k < r.piece_box.size(); ++k) EXPECT_GE(r.piece_box[k] - r.piece_box[k - 1], 0);
        EXPECT_NEAR(t.evaluate(0).x, start.x, 1e-9);
        EXPECT_NEAR(t.evaluate(0, 1).x, v0.x, 1e-7);
        EXPECT_NEAR(t.evaluate(t.duration()).x, goal.x, 1e-7);
        EXPECT_NEAR(t.evaluate(t.duration(), 1).y, 0.0, 1e-7);
        for (int k = 0; k < t.pieces(); ++k) {
            const double T = t.piece_list()[k].duration_s;
            for (int i = 0; i <= 200; ++i) {
                const double tt = T * i / 200;
                const Vec2 q = t.evaluate_piece(k, tt, 0), v = t.evaluate_piece(k, tt, 1), a = t.evaluate_piece(k, tt, 2);
                ASSERT_TRUE(boxes[r.piece_box[k]].contains(q, 1e-7)) << "trial " << trial << " piece " << k;
                ASSERT_LE(std::hypot(v.x, v.y), p.max_speed_mps + 1e-6);
                ASSERT_LE(std::hypot(a.x, a.y), p.max_accel_mps2 + 1e-6);
            }
            if (k + 1 < t.pieces())
                for (int d = 0; d <= 2; ++d) {
                    const Vec2 end = t.evaluate_piece(k, T, d), begin = t.evaluate_piece(k + 1, 0.0, d);
                    ASSERT_NEAR(end.x, begin.x, 1e-9 * (1 + std::abs(end.x))) << "derivative " << d;
                    ASSERT_NEAR(end.y, begin.y, 1e-9 * (1 + std::abs(end.y))) << "derivative " << d;
                }
        }
    }
    EXPECT_EQ(ok, 20);
}

TEST(Bernstein, AxisAlignedCorridorCruisesAboveTheDiagonalSplitLimit) {
    // Along x, per-axis bounds of v / sqrt 2 would cap the speed at 0.71 m/s; the direction-
    // dependent split lets the UGV cruise near the limit, and the allocation (a trapezoid at
    // 0.8 v) is feasible without stretching.
    BernsteinParams p;
    p.allocation_fraction = 0.8;
    p.max_piece_duration_s = 1.0;
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 7, 1}, {6, 0, 10, 1}};
    const BernsteinResult r = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {9.5, 0.5}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_EQ(r.retries, 0);
    EXPECT_GT(r.trajectory.pieces(), 3);  // pieces of at most 1 s
    double peak = 0;
    for (double s = 0; s <= r.trajectory.duration(); s += 0.01) {
        const Vec2 v = r.trajectory.evaluate(s, 1), a = r.trajectory.evaluate(s, 2);
        peak = std::max(peak, std::hypot(v.x, v.y));
        ASSERT_LE(std::hypot(v.x, v.y), p.max_speed_mps + 1e-6);
        ASSERT_LE(std::hypot(a.x, a.y), p.max_accel_mps2 + 1e-6);
    }
    EXPECT_GT(peak, 0.78);
    EXPECT_LT(r.trajectory.duration(), 9.0 / 0.8 + 2.0);
}

TEST(TimeAllocation, TrapezoidFromTheStartSpeed) {
    std::vector<Vec2> line;
    for (int k = 0; k <= 10; ++k) line.push_back({static_cast<double>(k), 0.0});
    auto total = [](const std::vector<double>& d) {
        double t = 0;
        for (double x : d) t += x;
        return t;
    };
    // From rest: 0.5 m ramps at both ends (1 s each) and 9 m of cruise at 1 m/s.
    EXPECT_NEAR(total(trapezoidal_durations(line, 1.0, 1.0, 0.0)), 11.0, 1e-9);
    // At cruise speed already: no ramp up, 9.5 m cruise and 1 s of braking.
    const std::vector<double> moving = trapezoidal_durations(line, 1.0, 1.0, 0.0, 1.0);
    EXPECT_NEAR(total(moving), 10.5, 1e-9);
    EXPECT_NEAR(moving[0], 1.0, 1e-9);
    // Faster than the cruise speed counts as the cruise speed; too fast to stop at a: braking
    // over the whole length, 2 L / v0.
    EXPECT_NEAR(total(trapezoidal_durations(line, 1.0, 1.0, 0.0, 3.0)), 10.5, 1e-9);
    EXPECT_NEAR(total(trapezoidal_durations({{0, 0}, {0.2, 0}}, 1.0, 1.0, 0.0, 1.0)), 0.4, 1e-9);
    // A short path from a slow start: triangle with the peak sqrt((2 a L + v0^2) / 2).
    const double peak = std::sqrt((2 * 1.0 + 0.25) / 2);
    EXPECT_NEAR(total(trapezoidal_durations({{0, 0}, {1, 0}}, 2.0, 1.0, 0.0, 0.5)), (peak - 0.5) + peak, 1e-9);
}

// Two cases the earlier pull (each point to its projection on its neighbours' segment, clamped
// to its overlap) got wrong. An L turn whose straight line misses the overlap: the shortest
// polyline bends at the overlap's inner corner. And a corridor from an outdoor run whose
// overlap centres coincide in pairs: the projection left both points of each pair where they
// were (polyline 2.90 m), while the UGV's own path through the boxes is 1.97 m.
TEST(Bernstein, AllocationPointsReachTheShortestPolylineAlsoFromCoincidentCentres) {
    auto length = [](const std::vector<Vec2>& p) {
        double l = 0;
        for (std::size_t k = 1; k < p.size(); ++k) l += std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
        return l;
    };
    const std::vector<Vec2> turn = bernstein_allocation_points({{0, 0, 4, 1}, {3, 0, 4, 4}}, {0.5, 0.5}, {3.5, 3.5});
    ASSERT_EQ(turn.size(), 3u);
    EXPECT_NEAR(turn[1].x, 3.0, 1e-9);
    EXPECT_NEAR(turn[1].y, 1.0, 1e-9);
    EXPECT_NEAR(length(turn), 2 * std::hypot(2.5, 0.5), 1e-9);
    const std::vector<Box> boxes{{3.3, 5.3, 5.7, 6.0}, {3.6, 5.4, 6.9, 6.0}, {5.9, 5.4, 6.9, 6.1},
                                 {6.1, 5.4, 6.9, 7.3}, {6.0, 6.7, 7.2, 7.2}, {5.9, 6.8, 8.1, 7.0}};
    const Vec2 start{5.31, 5.69}, goal{5.95, 6.95};
    const std::vector<Vec2> path{start, {6.25, 6.15}, {6.05, 6.95}, goal};  // the UGV's path, inside the boxes
    const std::vector<Vec2> taut = bernstein_allocation_points(boxes, start, goal);
    ASSERT_EQ(taut.size(), boxes.size() + 1);
    for (std::size_t k = 1; k < boxes.size(); ++k) EXPECT_TRUE(boxes[k - 1].contains(taut[k]) && boxes[k].contains(taut[k])) << "point " << k;
    EXPECT_LE(length(taut), length(path));
    EXPECT_GE(length(taut), std::hypot(goal.x - start.x, goal.y - start.y) - 1e-9);
}

// Where the first allocation is infeasible, bisection between the stretch levels finds a
// shorter feasible trajectory than the 1.5 ladder alone, and never a longer one.
TEST(Bernstein, StretchRefinementShortensAStretchedTrajectory) {
    BernsteinParams p;
    p.allocation_fraction = 3.0;  // the first allocations are infeasible
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 4, 4}};
    p.stretch_refinements = 0;
    const BernsteinResult ladder = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p);
    p.stretch_refinements = 2;
    const BernsteinResult refined = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p);
    ASSERT_TRUE(ladder.ok && refined.ok) << ladder.failure << refined.failure;
    ASSERT_GT(ladder.retries, 0);
    EXPECT_LT(refined.trajectory.duration(), ladder.trajectory.duration() - 1e-6);
    EXPECT_GT(refined.trajectory.duration(), ladder.trajectory.duration() / p.time_stretch - 1e-6);
    for (double t = 0; t <= refined.trajectory.duration(); t += 0.01) {
        const Vec2 v = refined.trajectory.evaluate(t, 1);
        EXPECT_LE(std::hypot(v.x, v.y), p.max_speed_mps + 1e-6) << "t " << t;
    }
}

TEST(Bernstein, StretchesTimeWhenInfeasibleAndReportsFailure) {
    // Allocation three times faster than the limits allow: the first QP is infeasible.
    BernsteinParams p;
    p.allocation_fraction = 3.0;
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 4, 4}};
    const BernsteinResult r = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_GT(r.retries, 0);
    p.max_retries = 0;
    p.allocation_fraction = 30.0;
    const BernsteinResult bad = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p);
    EXPECT_FALSE(bad.ok);
    EXPECT_FALSE(bad.failure.empty());
    EXPECT_FALSE(plan_bernstein_trajectory(boxes, {9, 9}, {0, 0}, {0, 0}, {3.5, 3.5}).ok);
    EXPECT_FALSE(plan_bernstein_trajectory({{0, 0, 1, 1}, {2, 2, 3, 3}}, {0.5, 0.5}, {0, 0}, {0, 0}, {2.5, 2.5}).ok);
}

// The QP stall test ends the infeasible allocations early and changes nothing else: the same
// attempts fail and the same trajectory comes out, in fewer interior-point iterations.
TEST(Bernstein, StallTestGivesTheSameTrajectoryInFewerIterations) {
    BernsteinParams p;
    p.allocation_fraction = 3.0;  // the first allocations are infeasible
    p.refute_by_relaxation = false;  // else no infeasible allocation reaches a QP
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 4, 4}};
    const BernsteinResult with = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0.3, 0}, {0, 0}, {3.5, 3.5}, p);
    p.qp_stall_iterations = 0;
    const BernsteinResult without = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0.3, 0}, {0, 0}, {3.5, 3.5}, p);
    ASSERT_TRUE(with.ok && without.ok) << with.failure << without.failure;
    ASSERT_GT(without.retries, 0);
    EXPECT_EQ(with.retries, without.retries);
    EXPECT_LT(with.qp_iterations, without.qp_iterations);
    ASSERT_EQ(with.control_points.size(), without.control_points.size());
    for (std::size_t k = 0; k < with.control_points.size(); ++k)
        for (std::size_t i = 0; i < with.control_points[k].size(); ++i) {
            EXPECT_DOUBLE_EQ(with.control_points[k][i].x, without.control_points[k][i].x);
            EXPECT_DOUBLE_EQ(with.control_points[k][i].y, without.control_points[k][i].y);
        }
}

// The relaxation of axis_reach.hpp refuses allocations before their QPs and changes nothing
// else: over random corridors, start velocities and allocations from feasible to three times
// too fast, the same attempts, levels and control points (bit for bit) as solving every QP,
// in fewer interior-point iterations. It fails when the relaxation refuses a solvable axis
// (for example with its margin made negative, or the joint's velocity scaling left out).
TEST(Bernstein, RefutingAllocationsByTheRelaxationGivesTheSameTrajectories) {
    Rng rng(1234);
    int refused = 0, iterations_with = 0, iterations_without = 0, solved = 0;
    for (int trial = 0; trial < 120; ++trial) {
        const StartCase c = random_start_case(rng, trial);
        const std::vector<Box>& boxes = c.boxes;
        const Vec2 start = c.start, v = c.v, goal = c.goal;
        BernsteinParams p = c.params;
        BernsteinWarmStart warm_with{trial % 3 == 0, static_cast<double>(trial % 4)}, warm_without = warm_with;
        const BernsteinResult with = plan_bernstein_trajectory(boxes, start, v, {0, 0}, goal, p, &warm_with);
        p.refute_by_relaxation = false;
        const BernsteinResult without = plan_bernstein_trajectory(boxes, start, v, {0, 0}, goal, p, &warm_without);
        ASSERT_EQ(with.ok, without.ok) << "trial " << trial;
        EXPECT_EQ(with.attempts, without.attempts) << "trial " << trial;
        EXPECT_EQ(with.retries, without.retries) << "trial " << trial;
        EXPECT_LE(with.qp_iterations, without.qp_iterations) << "trial " << trial;
        refused += with.skipped - without.skipped;
        iterations_with += with.qp_iterations;
        iterations_without += without.qp_iterations;
        if (!with.ok) continue;
        ++solved;
        expect_same_control_points(with, without, trial);
    }
    EXPECT_GT(solved, 40);
    EXPECT_GT(refused, 100);
    EXPECT_LT(iterations_with, iterations_without);
}

// The two axes' QPs solved at once on a worker give what one thread gives, bit for bit: the
// same attempts, failures, statuses, iteration counts, levels and control points, over random
// corridors, start velocities and allocations up to three times too fast, with the relaxation
// off (so that failing QPs are solved, some on the worker alongside a failing first axis).
TEST(Bernstein, AWorkerForTheSecondAxisChangesNothing) {
    Rng rng(4321);
    WorkerThread worker;
    int solved = 0, failed_qps = 0;
    for (int trial = 0; trial < 80; ++trial) {
        const StartCase c = random_start_case(rng, trial);
        const std::vector<Box>& boxes = c.boxes;
        const Vec2 start = c.start, v = c.v, goal = c.goal;
        BernsteinParams p = c.params;
        p.refute_by_relaxation = trial % 2 == 0;
        BernsteinWarmStart warm_one{trial % 3 == 0, static_cast<double>(trial % 4)}, warm_two = warm_one;
        const BernsteinResult one = plan_bernstein_trajectory(boxes, start, v, {0, 0}, goal, p, &warm_one);
        const BernsteinResult two = plan_bernstein_trajectory(boxes, start, v, {0, 0}, goal, p, &warm_two, &worker);
        ASSERT_EQ(one.ok, two.ok) << "trial " << trial;
        EXPECT_EQ(one.status, two.status) << "trial " << trial;
        EXPECT_EQ(one.qp_status, two.qp_status) << "trial " << trial;
        EXPECT_EQ(one.attempts, two.attempts) << "trial " << trial;
        EXPECT_EQ(one.retries, two.retries) << "trial " << trial;
        EXPECT_EQ(one.skipped, two.skipped) << "trial " << trial;
        EXPECT_EQ(one.qp_iterations, two.qp_iterations) << "trial " << trial;
        EXPECT_EQ(warm_one.valid, warm_two.valid) << "trial " << trial;
        EXPECT_EQ(warm_one.stretch_level, warm_two.stretch_level) << "trial " << trial;
        failed_qps += one.retries - one.skipped;
        if (!one.ok) continue;
        ++solved;
        expect_same_control_points(one, two, trial);
    }
    EXPECT_GT(solved, 30);
    EXPECT_GT(failed_qps, 50);
}

// A UAV flying at full speed away from a 6 m straight route: only the pieces near the start
// need more time. Scaling every piece by the worst factor (as before) slowed the whole flight;
// the far pieces keep their allocation, and the flight stays within the limits.
TEST(MinimumJerk, StartVelocityAgainstTheRouteSlowsOnlyThePiecesNearTheStart) {
    std::vector<Vec2> wp;
    for (int k = 0; k <= 6; ++k) wp.push_back({1.0 * k, 0.0});
    MinimumJerkParams p;
    p.allocation_fraction = 0.7;  // at 0.9 the last piece is scaled as well
    const std::vector<double> allocated = trapezoidal_durations(wp, p.allocation_fraction * p.max_speed_mps, p.allocation_fraction * p.max_accel_mps2);
    const MinimumJerkResult r = plan_minimum_jerk(wp, {-1.4, 0.0}, {0, 0}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    ASSERT_GT(r.scalings, 0);
    const auto& pieces = r.trajectory.piece_list();
    ASSERT_EQ(pieces.size(), allocated.size());
    EXPECT_GT(pieces.front().duration_s, allocated.front());
    EXPECT_DOUBLE_EQ(pieces.back().duration_s, allocated.back());
    for (double s = 0; s <= r.trajectory.duration(); s += 0.005) {
        const Vec2 v = r.trajectory.evaluate(s, 1), a = r.trajectory.evaluate(s, 2);
        EXPECT_LE(std::hypot(v.x, v.y), p.max_speed_mps * 1.01);
        EXPECT_LE(std::hypot(a.x, a.y), p.max_accel_mps2 * 1.01);
    }
}

// A UAV already flying along the route at the allocation's cruise speed is not allocated a ramp
// from rest: the first piece is shorter than from rest.
TEST(MinimumJerk, StartSpeedAlongTheRouteShortensTheFirstPiece) {
    std::vector<Vec2> wp;
    for (int k = 0; k <= 6; ++k) wp.push_back({1.0 * k, 0.0});
    MinimumJerkParams p;
    const double cruise = p.allocation_fraction * p.max_speed_mps;
    const std::vector<double> from_rest = trapezoidal_durations(wp, cruise, p.allocation_fraction * p.max_accel_mps2);
    const MinimumJerkResult r = plan_minimum_jerk(wp, {cruise, 0.0}, {0, 0}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_LT(r.trajectory.piece_list().front().duration_s, 0.9 * from_rest.front());
    EXPECT_LT(r.trajectory.duration(), std::accumulate(from_rest.begin(), from_rest.end(), 0.0));
}

TEST(MinimumJerk, TenWaypointsThroughEveryOneWithinLimitsAndC4) {
    Rng rng(7);
    std::vector<Vec2> wp{{0, 0}};
    for (int k = 1; k < 10; ++k) wp.push_back({wp.back().x + rng.uniform(0.3, 1.5), wp.back().y + rng.uniform(-1.0, 1.0)});
    MinimumJerkParams p;
    const MinimumJerkResult r = plan_minimum_jerk(wp, {0.4, -0.2}, {0, 0}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    const PiecewisePolynomial& t = r.trajectory;
    ASSERT_EQ(t.pieces(), 9);
    double time = 0;
    for (int k = 0; k < t.pieces(); ++k) {
        const Vec2 q = t.evaluate_piece(k, 0.0, 0);
        EXPECT_NEAR(q.x, wp[k].x, 1e-9);
        EXPECT_NEAR(q.y, wp[k].y, 1e-9);
        const double T = t.piece_list()[k].duration_s;
        if (k + 1 < t.pieces())
            for (int d = 0; d <= 4; ++d) {
                const Vec2 end = t.evaluate_piece(k, T, d), begin = t.evaluate_piece(k + 1, 0.0, d);
                EXPECT_NEAR(end.x, begin.x, 1e-9 * (1 + std::abs(end.x)));
                EXPECT_NEAR(end.y, begin.y, 1e-9 * (1 + std::abs(end.y)));
            }
        time += T;
    }
    EXPECT_NEAR(t.evaluate(time).x, wp.back().x, 1e-9);
    EXPECT_NEAR(std::hypot(t.evaluate(time, 1).x, t.evaluate(time, 1).y), 0.0, 1e-9);
    for (double s = 0; s <= time; s += 0.005) {
        const Vec2 v = t.evaluate(s, 1), a = t.evaluate(s, 2);
        EXPECT_LE(std::hypot(v.x, v.y), p.max_speed_mps * 1.01);
        EXPECT_LE(std::hypot(a.x, a.y), p.max_accel_mps2 * 1.01);
    }
    // The exact jerk cost equals a fine numerical integral of the squared jerk.
    double numeric = 0.0;
    for (int k = 0; k < t.pieces(); ++k) {
        const double T = t.piece_list()[k].duration_s;
        const int steps = 4000;
        for (int i = 0; i < steps; ++i) {
            const Vec2 j = t.evaluate_piece(k, T * (i + 0.5) / steps, 3);
            numeric += (j.x * j.x + j.y * j.y) * T / steps;
        }
    }
    EXPECT_NEAR(t.jerk_cost(), numeric, 1e-6 * numeric);
}

TEST(MinimumJerk, TheKeptAnalysisGivesTheSameCoefficientsWhateverWasSolvedBefore) {
    // minimum_jerk_for_durations keeps the sparse LU's analyses of the last four patterns (the
    // piece counts): a system solved first, again after others of the same and of other sizes
    // (its analysis kept, and evicted by four others), and after one of its own size with other
    // numbers, gives the same coefficients, bit for bit.
    Rng rng(11);
    auto random_system = [&](int pieces, std::vector<Vec2>& wp, std::vector<double>& T) {
        wp = {{0.0, 0.0}};
        T.clear();
        for (int k = 0; k < pieces; ++k) {
            wp.push_back({wp.back().x + rng.uniform(0.2, 1.5), wp.back().y + rng.uniform(-1.0, 1.0)});
            T.push_back(rng.uniform(0.3, 2.0));
        }
    };
    auto coefficients = [](const PiecewisePolynomial& p) {
        std::vector<double> c;
        for (const PolynomialPiece& q : p.piece_list())
            for (int j = 0; j < 6; ++j) c.insert(c.end(), {q.x[j], q.y[j]});
        return c;
    };
    std::vector<Vec2> wp, other_wp;
    std::vector<double> T, other_T;
    random_system(5, wp, T);
    const std::vector<double> first = coefficients(minimum_jerk_for_durations(wp, T, {0.3, -0.2}, {0.1, 0.0}));
    for (const int pieces : {5, 3, 5, 9, 1, 5, 2, 4, 6, 7, 5, 8, 3, 5}) {
        random_system(pieces, other_wp, other_T);
        const PiecewisePolynomial other = minimum_jerk_for_durations(other_wp, other_T, {0.0, 0.0}, {0.0, 0.0});
        ASSERT_EQ(other.pieces(), pieces);
        EXPECT_NEAR(other.evaluate(other.duration()).x, other_wp.back().x, 1e-9);
        EXPECT_EQ(coefficients(minimum_jerk_for_durations(wp, T, {0.3, -0.2}, {0.1, 0.0})), first) << pieces;
    }
}

TEST(MinimumJerk, AGridRouteOf300CellsPassesThroughEveryCellAndIsC4) {
    // The UAV's last global fallback: a waypoint at every cell centre of a grid route, 0.1 s a
    // piece. The sparse solve gives the same conditions as on ten waypoints, at any length.
    std::vector<Vec2> wp;
    for (int k = 0; k < 300; ++k) wp.push_back({0.1 * k, (k / 7) % 2 == 0 ? 0.0 : 0.1});
    const std::vector<double> durations(wp.size() - 1, 0.1);
    const PiecewisePolynomial t = minimum_jerk_for_durations(wp, durations, {0.2, 0.0}, {0.0, 0.1});
    ASSERT_EQ(t.pieces(), 299);
    const Vec2 v0 = t.evaluate_piece(0, 0.0, 1), a0 = t.evaluate_piece(0, 0.0, 2);
    EXPECT_NEAR(v0.x, 0.2, 1e-9);
    EXPECT_NEAR(a0.y, 0.1, 1e-9);
    for (int k = 0; k < t.pieces(); ++k) {
        const Vec2 q = t.evaluate_piece(k, 0.0, 0), e = t.evaluate_piece(k, 0.1, 0);
        ASSERT_NEAR(q.x, wp[k].x, 1e-9);
        ASSERT_NEAR(q.y, wp[k].y, 1e-9);
        ASSERT_NEAR(e.x, wp[k + 1].x, 1e-9);
        ASSERT_NEAR(e.y, wp[k + 1].y, 1e-9);
        if (k + 1 < t.pieces())
            for (int d = 1; d <= 4; ++d) {
                const Vec2 end = t.evaluate_piece(k, 0.1, d), begin = t.evaluate_piece(k + 1, 0.0, d);
                ASSERT_NEAR(end.x, begin.x, 1e-6 * (1 + std::abs(end.x))) << k << " " << d;
                ASSERT_NEAR(end.y, begin.y, 1e-6 * (1 + std::abs(end.y))) << k << " " << d;
            }
    }
    const Vec2 v_end = t.evaluate_piece(298, 0.1, 1), a_end = t.evaluate_piece(298, 0.1, 2);
    EXPECT_NEAR(std::hypot(v_end.x, v_end.y), 0.0, 1e-9);
    EXPECT_NEAR(std::hypot(a_end.x, a_end.y), 0.0, 1e-9);
}

}  // namespace coex

namespace coex {

// The warm start: a second plan of the same kind starts its ladder where the first one's
// feasible allocation was, so it tries fewer allocations and ends at about the same stretch.
TEST(Bernstein, AllocationsWhoseStartPointsLeaveTheFirstBoxAreRefusedBeforeAQp) {
    // One piece per box; the first box is 1 m high and the UGV starts 0.2 m below its top,
    // moving along it at 0.3 m/s and up at 0.1 m/s. The start constraints fix
    // c_2 = p0 + 2 v0 T / 6, above the box once the first piece lasts more than 6 s: those
    // stretched allocations are refused without a QP, and the trajectory found stays inside.
    BernsteinParams p;
    p.max_piece_duration_s = 0.0;
    p.refute_by_relaxation = false;  // skipped counts the relaxation's refusals too
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 4, 4}};
    const Vec2 start{0.5, 0.8}, v0{0.3, 0.1};
    const BernsteinResult r = plan_bernstein_trajectory(boxes, start, v0, {0, 0}, {3.5, 3.5}, p);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_GE(r.skipped, 1);
    EXPECT_LE(r.skipped, r.retries);
    for (const Vec2& c : r.control_points.front()) EXPECT_TRUE(boxes.front().contains(c, 1e-7)) << c.x << ", " << c.y;
    // At rest nothing is refused.
    const BernsteinResult rest = plan_bernstein_trajectory(boxes, start, {0, 0}, {0, 0}, {3.5, 3.5}, p);
    ASSERT_TRUE(rest.ok) << rest.failure;
    EXPECT_EQ(rest.skipped, 0);
}

TEST(Bernstein, WarmStartBeginsTheLadderAtTheLastFeasibleLevel) {
    BernsteinParams p;
    p.allocation_fraction = 3.0;  // levels 0 and 1 are infeasible
    const std::vector<Box> boxes{{0, 0, 4, 1}, {3, 0, 4, 4}};
    BernsteinWarmStart warm;
    const BernsteinResult cold = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p, &warm);
    ASSERT_TRUE(cold.ok) << cold.failure;
    ASSERT_GT(cold.stretch_level, 1.0);
    EXPECT_TRUE(warm.valid);
    EXPECT_EQ(warm.stretch_level, cold.stretch_level);
    const BernsteinResult again = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p, &warm);
    ASSERT_TRUE(again.ok) << again.failure;
    EXPECT_LT(again.attempts, cold.attempts);
    EXPECT_LE(again.stretch_level, cold.stretch_level);
    EXPECT_GT(again.stretch_level, cold.stretch_level - 1.0);
    // A warm start above what is needed still finds the short allocation: levels below it are
    // bisected down to one level under the start.
    BernsteinWarmStart high{true, cold.stretch_level + 0.5};
    const BernsteinResult from_high = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p, &high);
    ASSERT_TRUE(from_high.ok);
    EXPECT_LE(from_high.stretch_level, cold.stretch_level + 0.5);
    // The bisection below the start found a shorter allocation, so the start's own level was
    // never solved: one attempt per bisection step.
    ASSERT_LT(from_high.stretch_level, cold.stretch_level + 0.5);
    EXPECT_EQ(from_high.attempts, p.stretch_refinements);
    // A warm start too low for this corridor: the ladder climbs from it.
    p.allocation_fraction = 6.0;
    BernsteinWarmStart low{true, 0.0};
    const BernsteinResult climb = plan_bernstein_trajectory(boxes, {0.5, 0.5}, {0, 0}, {0, 0}, {3.5, 3.5}, p, &low);
    ASSERT_TRUE(climb.ok) << climb.failure;
    EXPECT_GT(low.stretch_level, cold.stretch_level);
}

}  // namespace coex
