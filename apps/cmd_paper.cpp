// coexplore paper [--seeds K] [--envs maze,fence,random,outdoor] [--config FILE] --out DIR
// The paper's Sec. 6: every environment x mode x seed (plus the team with the nearest-frontier
// baseline), Table 1, Table 2, progress curves (Fig. 7) and trajectory pictures (Figs. 5/6).
#include <cairo.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/report/plot.hpp"
#include "coexplore/report/run_report.hpp"
#include "coexplore/sim/simulator.hpp"
#include "coexplore/ugv/field_bench.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex::cli {

namespace {

struct PaperRow {  // the published figures (shared/reference README)
    double t_ugv, t_uav, t_team, eta, uav_ms, ugv_ms;
};
const std::map<std::string, PaperRow> kPaperTable1{{"maze", {366.25, 448.75, 139.50, 1.45, 27.3, 21.5}},
                                                    {"fence", {278.75, 448.75, 178.00, 0.97, 28.5, 23.9}},
                                                    {"random", {146.80, 401.50, 119.75, 0.90, 28.9, 17.4}},
                                                    {"outdoor", {94, 191, 59, 1.07, 73.9, 45.0}}};
const std::map<std::string, std::array<double, 3>> kPaperTable2{
    {"maze", {268.837, 250.068, 6.98}}, {"fence", {347.648, 331.658, 4.60}}, {"random", {396.084, 365.863, 7.63}}};

struct Job {
    std::string env;
    std::uint64_t seed;
    TeamMode mode;
    PlannerKind planner;
    RunResult result;
};

struct Stat {
    double mean = 0, spread = 0;  // spread: half the range over seeds
    bool valid = false;
};

Stat stat(const std::vector<double>& v) {
    Stat s;
    if (v.empty()) return s;
    double lo = v[0], hi = v[0], sum = 0;
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x), sum += x;
    s.mean = sum / static_cast<double>(v.size());
    s.spread = (hi - lo) / 2;
    s.valid = true;
    return s;
}

std::string fmt(const Stat& s, int precision = 1) {
    if (!s.valid) return "n/a";
    std::ostringstream o;
    o << std::fixed << std::setprecision(precision) << s.mean << " ± " << s.spread;
    return o.str();
}

std::string num(double x, int precision = 2) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(precision) << x;
    return o.str();
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

// Places the panel pictures side by side.
void compose(const std::vector<std::string>& panels, const std::string& out) {
    std::vector<cairo_surface_t*> images;
    int width = 0, height = 0;
    for (const std::string& p : panels) {
        cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
        if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) throw InputError(p, 0, "cannot read the panel picture");
        width += cairo_image_surface_get_width(s);
        height = std::max(height, cairo_image_surface_get_height(s));
        images.push_back(s);
    }
    cairo_surface_t* target = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
    cairo_t* cr = cairo_create(target);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    int x = 0;
    for (cairo_surface_t* s : images) {
        cairo_set_source_surface(cr, s, x, 0);
        cairo_paint(cr);
        x += cairo_image_surface_get_width(s);
        cairo_surface_destroy(s);
    }
    std::string bytes;
    cairo_surface_write_to_png_stream(target, append, &bytes);
    cairo_destroy(cr);
    cairo_surface_destroy(target);
    write_file_atomically(out, bytes);
}

}  // namespace

