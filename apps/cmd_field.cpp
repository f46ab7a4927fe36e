// coexplore field (--env NAME [--seed N] | --map FILE | --belief FILE) --ugv X,Y
//                 [--order rowwise|spreading] [--solver auto|direct|multigrid|sor] --json FILE [--png FILE]
// coexplore field-bench --env NAME [--seed N] [--json FILE]
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/report/map_render.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sim/sim_config.hpp"
#include "coexplore/team/planner_params.hpp"
#include "coexplore/ugv/field_bench.hpp"
#include "coexplore/ugv/ugv_planner.hpp"
#include "coexplore/util/error.hpp"

namespace coex::cli {

namespace {

UpdateOrder parse_order(const std::string& s) {
    if (s == "rowwise") return UpdateOrder::RowWise;
    if (s == "spreading") return UpdateOrder::Spreading;
    throw InputError("--order", 0, "expected rowwise or spreading, got '" + s + "'");
}

nlohmann::json points_json(const std::vector<Vec2>& pts) {
    nlohmann::json a = nlohmann::json::array();
    for (const Vec2& p : pts) a.push_back({p.x, p.y});
    return a;
}

void draw_field(const UgvPlanner& planner, const BeliefMap& belief, const FrontierMap& frontiers, const UgvPlan& plan,
                const std::string& path) {
    const GridGeometry g = belief.geometry();
    Canvas canvas(g, default_pixels_per_cell(g));
    // Darkness = potential on a log scale (the field spans many orders of magnitude).
    auto solved = [&](int i) { return planner.field_kind(i) == FieldCellKind::Solved; };
    auto lnpsi = [&](int i) { return planner.field_log_psi(i); };
    double lo = 0.0, hi = -1e300;
    bool any = false;
    for (int i = 0; i < g.size(); ++i)
        if (solved(i) && std::isfinite(lnpsi(i))) {
            lo = any ? std::min(lo, lnpsi(i)) : lnpsi(i);
            hi = std::max(hi, lnpsi(i));
            any = true;
        }
    for (int i = 0; i < g.size(); ++i) {
        const CellState s = belief.state(i);
        if (s == CellState::Unknown || s == CellState::Outside) canvas.cell(i, {0.85, 0.85, 0.88});
        else if (s == CellState::Occupied) canvas.cell(i, {0.1, 0.1, 0.15});
        else if (!planner.traversable(i)) canvas.cell(i, {0.55, 0.55, 0.6});
        else if (solved(i)) {
            const double t = (any && std::isfinite(lnpsi(i)) && hi > lo) ? (lnpsi(i) - lo) / (hi - lo) : 0.0;
            const double v = 1.0 - 0.8 * t;
            canvas.cell(i, {v, v, v});
        }
    }
    paint_frontiers(canvas, frontiers);
    // Gradient of phi (descent direction) every 6 cells, from ln psi (a 0 neighbour counts as
    // 690 below the cell, about ln 1e-300).
    auto clamped = [&](int j, double at) { return std::max(lnpsi(j), at - 690.0); };
    for (int y = 3; y < g.height - 1; y += 6)
        for (int x = 3; x < g.width - 1; x += 6) {
            const int i = g.index(x, y);
            if (!solved(i) || !std::isfinite(lnpsi(i))) continue;
            const double v = lnpsi(i);
            const double gx = clamped(i + 1, v) - clamped(i - 1, v);
            const double gy = clamped(i + g.width, v) - clamped(i - g.width, v);
            const double n = std::hypot(gx, gy);
            if (!(n > 0) || !std::isfinite(n)) continue;
            const Vec2 c = g.center(i);
            canvas.segment(c, {c.x + 0.25 * gx / n, c.y + 0.25 * gy / n}, {0.8, 0.2, 0.2}, 1.0, 0.8);
        }
    for (const Box& b : plan.corridor) canvas.box({b.xmin, b.ymin}, {b.xmax, b.ymax}, colours::kCorridor, 1.5, 0.9);
    canvas.polyline(plan.descent_path, {0.2, 0.4, 1.0}, 2.0);
    canvas.polyline(plan.path, {0.9, 0.1, 0.1}, 2.0);
    if (!plan.descent_path.empty()) canvas.circle(plan.descent_path.front(), 0.3, colours::kUgv, 1.0, true);
    if (plan.reached_frontier) canvas.circle(plan.target, 0.15, {0.9, 0.1, 0.1}, 1.0, true);
    canvas.write_png(path);
}

}  // namespace

nlohmann::json ugv_plan_json(const UgvPlan& plan) {
    nlohmann::json boxes = nlohmann::json::array();
    for (const Box& b : plan.corridor) boxes.push_back({b.xmin, b.ymin, b.xmax, b.ymax});
    nlohmann::json j{{"iterations", plan.stats.field.iterations},
                     {"factor_nonzeros", plan.stats.direct.factor_nonzeros},
                     {"multigrid_iterations", plan.stats.field.multigrid_iterations},
                     {"cell_updates", plan.stats.field.cell_updates},
                     {"converged", plan.stats.field.converged},
                     {"reached_frontier", plan.reached_frontier},
                     {"path", points_json(plan.path)},
                     {"descent_path_cells", plan.descent_path.size()},
                     {"path_length_m", plan.path_length_m},
                     {"target", plan.reached_frontier ? nlohmann::json{plan.target.x, plan.target.y} : nlohmann::json()},
                     {"corridor", boxes},
                     {"ms", {{"setup", plan.stats.ms_setup}, {"field", plan.stats.ms_field}, {"path", plan.stats.ms_path},
                             {"corridor", plan.stats.ms_corridor}, {"total", plan.stats.ms_total}}}};
    if (!plan.reached_frontier) j["failure"] = to_string(plan.failure);
    return j;
}

void register_field(CLI::App& app) {
    struct Opts {
        SceneOptions scene;
        std::string ugv, order = "spreading", solver, json, png, config;
        double radius_m = 0;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("field", "harmonic field, descent path and corridor of the UGV planner");
    add_config_option(cmd, o->config);
    add_scene_options(cmd, o->scene, true);
    cmd->add_option("--ugv", o->ugv, "UGV position X,Y [m]")->required();
    cmd->add_option("--radius", o->radius_m, "obstacle inflation [m] (default: the configuration's ugv.radius_m + ugv.safety_margin_m, as `run` plans)");
    cmd->add_option("--order", o->order, "SOR update order: rowwise or spreading")->capture_default_str();
    cmd->add_option("--solver", o->solver, "direct (multifrontal nested dissection), auto (multigrid where it resolves the field, else direct), multigrid (a multigrid correction, then SOR) or sor (SOR alone); default: the configuration's ugv.field_solver");
    cmd->add_option("--json", o->json, "output JSON")->required();
    cmd->add_option("--png", o->png, "picture of the field, path and corridor");
    cmd->callback([o, cmd] {
        Scene scene = load_scene(o->scene);
        const SimConfig config = scene_config(o->config, scene);
        const Vec2 ugv = parse_xy(o->ugv, "--ugv");
        check_pose(scene, ugv, "--ugv");
        UgvPlannerParams params = ugv_planner_params(config.ugv);
        if (cmd->count("--radius")) {
            if (!(o->radius_m >= 0.0)) throw InputError("--radius", 0, "expected a non-negative radius in metres");
            params.radius_m = o->radius_m;
        }
        params.order = parse_order(o->order);
        if (cmd->count("--solver")) try {
                params.solver = parse_field_solver(o->solver);
            } catch (const InputError& e) {
                throw InputError("--solver", 0, e.what());
            }
        if (scene.world)
            scene.belief.integrate(LaserScanner(LaserParams{config.ugv.laser_range_m, config.ugv.laser_resolution_deg}).scan(*scene.world, ugv),
                                   Observer::Ugv);
        if (scene.belief.state(scene.geometry().index(scene.geometry().cell_at(ugv))) != CellState::Free)
            throw InputError("--ugv", 0, "the UGV must stand on a free cell of the belief map");
        FrontierMap frontiers;
        frontiers.recompute(scene.belief);
        UgvPlanner planner(params);
        const UgvPlan plan = planner.plan(scene.belief, frontiers, ugv);
        write_json(o->json, ugv_plan_json(plan));
        if (!o->png.empty()) draw_field(planner, scene.belief, frontiers, plan, o->png);
    });
}

void register_field_bench(CLI::App& app) {
    struct Opts {
        std::string env, json;
        std::uint64_t seed = 1;
        FieldParams field;
        double radius_m = SimConfig{}.ugv.planning_radius_m();  // the simulator's default
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("field-bench", "Table 2: SOR iterations with row-by-row and spreading order along a UGV exploration");
    cmd->add_option("--env", o->env, "maze, fence, random or outdoor")->required();
    cmd->add_option("--seed", o->seed, "world seed")->capture_default_str();
    cmd->add_option("--json", o->json, "output JSON");
    cmd->add_option("--omega", o->field.omega, "SOR relaxation parameter")->capture_default_str();
    cmd->add_option("--tolerance", o->field.relative_tolerance, "relative stopping tolerance")->capture_default_str();
    cmd->add_option("--radius", o->radius_m, "obstacle inflation [m]: the UGV's radius plus its safety margin, as the simulator plans")
        ->capture_default_str();
    cmd->callback([o] {
        const World world = generate_world(o->env, o->seed);
        if (!(o->radius_m >= 0.0)) throw InputError("--radius", 0, "expected a non-negative radius in metres");
        if (!(o->field.omega > 0 && o->field.omega < 2)) throw InputError("--omega", 0, "must be in (0, 2)");
        if (!(o->field.relative_tolerance > 0)) throw InputError("--tolerance", 0, "must be positive");
        UgvPlannerParams params;
        params.field = o->field;
        params.radius_m = o->radius_m;
        const FieldBenchResult r = run_field_bench(world, params);
        const nlohmann::json j = field_bench_json(r);
        std::cout << std::fixed << std::setprecision(2)
                  << "| environment | updates | row-by-row mean iterations | spreading mean iterations | reduction | multigrid: CG + sweeps | ms: spreading / multigrid |\n"
                  << "|---|---|---|---|---|---|---|\n"
                  << "| " << o->env << " | " << r.updates << " | " << r.rowwise_mean_iterations << " | "
                  << r.spreading_mean_iterations << " | " << r.reduction_percent << " % | " << r.multigrid_mean_cg_iterations << " + "
                  << r.multigrid_mean_sweeps << " | " << r.spreading_mean_ms << " / " << r.multigrid_mean_ms << " |\n";
        if (!o->json.empty()) write_json(o->json, j);
    });
}

}  // namespace coex::cli
