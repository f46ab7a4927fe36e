// Frontier detection on a 200 x 200 map mid-exploration (issue 2): full recompute and the
// incremental update after one laser scan.
#include <benchmark/benchmark.h>

#include <chrono>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"

namespace {

using namespace coex;

struct MidExploration {
    World world = generate_world("random", 1);
    BeliefMap belief = BeliefMap::for_world(world);
    LaserScanner laser;
    MidExploration() {
        for (double x = 1.0; x < 19.0; x += 3.0) belief.integrate(laser.scan(world, free_near({x, x * 0.6 + 1.0})), Observer::Ugv);
    }
    Vec2 free_near(Vec2 p) const {
        const GridGeometry& g = world.geometry();
        for (int r = 0; r < 50; ++r)
            for (int dx = -r; dx <= r; ++dx)
                for (int dy = -r; dy <= r; ++dy) {
                    const Cell c{g.cell_at(p).x + dx, g.cell_at(p).y + dy};
                    if (g.contains(c) && world.is_free(g.index(c))) return g.center(c);
                }
        return p;
    }
};

void BM_FrontierFullRecompute(benchmark::State& state) {
    MidExploration m;
    FrontierMap f;
    for (auto _ : state) {
        f.recompute(m.belief);
        benchmark::DoNotOptimize(f.lines().data());
    }
    state.counters["frontier_cells"] = static_cast<double>(f.cells().size());
}
BENCHMARK(BM_FrontierFullRecompute)->Unit(benchmark::kMillisecond);

void BM_FrontierIncrementalAfterOneScan(benchmark::State& state) {
    MidExploration m;
    const Observation scan = m.laser.scan(m.world, m.free_near({15.0, 6.0}));
    FrontierMap base;
    base.recompute(m.belief);
    std::size_t changed_cells = 0;
    for (auto _ : state) {
        // Copies are outside the measured time (manual timing of update() alone).
        BeliefMap belief = m.belief;
        FrontierMap f = base;
        const std::vector<int> changed = belief.integrate(scan, Observer::Ugv);
        changed_cells = changed.size();
        const auto t0 = std::chrono::steady_clock::now();
        f.update(belief, changed);
        benchmark::DoNotOptimize(f.lines().data());
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    state.counters["changed_cells"] = static_cast<double>(changed_cells);
}
BENCHMARK(BM_FrontierIncrementalAfterOneScan)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
