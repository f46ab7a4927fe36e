// Full UAV plan on a 200 x 200 map mid-exploration (issue 4): primitive tree (650 primitives
// with the paper's 1 m/s^2 and 0.6 s, set below as when the README's figures were measured; the
// library's defaults are run's), gain / cost scoring, best primitive or global target.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_preview.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/team/far_from_ugv.hpp"
#include "coexplore/uav/uav_planner.hpp"

namespace {

using namespace coex;

// A belief map mid-exploration: laser and camera along the bottom of the fence world, and with
// `wide`, laser scans over the left half too (620 frontier cells against 283: the global
// selector scores every frontier cell).
BeliefMap fence_belief(const World& world, bool wide) {
    BeliefMap belief = BeliefMap::for_world(world);
    LaserScanner laser;
    DepthCamera camera;
    for (double x = 1.0; x < 12.0; x += 2.5) {
        belief.integrate(laser.scan(world, {x, 1.0}), Observer::Ugv);
        belief.integrate(camera.capture(world, {x, 3.0}), Observer::Uav);
    }
    if (wide)
        for (double y = 4.0; y < 19.0; y += 3.5)
            for (double x = 1.5; x < 10.0; x += 4.0)
                if (!world.is_obstacle(world.geometry().index(world.geometry().cell_at({x, y}))))
                    belief.integrate(laser.scan(world, {x, y}), Observer::Ugv);
    return belief;
}

// global_rate_factor: 0 is the paper's (the global selector runs only when no primitive gains);
// 3 is run's (and the library default), where the global selector runs on every plan.
// region_rate_targets: the team's global targets, which label the unknown regions on every plan.
void uav_whole_plan(benchmark::State& state, double global_rate_factor, bool wide, bool region_rate_targets = false, bool rectangle_gains = true) {
    const World world = generate_world("fence", 1);
    const BeliefMap belief = fence_belief(world, wide);
    FrontierMap frontiers;
    frontiers.recompute(belief);
    UavPlannerParams params;
    params.max_accel_mps2 = 1.0;  // the paper's primitives and weights
    params.tau_s = 0.6;
    params.w_u = 0.01;
    params.r_accel = 1.0;
    params.claim_unknown = false;
    params.airspace_free = world.airspace_free();
    params.global_rate_factor = global_rate_factor;
    params.region_rate_targets = region_rate_targets;
    params.rectangle_gains = rectangle_gains;
    UavPlanner planner(params);
    const UavState uav{{9.0, 3.0}, {0.4, 0.2}};
    UavPlan plan;
    for (auto _ : state) {
        plan = planner.plan(belief, frontiers, uav);
        benchmark::DoNotOptimize(plan.path.data());
    }
    state.counters["primitives"] = plan.primitives;
    state.counters["trimmed"] = plan.trimmed;
    state.counters["global"] = plan.selector == UavSelector::Global;
    state.counters["frontier_cells"] = static_cast<double>(frontiers.cells().size());
}

void BM_UavWholePlan(benchmark::State& state) { uav_whole_plan(state, 0.0, false); }
BENCHMARK(BM_UavWholePlan)->Unit(benchmark::kMillisecond);

// The same with the primitives' gains counted cell by cell (UavPlannerParams::rectangle_gains).
void BM_UavWholePlanCellByCell(benchmark::State& state) { uav_whole_plan(state, 0.0, false, false, false); }
BENCHMARK(BM_UavWholePlanCellByCell)->Unit(benchmark::kMillisecond);

void BM_UavWholePlanGlobalRateFactor3(benchmark::State& state) { uav_whole_plan(state, 3.0, false); }
BENCHMARK(BM_UavWholePlanGlobalRateFactor3)->Unit(benchmark::kMillisecond);

void BM_UavWholePlanGlobalRateFactor3WideMap(benchmark::State& state) { uav_whole_plan(state, 3.0, true); }
BENCHMARK(BM_UavWholePlanGlobalRateFactor3WideMap)->Unit(benchmark::kMillisecond);

void BM_UavWholePlanTeamRegionTargets(benchmark::State& state) { uav_whole_plan(state, 3.0, false, true); }
BENCHMARK(BM_UavWholePlanTeamRegionTargets)->Unit(benchmark::kMillisecond);

void BM_UavWholePlanTeamRegionTargetsWideMap(benchmark::State& state) { uav_whole_plan(state, 3.0, true, true); }
BENCHMARK(BM_UavWholePlanTeamRegionTargetsWideMap)->Unit(benchmark::kMillisecond);

// The team's laser preview before each UAV plan: 6 poses (outdoors, 3 m at 0.5 m/s), 240 rays
// of 6 m each, on the same map.
void BM_LaserPreviewSixPoses(benchmark::State& state) {
    const World world = generate_world("fence", 1);
    const BeliefMap belief = fence_belief(world, false);
    const std::vector<Vec2> poses{{9.0, 1.5}, {9.5, 1.6}, {10.0, 1.7}, {10.5, 1.8}, {11.0, 1.9}, {11.5, 2.0}};
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(belief.geometry().size()), 0);
    for (auto _ : state) {
        std::fill(seen.begin(), seen.end(), 0);
        preview_laser_view(belief, poses, LaserPreviewParams{}, seen);
        benchmark::DoNotOptimize(seen.data());
    }
    state.counters["cells"] = static_cast<double>(std::count(seen.begin(), seen.end(), 1));
}
BENCHMARK(BM_LaserPreviewSixPoses)->Unit(benchmark::kMillisecond);

// The team's far-from-UGV weights before each UAV plan: the UGV's driving distances over free
// and unknown cells, up to 8 m, on the same map (UGV at the bottom, 9 m from the left).
void BM_FarFromUgvWeights(benchmark::State& state) {
    const World world = generate_world("fence", 1);
    const BeliefMap belief = fence_belief(world, false);
    const GridGeometry& g = belief.geometry();
    FrontierMap frontiers;
    frontiers.recompute(belief);
    std::vector<std::uint8_t> drivable(static_cast<std::size_t>(g.size()), 0);
    for (int i = 0; i < g.size(); ++i) drivable[i] = belief.state(i) == CellState::Free || belief.state(i) == CellState::Unknown;
    std::vector<float> weights;
    for (auto _ : state) {
        far_from_ugv_weights(g, g.index(g.cell_at({9.0, 1.5})), [&](int i) { return drivable[i] != 0; }, frontiers, FarFromUgvParams{}, weights);
        benchmark::DoNotOptimize(weights.data());
    }
}
BENCHMARK(BM_FarFromUgvWeights)->Unit(benchmark::kMillisecond);

}  // namespace
