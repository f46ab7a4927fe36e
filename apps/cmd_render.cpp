// coexplore render --map FILE [map options] --out FILE.png
#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/report/map_render.hpp"

namespace coex::cli {

void register_render(CLI::App& app) {
    struct Opts {
        SceneOptions scene;
        std::string out;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("render", "draw a map file or a generated world as PNG");
    add_scene_options(cmd, o->scene, false);
    cmd->add_option("--out", o->out, "output PNG")->required();
    cmd->callback([o] {
        const Scene scene = load_scene(o->scene);
        Canvas canvas(scene.geometry(), default_pixels_per_cell(scene.geometry()));
        paint_world(canvas, *scene.world);
        canvas.write_png(o->out);
    });
}

}  // namespace coex::cli
