// coexplore info --map FILE [--map-resolution R] [--obstacle-height H]
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"

namespace coex::cli {

void register_info(CLI::App& app) {
    auto o = std::make_shared<SceneOptions>();
    auto* cmd = app.add_subcommand("info", "print the cell counts of a map file (at its own resolution) as JSON");
    cmd->add_option("--map", o->map, "map file: ROS .yaml or MovingAI .map")->required();
    cmd->add_option("--map-resolution", o->map_options.map_resolution_m, "metres per MovingAI character");
    cmd->add_option("--obstacle-height", o->map_options.obstacle_height_m, "height of obstacles from 2D maps [m]");
    cmd->callback([o] {
        const SourceGrid grid = load_source_grid(o->map, o->map_options);
        nlohmann::json j{{"width", grid.geometry.width},
                         {"height", grid.geometry.height},
                         {"resolution", grid.geometry.resolution_m},
                         {"origin", {grid.geometry.origin_x_m, grid.geometry.origin_y_m}},
                         {"free", grid.count(SourceCell::Free)},
                         {"occupied", grid.count(SourceCell::Occupied)},
                         {"unknown", grid.count(SourceCell::Unknown)},
                         {"has_heights", !grid.height_m.empty()}};
        std::cout << j.dump() << "\n";
    });
}

}  // namespace coex::cli
