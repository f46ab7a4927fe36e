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
#include "coexplore/team/planner_params.hpp"
#include "coexplore/util/error.hpp"
#if COEX_HAVE_ROS
#include "coexplore_ros/run_bag.hpp"
#endif

namespace coex::cli {

namespace {
std::string fixed2(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}
}  // namespace

// More would be a swarm, which this coordinator (one planner per vehicle) is not made for.
constexpr int kMaxOfAKind = 16;

void register_run(CLI::App& app) {
    struct Opts {
        SceneOptions scene;
        std::string mode = "collab", planner = "paper", config, out, record_ugv_calls, bag;
        std::vector<std::string> ugv_starts, uav_starts;
        double time_limit = 0;
        int ugvs = 1, uavs = 1;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("run", "simulate an exploration: UGV alone, UAV alone or the team");
    add_scene_options(cmd, o->scene, false);
    cmd->add_option("--mode", o->mode, "collab, ugv or uav")->capture_default_str();
    cmd->add_option("--planner", o->planner, "paper or nearest (frontier baseline)")->capture_default_str();
    cmd->add_option("--config", o->config, "YAML parameters (default: configs/paper.yaml; every key: coexplore params)");
    cmd->add_option("--ugvs", o->ugvs, "UGVs in the team (mode ugv or collab)")->capture_default_str();
    cmd->add_option("--uavs", o->uavs, "UAVs in the team (mode uav or collab); the k-th flies k x team.uav_altitude_step_m higher")
        ->capture_default_str();
    cmd->add_option("--ugv-start", o->ugv_starts,
                    "UGV start X,Y [m], once per UGV in order (default: the map file's start:, else the free cell with room for the UGV "
                    "nearest the lower-left corner in the largest region it can drive in; generated worlds: their own start; further UGVs "
                    "beside the first)")
        ->take_all();
    cmd->add_option("--uav-start", o->uav_starts, "UAV start X,Y [m], once per UAV in order (default: where the UGV of its number starts, else the first's)")
        ->take_all();
    cmd->add_option("--time-limit", o->time_limit, "simulated seconds at most (overrides sim.time_limit_s)");
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--record-ugv-calls", o->record_ugv_calls,
                    "write every UGV planning call (belief, state, left-out cells) to this file, for bench_ugv_calls");
    cmd->add_option("--bag", o->bag,
                    "also write the run as a ROS 1 bag (belief, tf, odometry, trajectories, frontiers) for rosbag play / RViz / Foxglove");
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
        if (!(o->ugvs >= 0 && o->ugvs <= kMaxOfAKind)) throw InputError("--ugvs", 0, "expected 0 to " + std::to_string(kMaxOfAKind));
        if (!(o->uavs >= 0 && o->uavs <= kMaxOfAKind)) throw InputError("--uavs", 0, "expected 0 to " + std::to_string(kMaxOfAKind));
        options.ugvs = o->ugvs;
        options.uavs = o->uavs;
        for (const std::string& s : o->ugv_starts) options.ugv_starts.push_back(parse_xy(s, "--ugv-start"));
        for (const std::string& s : o->uav_starts) options.uav_starts.push_back(parse_xy(s, "--uav-start"));
        if (options.ugv_starts.empty() && scene.start_from_file) {
            options.ugv_starts.push_back(*scene.start_from_file);
            options.ugv_start_source = o->scene.map + " (its start:)";
        }
        if (options.ugv_starts.empty() && !o->scene.map.empty()) {
            // A map file without a start: choose one with room for the UGV's planning radius and
            // say where, since the map's own corner may be a pocket the UGV cannot leave.
            // Without the UGV, any free cell of the largest free region will do for the UAV.
            const double clearance = mode == TeamMode::UavOnly ? 0.0 : options.config.ugv.planning_radius_m();
            const std::optional<StartChoice> s = choose_start(world, clearance);
            if (!s)
                throw InputError(o->scene.map, 0, "no free cell with " + fixed2(clearance) +
                                                      " m of room for the UGV (radius plus safety margin): nowhere to start (give --ugv-start)");
            options.ugv_starts.push_back(s->position);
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
#if COEX_HAVE_ROS
        std::optional<ros1::RunBag> bag;
        if (!o->bag.empty()) {
            std::vector<double> z;
            const int ugvs = mode == TeamMode::UavOnly ? 0 : options.ugvs, uavs = mode == TeamMode::UgvOnly ? 0 : options.uavs;
            for (int k = 0; k < ugvs; ++k) z.push_back(0.0);
            for (int k = 0; k < uavs; ++k) z.push_back(aerial_config(options.config.uav, options.config.team, k).altitude_m);
            bag.emplace(o->bag, z, options.config.sim.time_step_s);
            options.on_frame = [&bag](const FrameRecord& f) { bag->frame(f); };
        }
#else
        if (!o->bag.empty()) throw InputError("--bag", 0, "this coexplore was built without ROS 1 (scripts/setup.sh installs it; then rebuild)");
#endif
        const RunResult r = run_exploration(world, options);
#if COEX_HAVE_ROS
        if (bag) bag->close();
#endif
        if (recorder) recorder->save(o->record_ugv_calls);
        if (options.on_progress) std::fprintf(stderr, "\n");
        write_run_outputs(o->out, world, r, mode, planner, o->scene.env.empty() ? 0 : o->scene.seed);
        if (r.end_reason == EndReason::Exhausted) {
            // Which vehicle was blocked by what, in one line.
            std::string why;
            const nlohmann::json blocked = blocked_json(r);
            for (const auto& [name, v] : blocked.items())
                why += (why.empty() ? "" : "; ") + name + ": " + (v["failure"].get<std::string>().empty() ? "at rest" : v["failure"].get<std::string>());
            std::cerr << "coexplore: " << to_string(r.end_reason) << " at t = " << fixed2(r.sim_time_s) << " s (" << why << ")\n";
        }
        std::cout << run_summary_json(r, mode, planner, o->scene.seed).dump() << "\n";
    });
}

}  // namespace coex::cli
