#include "coexplore/sensing/laser_preview.hpp"


#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

void preview_laser_view(const BeliefMap& belief, const std::vector<Vec2>& poses, const LaserPreviewParams& params,
                        std::vector<std::uint8_t>& seen) {
    const GridGeometry& g = belief.geometry();
    require(params.range_m > 0 && params.rays >= 1 && params.max_unknown_m >= 0, "preview_laser_view: bad parameters");
    require(seen.size() == static_cast<std::size_t>(g.size()), "preview_laser_view: one flag per cell expected");
    thread_local std::vector<Vec2> fan;  // ray_fan(params.rays), kept between calls of the same ray count
    if (static_cast<int>(fan.size()) != params.rays) fan = ray_fan(params.rays);
    // Locals in the loop (the walk gives cells of the grid only): the marks are bytes, which
    // may alias any member or vector but not a local.
    const CellState* states = belief.states().data();
    std::uint8_t* mark = seen.data();
    const double step_m = g.resolution_m, max_unknown_m = params.max_unknown_m;
    thread_local LaserDisk disk;
    for (const Vec2 p : poses) {
        disk.reset(g, p, params.range_m);
        for (int k = 0; k < params.rays; ++k) {
            double unknown_m = 0;
            walk_laser_ray(g, disk, fan[k], [&](int i) {
                const CellState s = states[i];
                if (s == CellState::Occupied || s == CellState::Outside) return false;
                if (s == CellState::Unknown && (unknown_m += step_m) > max_unknown_m) return false;
                mark[i] = 1;
                return true;
            });
        }
    }
}

}  // namespace coex
