#pragma once
// What a simulated run leaves behind: summary.json, progress.csv, trajectories.png (the paper's
// Figs. 5/6: UAV red, UGV blue over the final map) and final_map.png.
#include <nlohmann/json.hpp>

#include <string>

#include "coexplore/sim/simulator.hpp"

namespace coex {

/// mean, median, p95, max, count of a list of milliseconds.
nlohmann::json timing_stats(const std::vector<double>& ms);

nlohmann::json run_summary_json(const RunResult& r, TeamMode mode, PlannerKind planner, std::uint64_t seed);
/// summary.json `observable`: the cells of the reference (sim/observable_set.hpp) for the team
/// and for each kind it has; `coverage`: the observed fractions of those at the end.
nlohmann::json observable_json(const RunResult& r);
nlohmann::json coverage_json(const RunResult& r);
/// For a run that ended with EndReason::Exhausted (summary.json `blocked`): per vehicle what its
/// last planning call failed on ("" when it succeeded), when and where.
nlohmann::json blocked_json(const RunResult& r);

/// Writes the four files into dir (created if missing); files are written atomically.
void write_run_outputs(const std::string& dir, const World& world, const RunResult& r, TeamMode mode, PlannerKind planner,
                       std::uint64_t seed);

/// The final belief map with the vehicles' tracks (UAV red, UGV blue).
void draw_trajectories(const World& world, const RunResult& r, const std::string& png, const std::string& title);

}  // namespace coex
