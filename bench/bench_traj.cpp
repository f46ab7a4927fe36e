// Trajectory generation (issue 5): the Bernstein corridor trajectory for a 10-box corridor and the
// minimum-jerk trajectory through 10 waypoints.
#include <benchmark/benchmark.h>

#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/minimum_jerk.hpp"

namespace {

using namespace coex;

// A staircase of 10 overlapping boxes, 0.8 m wide, legs of 2 m.
std::vector<Box> staircase() {
    std::vector<Box> boxes;
    double x = 0, y = 0;
    for (int k = 0; k < 10; ++k) {
        if (k % 2 == 0) {
            boxes.push_back({x, y, x + 2.0, y + 0.8});
            x += 1.2;
        } else {
            boxes.push_back({x, y, x + 0.8, y + 2.0});
            y += 1.2;
        }
    }
    return boxes;
}

void BM_BernsteinTenBoxCorridor(benchmark::State& state) {
    const std::vector<Box> boxes = staircase();
    const Box& last = boxes.back();
    const Vec2 goal = last.center();
    BernsteinParams p;  // one piece per box, the allocation at 0.6 of the limits (as measured in the README)
    p.allocation_fraction = 0.6;
    p.max_piece_duration_s = 0.0;
    BernsteinResult r;
    for (auto _ : state) {
        r = plan_bernstein_trajectory(boxes, {0.4, 0.4}, {0.2, 0.0}, {0, 0}, goal, p);
        benchmark::DoNotOptimize(r.trajectory.duration());
    }
    if (!r.ok) state.SkipWithError(r.failure.c_str());
    state.counters["retries"] = r.retries;
}
BENCHMARK(BM_BernsteinTenBoxCorridor)->Unit(benchmark::kMillisecond);

// The simulator's setting (ugv.max_piece_duration_s = 1): pieces of at most 1 s, a larger QP.
void BM_BernsteinTenBoxCorridorSplitPieces(benchmark::State& state) {
    const std::vector<Box> boxes = staircase();
    const Box& last = boxes.back();
    const Vec2 goal = last.center();
    BernsteinParams p;
    p.allocation_fraction = 0.6;  // as measured in the README
    p.max_piece_duration_s = 1.0;
    BernsteinResult r;
    for (auto _ : state) {
        r = plan_bernstein_trajectory(boxes, {0.4, 0.4}, {0.2, 0.0}, {0, 0}, goal, p);
        benchmark::DoNotOptimize(r.trajectory.duration());
    }
    if (!r.ok) state.SkipWithError(r.failure.c_str());
    state.counters["retries"] = r.retries;
    state.counters["pieces"] = r.trajectory.pieces();
}
BENCHMARK(BM_BernsteinTenBoxCorridorSplitPieces)->Unit(benchmark::kMillisecond);

void BM_MinimumJerkTenWaypoints(benchmark::State& state) {
    std::vector<Vec2> wp;
    for (int k = 0; k < 10; ++k) wp.push_back({0.8 * k, (k % 3) * 0.5});
    MinimumJerkParams mp;
    mp.allocation_fraction = 0.7;  // as measured in the README
    MinimumJerkResult r;
    for (auto _ : state) {
        r = plan_minimum_jerk(wp, {0.3, 0.0}, {0, 0}, mp);
        benchmark::DoNotOptimize(r.trajectory.duration());
    }
    if (!r.ok) state.SkipWithError(r.failure.c_str());
    state.counters["scalings"] = r.scalings;
}
BENCHMARK(BM_MinimumJerkTenWaypoints)->Unit(benchmark::kMicrosecond);

// The fixed-duration solve alone on a grid route of N cells 0.1 m apart (the UAV's last global
// fallback flies through every cell of its route).
void BM_MinimumJerkGridRoute(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    std::vector<Vec2> wp;
    for (int k = 0; k < n; ++k) wp.push_back({0.1 * k, (k / 7) % 2 == 0 ? 0.0 : 0.1});
    const std::vector<double> durations(wp.size() - 1, 0.1);
    for (auto _ : state) {
        const PiecewisePolynomial t = minimum_jerk_for_durations(wp, durations, {0.0, 0.0}, {0, 0});
        benchmark::DoNotOptimize(t.duration());
    }
}
BENCHMARK(BM_MinimumJerkGridRoute)->Arg(10)->Arg(40)->Arg(300)->Unit(benchmark::kMicrosecond);

}  // namespace
