// coexplore world --env NAME [--seed N] --out PREFIX [--png FILE]
#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/map/ros_map.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/report/map_render.hpp"

namespace coex::cli {

void register_world(CLI::App& app) {
    struct Opts {
        std::string env, out, png, size;
        std::uint64_t seed = 1;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("world", "generate a paper environment and write it as a ROS map with heights");
    cmd->add_option("--env", o->env, "maze, fence, random or outdoor")->required();
    cmd->add_option("--seed", o->seed, "random seed")->capture_default_str();
    cmd->add_option("--out", o->out, "output prefix: writes PREFIX.yaml, PREFIX.pgm, PREFIX.height.pgm")->required();
    cmd->add_option("--png", o->png, "picture of the world");
    add_size_option(cmd, o->size);
    cmd->callback([o] {
        const World world = generate_world(o->env, o->seed, parse_world_size(o->size));
        save_ros_map(world, o->out);
        if (!o->png.empty()) {
            Canvas canvas(world.geometry(), default_pixels_per_cell(world.geometry()));
            paint_world(canvas, world);
            canvas.circle(world.start(), 0.3, colours::kUgv, 2.0, true);
            canvas.write_png(o->png);
        }
    });
}

}  // namespace coex::cli
