#pragma once
// The experiment of the paper's Table 2: a UGV explores a world alone, driving along its
// descent paths; at every replanning the same field update is solved from the same warm start
// with the row-by-row and the spreading order, and the iterations are compared; a third copy is
// solved the way the planner does (multigrid correction, then spreading-order SOR).
#include <nlohmann/json.hpp>

#include "coexplore/map/world.hpp"
#include "coexplore/ugv/ugv_planner.hpp"

namespace coex {

struct FieldBenchResult {
    int updates = 0;
    double rowwise_mean_iterations = 0, spreading_mean_iterations = 0, reduction_percent = 0;
    double rowwise_mean_cell_updates = 0, spreading_mean_cell_updates = 0;
    double multigrid_mean_cg_iterations = 0, multigrid_mean_sweeps = 0;  ///< solve_multigrid: CG, then SOR sweeps
    double spreading_mean_ms = 0, multigrid_mean_ms = 0;  ///< wall-clock per solve (timing fields)
    double final_progress = 0;
    std::string stop_reason;   ///< why the exploration ended early, empty when it finished
    /// Largest relative difference of the row-by-row and of the multigrid field from the
    /// spreading-order field, over all updates and cells. The relative update rule bounds the last
    /// change, not the error, which reaches ~1e-3 after SOR alone (the multigrid field is closer
    /// to the exact one).
    double rowwise_max_difference = 0, multigrid_max_difference = 0;
    bool fields_agree = true;  ///< both differences at most 1e-2: the same field up to the stopping rule
};

struct FieldBenchParams {
    int max_updates = 150;
    double drive_m = 1.5;  ///< distance driven along each path before the next scan
};

FieldBenchResult run_field_bench(const World& world, const UgvPlannerParams& planner, const FieldBenchParams& bench = {});
nlohmann::json field_bench_json(const FieldBenchResult& r);

/// Moves along a polyline by a distance; returns the point reached.
Vec2 advance_along(const std::vector<Vec2>& path, double distance_m);

}  // namespace coex
