#pragma once
// Registration of each coexplore sub-command (one file per command).
#include <CLI/CLI.hpp>

namespace coex::cli {

void register_world(CLI::App& app);
void register_info(CLI::App& app);
void register_render(CLI::App& app);
void register_observe(CLI::App& app);
void register_field(CLI::App& app);
void register_field_bench(CLI::App& app);
void register_uav_plan(CLI::App& app);
void register_traj(CLI::App& app);
void register_run(CLI::App& app);
void register_paper(CLI::App& app);
void register_params(CLI::App& app);

}  // namespace coex::cli
