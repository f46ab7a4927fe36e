// Full UAV plan on a 200 x 200 map mid-exploration (issue 4): primitive tree (650 primitives
// with the defaults), gain / cost scoring, best primitive or global target.
#include <benchmark/benchmark.h>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/uav/uav_planner.hpp"

namespace {

using namespace coex;

void BM_UavWholePlan(benchmark::State& state) {
    const World world = generate_world("fence", 1);
    BeliefMap belief = BeliefMap::for_world(world);
    LaserScanner laser;
    DepthCamera camera;
    for (double x = 1.0; x < 12.0; x += 2.5) {
        belief.integrate(laser.scan(world, {x, 1.0}), Observer::Ugv);
        belief.integrate(camera.capture(world, {x, 3.0}), Observer::Uav);
    }
    FrontierMap frontiers;
    frontiers.recompute(belief);
    UavPlannerParams params;
    params.airspace_free = world.airspace_free();
    UavPlanner planner(params);
    const UavState uav{{9.0, 3.0}, {0.4, 0.2}};
    UavPlan plan;
    for (auto _ : state) {
        plan = planner.plan(belief, frontiers, uav);
        benchmark::DoNotOptimize(plan.path.data());
    }
    state.counters["primitives"] = plan.primitives;
    state.counters["trimmed"] = plan.trimmed;
    state.counters["global"] = plan.selector == "global";
}
BENCHMARK(BM_UavWholePlan)->Unit(benchmark::kMillisecond);

}  // namespace
