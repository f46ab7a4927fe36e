// coexplore uav-plan (--env NAME [--seed N] | --map FILE | --belief FILE) --uav X,Y [--vel VX,VY]
//                    [--observe-ugv X,Y] --json FILE [--png FILE]
#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/report/map_render.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/team/planner_params.hpp"
#include "coexplore/uav/uav_planner.hpp"

namespace coex::cli {

namespace {

void draw_tree(const BeliefMap& belief, const FrontierMap& frontiers, const UavPlan& plan, const UavPlannerParams& params,
               const std::string& path) {
    const GridGeometry& g = belief.geometry();
    Canvas canvas(g, default_pixels_per_cell(g));
    for (int i = 0; i < g.size(); ++i)
        if (belief.state(i) == CellState::Unknown) canvas.cell(i, {0.85, 0.85, 0.88});
    paint_belief(canvas, belief);
    paint_frontiers(canvas, frontiers);
    // The primitive tree: trimmed primitives faint, survivors blue, the chosen path red.
    for (const Primitive& p : plan.tree) {
        std::vector<Vec2> pts;
        for (int k = 0; k <= 8; ++k) pts.push_back(propagate(p.start, p.accel, params.tau_s * k / 8).p);
        const bool trimmed = p.trimmed != TrimReason::None;
        canvas.polyline(pts, trimmed ? Rgb{0.6, 0.6, 0.6} : Rgb{0.2, 0.4, 0.9}, trimmed ? 0.6 : 1.0, trimmed ? 0.35 : 0.8);
    }
    std::vector<Vec2> chosen;
    for (const TimedWaypoint& w : plan.path) chosen.push_back(w.p);
    canvas.polyline(chosen, colours::kUav, 3.0);
    if (!chosen.empty()) canvas.circle(chosen.front(), 0.2, colours::kUav, 1.0, true);
    if (plan.ok) canvas.circle(plan.target, 0.12, {0.1, 0.1, 0.1}, 1.0, true);
    canvas.write_png(path);
}

}  // namespace

void register_uav_plan(CLI::App& app) {
    struct Opts {
        SceneOptions scene;
        std::string uav, vel = "0,0", ugv, json, png, config;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("uav-plan", "motion-primitive tree, gain / cost scoring and global target of the UAV planner (the UAV alone)");
    add_config_option(cmd, o->config);
    add_scene_options(cmd, o->scene, true);
    cmd->add_option("--uav", o->uav, "UAV position X,Y [m]")->required();
    cmd->add_option("--vel", o->vel, "UAV velocity VX,VY [m/s]")->capture_default_str();
    cmd->add_option("--observe-ugv", o->ugv, "also take one UGV laser scan from X,Y");
    cmd->add_option("--json", o->json, "output JSON")->required();
    cmd->add_option("--png", o->png, "picture of the primitive tree");
    cmd->callback([o] {
        Scene scene = load_scene(o->scene);
        const SimConfig config = scene_config(o->config, scene);
        const Vec2 uav = parse_xy(o->uav, "--uav");
        if (!scene.geometry().contains_point(uav)) check_pose(scene, uav, "--uav");
        const Vec2 vel = parse_xy(o->vel, "--vel");
        // As `run` plans for the UAV alone.
        const UavPlannerParams params = uav_planner_params(config.uav, config.team, false, scene.airspace_free);
        if (scene.world) {
            if (!o->ugv.empty()) {
                const Vec2 ugv = parse_xy(o->ugv, "--observe-ugv");
                check_pose(scene, ugv, "--observe-ugv");
                scene.belief.integrate(LaserScanner(LaserParams{config.ugv.laser_range_m, config.ugv.laser_resolution_deg}).scan(*scene.world, ugv),
                                       Observer::Ugv);
            }
            scene.belief.integrate(DepthCamera(params.camera).capture(*scene.world, uav), Observer::Uav);
        }
        FrontierMap frontiers;
        frontiers.recompute(scene.belief);
        UavPlanner planner(params);
        const UavPlan plan = planner.plan(scene.belief, frontiers, UavState{uav, vel});
        nlohmann::json path = nlohmann::json::array(), times = nlohmann::json::array();
        for (const TimedWaypoint& w : plan.path) {
            path.push_back({w.p.x, w.p.y});
            times.push_back(w.t);
        }
        nlohmann::json j{{"primitives", plan.primitives}, {"trimmed", plan.trimmed}, {"selector", to_string(plan.selector)},
                         {"score", plan.score},           {"info_gain", plan.info_gain}, {"cost", plan.cost},
                         {"path", path},                  {"times", times},             {"ok", plan.ok},
                         {"ms", plan.ms}};
        if (plan.ok) j["target"] = {plan.target.x, plan.target.y};
        else j["failure"] = to_string(plan.failure);
        write_json(o->json, j);
        if (!o->png.empty()) draw_tree(scene.belief, frontiers, plan, params, o->png);
    });
}

}  // namespace coex::cli
