#include "coexplore/ugv/field_bench.hpp"

#include <chrono>
#include <cmath>

#include "coexplore/sensing/laser_scanner.hpp"

namespace coex {

Vec2 advance_along(const std::vector<Vec2>& path, double distance_m) {
    if (path.empty()) return {};
    double left = distance_m;
    for (std::size_t k = 1; k < path.size(); ++k) {
        const double len = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
        if (len >= left && len > 0) {
            const double t = left / len;
            return {path[k - 1].x + t * (path[k].x - path[k - 1].x), path[k - 1].y + t * (path[k].y - path[k - 1].y)};
        }
        left -= len;
    }
    return path.back();
}

FieldBenchResult run_field_bench(const World& world, const UgvPlannerParams& params, const FieldBenchParams& bench) {
    FieldBenchResult r;
    BeliefMap belief = BeliefMap::for_world(world);
    FrontierMap frontiers;
    frontiers.recompute(belief);
    LaserScanner laser;
    UgvPlanner planner(params);
    Vec2 ugv = world.start();
    const double explorable = world.explorable_count();
    double sum_row = 0, sum_spread = 0, cells_row = 0, cells_spread = 0, sum_cg = 0, sum_mg_sweeps = 0, ms_spread = 0, ms_mg = 0;
    HarmonicField rowwise, multigrid;
    for (int update = 0; update < bench.max_updates; ++update) {
        frontiers.update(belief, belief.integrate(laser.scan(world, ugv), Observer::Ugv));
        r.final_progress = (belief.count(CellState::Free) + belief.count(CellState::Occupied)) / explorable;
        if (r.final_progress >= 0.95 || frontiers.count(FrontierType::A) == 0) break;
        planner.prepare(belief, frontiers, ugv);
        rowwise = planner.field();  // the same warm start for all three (assignment keeps the buffers)
        multigrid = planner.field();
        const FieldSolveStats row = rowwise.solve(UpdateOrder::RowWise);
        auto t0 = std::chrono::steady_clock::now();
        const FieldSolveStats mg = multigrid.solve_multigrid(UpdateOrder::Spreading);
        ms_mg += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        t0 = std::chrono::steady_clock::now();
        const FieldSolveStats spread = planner.field().solve(UpdateOrder::Spreading);
        ms_spread += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ++r.updates;
        sum_row += row.iterations;
        sum_spread += spread.iterations;
        cells_row += static_cast<double>(row.cell_updates);
        cells_spread += static_cast<double>(spread.cell_updates);
        sum_cg += mg.multigrid_iterations;
        sum_mg_sweeps += mg.iterations;
        auto difference = [](double a, double b) { return std::max(a, b) > 1e-200 ? std::abs(a - b) / std::max(a, b) : 0.0; };
        for (int i = 0; i < world.geometry().size(); ++i) {
            r.rowwise_max_difference = std::max(r.rowwise_max_difference, difference(rowwise.psi(i), planner.field().psi(i)));
            r.multigrid_max_difference = std::max(r.multigrid_max_difference, difference(multigrid.psi(i), planner.field().psi(i)));
        }
        const UgvPlan plan = planner.extract_plan(frontiers, ugv);
        if (!plan.reached_frontier) {
            r.stop_reason = to_string(plan.failure);
            break;
        }
        ugv = advance_along(plan.path, bench.drive_m);
    }
    r.fields_agree = r.rowwise_max_difference <= 1e-2 && r.multigrid_max_difference <= 1e-2;
    if (r.updates > 0) {
        r.rowwise_mean_iterations = sum_row / r.updates;
        r.spreading_mean_iterations = sum_spread / r.updates;
        r.rowwise_mean_cell_updates = cells_row / r.updates;
        r.spreading_mean_cell_updates = cells_spread / r.updates;
        r.reduction_percent = 100.0 * (1.0 - r.spreading_mean_iterations / r.rowwise_mean_iterations);
        r.multigrid_mean_cg_iterations = sum_cg / r.updates;
        r.multigrid_mean_sweeps = sum_mg_sweeps / r.updates;
        r.spreading_mean_ms = ms_spread / r.updates;
        r.multigrid_mean_ms = ms_mg / r.updates;
    }
    return r;
}

nlohmann::json field_bench_json(const FieldBenchResult& r) {
    return {{"updates", r.updates},
            {"rowwise_mean_iterations", r.rowwise_mean_iterations},
            {"spreading_mean_iterations", r.spreading_mean_iterations},
            {"reduction_percent", r.reduction_percent},
            {"rowwise_mean_cell_updates", r.rowwise_mean_cell_updates},
            {"spreading_mean_cell_updates", r.spreading_mean_cell_updates},
            {"multigrid_mean_cg_iterations", r.multigrid_mean_cg_iterations},
            {"multigrid_mean_sweeps", r.multigrid_mean_sweeps},
            {"spreading_mean_ms", r.spreading_mean_ms},
            {"multigrid_mean_ms", r.multigrid_mean_ms},
            {"rowwise_max_difference", r.rowwise_max_difference},
            {"multigrid_max_difference", r.multigrid_max_difference},
            {"fields_agree", r.fields_agree},
            {"final_progress", r.final_progress},
            {"stop_reason", r.stop_reason}};
}

}  // namespace coex
