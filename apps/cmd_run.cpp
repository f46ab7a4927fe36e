// coexplore run (--env NAME [--seed N] | --map FILE [map options]) [--mode collab|ugv|uav]
//               [--planner paper|nearest] [--config FILE] [--time-limit S] --out DIR
#include <filesystem>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/map/start_pose.hpp"
#include "coexplore/report/run_report.hpp"
#include "coexplore/sim/simulator.hpp"
#include "coexplore/util/error.hpp"

namespace coex::cli {

namespace {
std::string fixed2(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}
}  // namespace

SimConfig load_config_option(const std::string& path) {
    return path.empty() ? SimConfig{} : load_sim_config(path);
}

void register_run(CLI::App& app) {
    struct Opts {
        SceneOptions scene;
        std::string mode = "collab", planner = "paper", config, out, record_ugv_calls, ugv_start, uav_start;
        double time_limit = 0;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("run", "simulate an exploration: UGV alone, UAV alone or the team");
    add_scene_options(cmd, o->scene, false);
    cmd->add_option("--mode", o->mode, "collab, ugv or uav")->capture_default_str();
    cmd->add_option("--planner", o->planner, "paper or nearest (frontier baseline)")->capture_default_str();
    cmd->add_option("--config", o->config, "YAML parameters (default: configs/paper.yaml; every key: coexplore params)");
    cmd->add_option("--ugv-start", o->ugv_start,
                    "UGV start X,Y [m] (default: the map file's start:, else the free cell with room for the UGV nearest the "
                    "lower-left corner in the largest region it can drive in; generated worlds: their own start)");
    cmd->add_option("--uav-start", o->uav_start, "UAV start X,Y [m] (default: the UGV's start)");
    cmd->add_option("--time-limit", o->time_limit, "simulated seconds at most (overrides sim.time_limit_s)");
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--record-ugv-calls", o->record_ugv_calls,
                    "write every UGV planning call (belief, state, left-out cells) to this file, for bench_ugv_calls");
    cmd->callback([o] {
        const TeamMode mode = parse_team_mode(o->mode);
        const PlannerKind planner = parse_planner_kind(o->planner);
        SimConfig config = load_config_option(o->config);
        if (o->time_limit != 0) {
            if (!(o->time_limit > 0)) throw InputError("--time-limit", 0, "must be positive");
            config.sim.time_limit_s = o->time_limit;
        }
        const Scene scene = load_scene(o->scene);
        const World& world = *scene.world;
        RunOptions options;
        options.mode = mode;
        options.planner = planner;
        options.config = config.for_world(world.name());
        validate(options.config, o->config.empty() ? "default configuration" : o->config);
        if (!o->ugv_start.empty()) options.ugv_start = parse_xy(o->ugv_start, "--ugv-start");
        if (!o->uav_start.empty()) options.uav_start = parse_xy(o->uav_start, "--uav-start");
        if (!options.ugv_start && scene.start_from_file) options.ugv_start = scene.start_from_file;
        if (!options.ugv_start && !o->scene.map.empty()) {
            // A map file without a start: choose one with room for the UGV's planning radius and
            // say where, since the map's own corner may be a pocket the UGV cannot leave.
            // Without the UGV, any free cell of the largest free region will do for the UAV.
            const double clearance = mode == TeamMode::UavOnly ? 0.0 : options.config.ugv.planning_radius_m();
            const std::optional<StartChoice> s = choose_start(world, clearance);
            if (!s)
                throw InputError(o->scene.map, 0, "no free cell with " + fixed2(clearance) +
                                                      " m of room for the UGV (radius plus safety margin): nowhere to start (give --ugv-start)");
            options.ugv_start = s->position;
            std::cerr << "coexplore: start " << fixed2(s->position.x) << "," << fixed2(s->position.y) << ": the free cell"
                      << (clearance > 0 ? " with " + fixed2(clearance) + " m of room" : std::string()) << " nearest the lower-left corner, in the largest of "
                      << s->regions << (clearance > 0 ? " regions the UGV can drive in (" : " free regions (") << s->region_cells << " cells)\n";
        }
        if (isatty(STDERR_FILENO)) {
            options.on_progress = [](double t, double progress) {
                const int filled = static_cast<int>(progress * 40);
                std::fprintf(stderr, "\r[%-40s] %5.1f %%  t = %6.1f s", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                             100 * progress, t);
            };
        }
        std::optional<UgvCallWriter> recorder;
        if (!o->record_ugv_calls.empty()) {
            // Refused before the run rather than after it.
            const std::filesystem::path parent = std::filesystem::path(o->record_ugv_calls).parent_path();
            if (!parent.empty() && !std::filesystem::is_directory(parent))
                throw InputError(o->record_ugv_calls, 0, "cannot write: folder " + parent.string() + " does not exist");
            const UgvConfig& u = options.config.ugv;
            recorder.emplace(world.geometry(), UgvCallParams{u.planning_radius_m(), u.max_speed_mps, u.max_accel_mps2, u.allocation_fraction,
                                                             u.max_piece_duration_s});
            options.record_ugv_calls = &*recorder;
        }
        const RunResult r = run_exploration(world, options);
        if (recorder) recorder->save(o->record_ugv_calls);
        if (options.on_progress) std::fprintf(stderr, "\n");
        write_run_outputs(o->out, world, r, mode, planner, o->scene.env.empty() ? 0 : o->scene.seed);
        std::cout << run_summary_json(r, mode, planner, o->scene.seed).dump() << "\n";
    });
}

}  // namespace coex::cli
