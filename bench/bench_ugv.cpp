// UGV planning on a 200 x 200 map mid-exploration (issue 3): the field update after one laser
// scan (warm start; SOR in either order, and multigrid then SOR as the planner does), and the
// whole plan without trajectory optimisation.
#include <benchmark/benchmark.h>

#include <chrono>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/ugv/field_bench.hpp"
#include "coexplore/ugv/ugv_planner.hpp"

namespace {

using namespace coex;

// A UGV that has explored for a while: 12 replans of the field-bench loop on the random world.
// The scene of the README's figures: inflation by the 0.3 m body alone (run plans with 0.45 m,
// the library's default). The field update benchmarks need the iterative solvers' warm start
// (multigrid then SOR, the planner's solver until 1320c62); the direct solve leaves no iterate.
UgvPlannerParams paper_radius(FieldSolver solver = FieldSolver::Multigrid) {
    UgvPlannerParams p;
    p.radius_m = 0.3;
    p.solver = solver;
    return p;
}

struct MidExploration {
    World world = generate_world("random", 1);
    BeliefMap belief = BeliefMap::for_world(world);
    FrontierMap frontiers;
    LaserScanner laser;
    UgvPlanner planner;
    Vec2 ugv = world.start();
    Observation next_scan;
    explicit MidExploration(FieldSolver solver = FieldSolver::Multigrid) : planner(paper_radius(solver)) {
        frontiers.recompute(belief);
        for (int k = 0; k < 12; ++k) {
            frontiers.update(belief, belief.integrate(laser.scan(world, ugv), Observer::Ugv));
            const UgvPlan plan = planner.plan(belief, frontiers, ugv);
            if (!plan.reached_frontier) break;
            ugv = advance_along(plan.path, 1.5);
        }
        next_scan = laser.scan(world, ugv);
    }
};

void BM_UgvFieldUpdateAfterOneScan(benchmark::State& state, UpdateOrder order, bool multigrid) {
    MidExploration m;
    BeliefMap belief = m.belief;
    FrontierMap frontiers = m.frontiers;
    frontiers.update(belief, belief.integrate(m.next_scan, Observer::Ugv));
    m.planner.prepare(belief, frontiers, m.ugv);
    const HarmonicField start = m.planner.field();
    FieldSolveStats s;
    HarmonicField f;
    for (auto _ : state) {
        f = start;  // assignment keeps the buffers of the previous iteration, like a planner that persists
        const auto t0 = std::chrono::steady_clock::now();
        s = multigrid ? f.solve_multigrid(order) : f.solve(order);
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    state.counters["iterations"] = s.iterations;
    state.counters["cell_updates"] = static_cast<double>(s.cell_updates);
    state.counters["cg_iterations"] = s.multigrid_iterations;
}
BENCHMARK_CAPTURE(BM_UgvFieldUpdateAfterOneScan, spreading, UpdateOrder::Spreading, false)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UgvFieldUpdateAfterOneScan, rowwise, UpdateOrder::RowWise, false)->UseManualTime()->Unit(benchmark::kMillisecond);
// What the planner runs: multigrid-preconditioned CG, then spreading-order SOR.
BENCHMARK_CAPTURE(BM_UgvFieldUpdateAfterOneScan, multigrid_then_spreading, UpdateOrder::Spreading, true)->UseManualTime()->Unit(benchmark::kMillisecond);

// solver: Multigrid (the planner's until 1320c62), Direct (`run`'s since; its fronts kept from
// the 12 plans before).
void BM_UgvWholePlan(benchmark::State& state, FieldSolver solver) {
    MidExploration m(solver);
    BeliefMap belief = m.belief;
    FrontierMap frontiers = m.frontiers;
    frontiers.update(belief, belief.integrate(m.next_scan, Observer::Ugv));
    UgvPlanner planner{paper_radius(solver)};
    for (auto _ : state) {
        planner = m.planner;  // the warm state before this scan (assignment keeps the buffers, as in a run)
        const auto t0 = std::chrono::steady_clock::now();
        const UgvPlan plan = planner.plan(belief, frontiers, m.ugv);
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        benchmark::DoNotOptimize(plan.path.data());
    }
}
BENCHMARK_CAPTURE(BM_UgvWholePlan, multigrid, FieldSolver::Multigrid)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UgvWholePlan, direct, FieldSolver::Direct)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
