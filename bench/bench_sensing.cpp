// The simulator's sensing on a generated maze (200 x 200 cells): one laser scan (720 rays of
// 6 m, LaserScanner::scan, once per sensor frame of each UGV) and the UGV's observable
// reference (ugv_observable, once per run: a scan from every pose of a 0.3 m cover).
// The scan's arguments: threads (1, or 2: a WorkerThread), and the untimed pause between scans
// in ms (0: scan after scan, the worker spinning; 3: the worker asleep at each scan, as between
// a run's sensor frames when nothing plans, and the caches cooler).
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>
#include <vector>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sim/observable_set.hpp"

namespace {

using namespace coex;

// Free positions spread over the maze, one per 2 m where the cell is free.
std::vector<Vec2> free_positions(const World& world) {
    std::vector<Vec2> out;
    const GridGeometry& g = world.geometry();
    for (double y = 1.0; y < 20.0; y += 2.0)
        for (double x = 1.0; x < 20.0; x += 2.0) {
            const Cell c = g.cell_at({x + 0.013, y + 0.027});
            if (g.contains(c) && world.is_free(g.index(c))) out.push_back({x + 0.013, y + 0.027});
        }
    return out;
}

void BM_LaserScanMaze(benchmark::State& state) {
    const World world = generate_world("maze", 101);
    const std::vector<Vec2> poses = free_positions(world);
    LaserScanner laser;
    WorkerThread worker;
    WorkerThread* second = state.range(0) == 2 ? &worker : nullptr;
    const auto pause = std::chrono::milliseconds(state.range(1));
    std::size_t k = 0, cells = 0, scans = 0;
    for (auto _ : state) {
        if (pause.count() > 0) {
            state.PauseTiming();
            std::this_thread::sleep_for(pause);
            state.ResumeTiming();
        }
        const Observation obs = laser.scan(world, poses[k++ % poses.size()], second);
        cells += obs.size();
        ++scans;
        benchmark::DoNotOptimize(obs.data());
    }
    state.counters["cells"] = static_cast<double>(cells) / static_cast<double>(scans);
}
BENCHMARK(BM_LaserScanMaze)->ArgsProduct({{1, 2}, {0, 3}})->Unit(benchmark::kMicrosecond);

void BM_UgvObservableMaze(benchmark::State& state) {
    const World world = generate_world("maze", 101);
    std::vector<std::uint8_t> seen;
    for (auto _ : state) {
        seen = ugv_observable(world, {world.start()}, UgvReach{});
        benchmark::DoNotOptimize(seen.data());
    }
    state.counters["cells"] = count_set(seen);
}
BENCHMARK(BM_UgvObservableMaze)->Unit(benchmark::kMillisecond);

}  // namespace