void register_paper(CLI::App& app) {
    struct Opts {
        int seeds = 3;
        std::string envs = "maze,fence,random,outdoor", config, out;
        int jobs = 2;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("paper", "reproduce the paper's Table 1, Table 2 and Figs. 5-7");
    cmd->add_option("--seeds", o->seeds, "seeds per environment")->capture_default_str();
    cmd->add_option("--envs", o->envs, "comma-separated environments")->capture_default_str();
    cmd->add_option("--config", o->config, "YAML parameters (default: the paper's)");
    cmd->add_option("--jobs", o->jobs, "runs in parallel")->capture_default_str();
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->callback([o] {
        if (o->seeds < 1) throw InputError("--seeds", 0, "must be at least 1");
        if (o->jobs < 1) throw InputError("--jobs", 0, "must be at least 1");
        std::vector<std::string> envs;
        std::stringstream ss(o->envs);
        for (std::string e; std::getline(ss, e, ',');) {
            (void)generate_world(e, 1);  // validates the name
            envs.push_back(e);
        }
        SimConfig base = load_config_option(o->config);
        base.sim.stop_progress = std::min(base.sim.stop_progress, 0.95);  // T95 is the measure
        std::error_code ec;
        std::filesystem::create_directories(o->out, ec);
        if (ec) throw InputError(o->out, 0, "cannot create the output folder: " + ec.message());

        std::vector<Job> jobs;
        for (const std::string& env : envs)
            for (int s = 1; s <= o->seeds; ++s) {
                for (TeamMode m : {TeamMode::Collab, TeamMode::UgvOnly, TeamMode::UavOnly})
                    jobs.push_back({env, static_cast<std::uint64_t>(s), m, PlannerKind::Paper, {}});
                jobs.push_back({env, static_cast<std::uint64_t>(s), TeamMode::Collab, PlannerKind::Nearest, {}});
            }
        const auto t0 = std::chrono::steady_clock::now();
        std::atomic<std::size_t> next{0};
        std::mutex print;
        auto worker = [&] {
            for (std::size_t k; (k = next++) < jobs.size();) {
                Job& j = jobs[k];
                const World world = generate_world(j.env, j.seed);
                RunOptions options;
                options.mode = j.mode;
                options.planner = j.planner;
                options.config = base.for_world(j.env);
                j.result = run_exploration(world, options);
                std::lock_guard<std::mutex> lock(print);
                std::cerr << "paper: " << j.env << " seed " << j.seed << " " << to_string(j.mode) << " (" << to_string(j.planner)
                          << "): T95 " << (j.result.t95_s ? num(*j.result.t95_s, 1) + " s" : std::string("not reached")) << "\n";
            }
        };
        std::vector<std::thread> threads;
        for (int t = 0; t < o->jobs; ++t) threads.emplace_back(worker);
        for (std::thread& t : threads) t.join();

        // Field-bench (Table 2) for the environments of the paper's Table 2, with the obstacle
        // inflation the simulator's UGV plans with.
        std::map<std::string, std::vector<FieldBenchResult>> bench;
        UgvPlannerParams bench_planner;
        bench_planner.radius_m = SimConfig{}.ugv.planning_radius_m();
        for (const std::string& env : envs)
            if (kPaperTable2.count(env))
                for (int s = 1; s <= o->seeds; ++s) bench[env].push_back(run_field_bench(generate_world(env, static_cast<std::uint64_t>(s)), bench_planner));
        const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        nlohmann::json results = nlohmann::json::array();
        for (const Job& j : jobs) results.push_back(run_summary_json(j.result, j.mode, j.planner, j.seed));
        std::ostringstream md, csv, eta_by_seed;
        md << "# Table 1: time to 95 % explored (s), collaborative efficiency, planning times (ms)\n\n"
           << "Means over " << o->seeds << " seeds ± half the range. In brackets: the paper's figures.\n\n"
           << "| environment | T95 UGV | T95 UAV | T95 team | eta_col | UAV plan | UGV plan | T95 team, nearest frontier | team vs nearest | collisions |\n"
           << "|---|---|---|---|---|---|---|---|---|---|\n";
        csv << "environment,t95_ugv_mean,t95_ugv_spread,t95_uav_mean,t95_uav_spread,t95_team_mean,t95_team_spread,eta_col_mean,eta_col_spread,"
               "uav_plan_ms,ugv_plan_ms,t95_team_nearest_mean,team_vs_nearest_percent,collisions,paper_t95_ugv,paper_t95_uav,paper_t95_team,paper_eta_col\n";
        for (const std::string& env : envs) {
            std::vector<double> tu, ta, tt, tn, eta, ms_uav, ms_ugv;
            int collisions = 0;
            for (int s = 1; s <= o->seeds; ++s) {
                std::map<std::string, const RunResult*> by;
                for (const Job& j : jobs)
                    if (j.env == env && j.seed == static_cast<std::uint64_t>(s)) {
                        by[std::string(to_string(j.mode)) + "/" + to_string(j.planner)] = &j.result;
                        collisions += static_cast<int>(j.result.collisions.size());
                    }
                const RunResult *team = by["collab/paper"], *ugv = by["ugv/paper"], *uav = by["uav/paper"], *near = by["collab/nearest"];
                if (ugv->t95_s) tu.push_back(*ugv->t95_s);
                if (uav->t95_s) ta.push_back(*uav->t95_s);
                if (team->t95_s) tt.push_back(*team->t95_s);
                if (near->t95_s) tn.push_back(*near->t95_s);
                if (team->t95_s && ugv->t95_s && uav->t95_s) eta.push_back((1 / *team->t95_s) / (1 / *ugv->t95_s + 1 / *uav->t95_s));
                for (const RunResult* r : {team, ugv, uav}) {
                    const auto mean = [](const std::vector<double>& v) {
                        double sum = 0;
                        for (double x : v) sum += x;
                        return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
                    };
                    const VehicleLog* uav_log = r->first(VehicleKind::Aerial);
                    const VehicleLog* ugv_log = r->first(VehicleKind::Ground);
                    if (uav_log && !uav_log->planning.ms.empty()) ms_uav.push_back(mean(uav_log->planning.ms));
                    if (ugv_log && !ugv_log->planning.ms.empty()) ms_ugv.push_back(mean(ugv_log->planning.ms));
                }
            }
            eta_by_seed << "- " << env << ":";
            for (std::size_t k = 0; k < eta.size(); ++k) eta_by_seed << (k ? " /" : "") << " " << num(eta[k], 3);
            eta_by_seed << (static_cast<int>(eta.size()) < o->seeds ? " (a run never reached 95 %)\n" : "\n");
            const PaperRow& p = kPaperTable1.at(env);
            const Stat team = stat(tt), nearest = stat(tn);
            const std::string vs = team.valid && nearest.valid ? num(100.0 * (1.0 - team.mean / nearest.mean), 1) + " % faster" : "n/a";
            md << "| " << env << " | " << fmt(stat(tu)) << " (" << p.t_ugv << ") | " << fmt(stat(ta)) << " (" << p.t_uav << ") | "
               << fmt(team) << " (" << p.t_team << ") | " << fmt(stat(eta), 3) << " (" << p.eta << ") | " << fmt(stat(ms_uav), 2)
               << " (" << p.uav_ms << ") | " << fmt(stat(ms_ugv), 2) << " (" << p.ugv_ms << ") | " << fmt(nearest) << " | " << vs
               << " | " << collisions << " |\n";
            csv << env << "," << stat(tu).mean << "," << stat(tu).spread << "," << stat(ta).mean << "," << stat(ta).spread << ","
                << team.mean << "," << team.spread << "," << stat(eta).mean << "," << stat(eta).spread << "," << stat(ms_uav).mean << ","
                << stat(ms_ugv).mean << "," << nearest.mean << "," << (team.valid && nearest.valid ? 100.0 * (1.0 - team.mean / nearest.mean) : 0.0)
                << "," << collisions << "," << p.t_ugv << "," << p.t_uav << "," << p.t_team << "," << p.eta << "\n";

            // Fig. 7: progress against time (seed 1), and Figs. 5/6: trajectories of each mode.
            std::vector<PlotSeries> series;
            std::vector<std::string> panels;
            for (const Job& j : jobs) {
                if (j.env != env || j.seed != 1 || j.planner != PlannerKind::Paper) continue;
                PlotSeries ps;
                ps.label = j.mode == TeamMode::Collab ? "team" : (j.mode == TeamMode::UgvOnly ? "UGV alone" : "UAV alone");
                ps.colour = j.mode == TeamMode::Collab ? Rgb{0.1, 0.6, 0.2} : (j.mode == TeamMode::UgvOnly ? Rgb{0.1, 0.25, 0.85} : Rgb{0.85, 0.1, 0.1});
                for (const ProgressSample& s : j.result.progress) {
                    ps.x.push_back(s.t_s);
                    ps.y.push_back(100 * s.total);
                }
                series.push_back(ps);
                const std::string panel = o->out + "/traj_" + env + "_" + to_string(j.mode) + ".png";
                draw_trajectories(generate_world(env, 1), j.result, panel,
                                  ps.label + ": T95 " + (j.result.t95_s ? num(*j.result.t95_s, 1) + " s" : std::string("not reached")));
                panels.push_back(panel);
            }
            write_line_plot(o->out + "/progress_" + env + ".png", env + ": explored area against time (seed 1)", "time [s]",
                            "explored [%]", series, 100.0);
            compose(panels, o->out + "/traj_" + env + ".png");
        }
        std::ostringstream md2, csv2;
        md2 << "# Table 2: SOR iterations per field update, row by row vs spreading order\n\n"
            << "UGV exploring alone (coexplore field-bench), means over " << o->seeds << " seeds. In brackets: the paper.\n\n"
            << "The last column: the planner's solve, multigrid-preconditioned CG iterations + spreading-order SOR sweeps after it.\n\n"
            << "| environment | updates | row-by-row | spreading | reduction | multigrid: CG + sweeps |\n|---|---|---|---|---|---|\n";
        csv2 << "environment,updates,rowwise_mean_iterations,spreading_mean_iterations,reduction_percent,paper_rowwise,paper_spreading,paper_reduction_percent,"
                "multigrid_mean_cg_iterations,multigrid_mean_sweeps\n";
        for (const auto& [env, runs] : bench) {
            std::vector<double> row, spread, red, upd, cg, mg_sweeps;
            for (const FieldBenchResult& r : runs) {
                row.push_back(r.rowwise_mean_iterations), spread.push_back(r.spreading_mean_iterations), red.push_back(r.reduction_percent),
                    upd.push_back(r.updates);
                cg.push_back(r.multigrid_mean_cg_iterations), mg_sweeps.push_back(r.multigrid_mean_sweeps);
            }
            const auto& p = kPaperTable2.at(env);
            md2 << "| " << env << " | " << fmt(stat(upd), 0) << " | " << fmt(stat(row)) << " (" << p[0] << ") | " << fmt(stat(spread)) << " ("
                << p[1] << ") | " << fmt(stat(red)) << " % (" << p[2] << " %) | " << num(stat(cg).mean, 1) << " + "
                << num(stat(mg_sweeps).mean, 1) << " |\n";
            csv2 << env << "," << stat(upd).mean << "," << stat(row).mean << "," << stat(spread).mean << "," << stat(red).mean << "," << p[0]
                 << "," << p[1] << "," << p[2] << "," << stat(cg).mean << "," << stat(mg_sweeps).mean << "\n";
        }
        md << "\neta_col per seed (seeds 1, 2, ...):\n" << eta_by_seed.str();
        md << "\nWall-clock time of the whole experiment: " << num(wall_s, 1) << " s with " << o->jobs << " parallel runs.\n";
        write_file_atomically(o->out + "/table1.md", md.str());
        write_file_atomically(o->out + "/table1.csv", csv.str());
        write_file_atomically(o->out + "/table2.md", md2.str());
        write_file_atomically(o->out + "/table2.csv", csv2.str());
        write_file_atomically(o->out + "/results.json", results.dump(2) + "\n");
        std::cout << md.str() << "\n" << md2.str();
    });
}

}  // namespace coex::cli
