// coexplore info --map FILE [--map-resolution R] [--obstacle-height H] [--resolution R] [--unknown RULE]
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"

namespace coex::cli {

void register_info(CLI::App& app) {
    auto o = std::make_shared<SceneOptions>();
    auto* cmd = app.add_subcommand("info", "print the cell counts of a map file (at its own resolution) and of its ground truth (at the planning resolution) as JSON");
    cmd->add_option("--map", o->map, "map file: ROS .yaml or MovingAI .map")->required();
    cmd->add_option("--map-resolution", o->map_options.map_resolution_m, "metres per MovingAI character");
    cmd->add_option("--obstacle-height", o->map_options.obstacle_height_m, "height of obstacles from 2D maps [m]");
    cmd->add_option("--resolution", o->map_options.planning_resolution_m, "planning grid resolution of the ground truth [m/cell]");
    cmd->add_option("--unknown", o->unknown, "what unknown cells are in the ground truth: auto, free, occupied or outside");
    cmd->callback([o] {
        MapOptions options = o->map_options;
        if (!o->unknown.empty()) options.unknown = parse_unknown_cells(o->unknown, "--unknown");
        const SourceGrid grid = load_source_grid(o->map, options);
        const World world = world_from_source(grid, options);
        int free = 0;
        for (int i = 0; i < world.geometry().size(); ++i) free += world.is_free(i) ? 1 : 0;
        nlohmann::json j{{"width", grid.geometry.width},
                         {"height", grid.geometry.height},
                         {"resolution", grid.geometry.resolution_m},
                         {"origin", {grid.geometry.origin_x_m, grid.geometry.origin_y_m}},
                         {"free", grid.count(SourceCell::Free)},
                         {"occupied", grid.count(SourceCell::Occupied)},
                         {"unknown", grid.count(SourceCell::Unknown)},
                         {"has_heights", !grid.height_m.empty()},
                         // The ground truth at the planning resolution, unknown cells settled.
                         {"ground_truth",
                          {{"width", world.geometry().width},
                           {"height", world.geometry().height},
                           {"resolution", world.geometry().resolution_m},
                           {"unknown", to_string(unknown_rule(grid, options))},
                           {"free", free},
                           {"obstacle", world.obstacle_count()},
                           {"outside", world.geometry().size() - world.explorable_count()}}}};
        std::cout << j.dump() << "\n";
    });
}

}  // namespace coex::cli
