// coexplore observe (--env NAME [--seed N] | --map FILE [map options]) [--ugv X,Y] [--uav X,Y]
//                   --json FILE [--png FILE]
#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/report/map_render.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/util/error.hpp"

namespace coex::cli {

nlohmann::json frontier_lines_json(const FrontierMap& frontiers) {
    nlohmann::json lines = nlohmann::json::array();
    for (const FrontierLine& l : frontiers.lines())
        lines.push_back({{"type", l.type == FrontierType::A ? "A" : "B"},
                         {"cells", l.cells.size()},
                         {"length_m", l.length_m},
                         {"centroid", {l.centroid.x, l.centroid.y}}});
    return lines;
}

void register_observe(CLI::App& app) {
    struct Opts {
        SceneOptions scene;
        std::string ugv, uav, json, png;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("observe", "one observation from each given pose: belief map and frontiers");
    add_scene_options(cmd, o->scene, false);
    cmd->add_option("--ugv", o->ugv, "UGV position X,Y [m] (360-degree laser)");
    cmd->add_option("--uav", o->uav, "UAV position X,Y [m] (downward camera at 2 m)");
    cmd->add_option("--json", o->json, "output JSON")->required();
    cmd->add_option("--png", o->png, "output picture");
    cmd->callback([o] {
        Scene scene = load_scene(o->scene);
        if (o->ugv.empty() && o->uav.empty()) throw InputError("command line", 0, "give --ugv X,Y and/or --uav X,Y");
        std::optional<Vec2> ugv, uav;
        if (!o->ugv.empty()) check_pose(scene, *(ugv = parse_xy(o->ugv, "--ugv")), "--ugv");
        if (!o->uav.empty()) {
            uav = parse_xy(o->uav, "--uav");
            if (!scene.geometry().contains_point(*uav)) check_pose(scene, *uav, "--uav");
        }
        const World& world = *scene.world;
        std::size_t ugv_cells = 0, uav_cells = 0;
        if (ugv) {
            const Observation seen = LaserScanner().scan(world, *ugv);
            ugv_cells = seen.size();
            scene.belief.integrate(seen, Observer::Ugv);
        }
        const DepthCamera camera;
        if (uav) {
            const Observation seen = camera.capture(world, *uav);
            uav_cells = seen.size();
            scene.belief.integrate(seen, Observer::Uav);
        }
        FrontierMap frontiers;
        frontiers.recompute(scene.belief);
        const int observed = scene.belief.count(CellState::Free) + scene.belief.count(CellState::Occupied);
        write_json(o->json, {{"observed_cells", observed},
                             {"ugv_observed_cells", ugv_cells},
                             {"uav_observed_cells", uav_cells},
                             {"frontier_a_cells", frontiers.count(FrontierType::A)},
                             {"frontier_b_cells", frontiers.count(FrontierType::B)},
                             {"frontier_lines", frontier_lines_json(frontiers)}});
        if (!o->png.empty()) {
            Canvas canvas(scene.geometry(), default_pixels_per_cell(scene.geometry()));
            for (int i = 0; i < scene.geometry().size(); ++i) canvas.cell(i, {0.82, 0.82, 0.85});  // unknown
            paint_world(canvas, world, 0.3);
            paint_belief(canvas, scene.belief);
            paint_frontiers(canvas, frontiers);
            if (ugv) {
                canvas.circle(*ugv, LaserScanner().params().range_m, colours::kUgv, 1.5, false, 0.6);
                canvas.circle(*ugv, 0.3, colours::kUgv, 1.0, true);
            }
            if (uav) {
                const double hx = camera.params().footprint_x_m() / 2, hy = camera.params().footprint_y_m() / 2;
                canvas.box({uav->x - hx, uav->y - hy}, {uav->x + hx, uav->y + hy}, colours::kUav, 2.0);
                canvas.circle(*uav, 0.25, colours::kUav, 1.0, true);
            }
            canvas.write_png(o->png);
        }
    });
}

}  // namespace coex::cli
