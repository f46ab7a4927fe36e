#include "coexplore/report/map_render.hpp"

#include <array>

#include <algorithm>

namespace coex {

namespace {
Rgb obstacle_shade(double height_m) {
    const double t = std::clamp(height_m / 2.0, 0.0, 1.0);
    const double v = 0.65 - 0.5 * t;
    return {v, v, v + 0.03};
}
}  // namespace

Rgb vehicle_colour(VehicleKind kind, int k) {
    static const std::array<Rgb, 4> ugvs{colours::kUgv, Rgb{0.05, 0.60, 0.85}, Rgb{0.35, 0.10, 0.75}, Rgb{0.05, 0.45, 0.45}};
    static const std::array<Rgb, 4> uavs{colours::kUav, Rgb{0.95, 0.50, 0.05}, Rgb{0.80, 0.10, 0.60}, Rgb{0.55, 0.25, 0.05}};
    const std::size_t j = static_cast<std::size_t>(k < 0 ? 0 : k) % ugvs.size();
    return kind == VehicleKind::Ground ? ugvs[j] : uavs[j];
}

int default_pixels_per_cell(const GridGeometry& g) { return std::clamp(800 / std::max(g.width, g.height), 1, 16); }

void paint_world(Canvas& canvas, const World& world, double alpha) {
    for (int i = 0; i < world.geometry().size(); ++i) {
        if (!world.explorable(i)) canvas.cell(i, {0.80, 0.84, 0.90}, alpha);
        else if (world.is_obstacle(i)) canvas.cell(i, obstacle_shade(world.height_m(i)), alpha);
    }
}

void paint_belief(Canvas& canvas, const BeliefMap& belief) {
    for (int i = 0; i < belief.geometry().size(); ++i) {
        switch (belief.state(i)) {
            case CellState::Free: canvas.cell(i, {1, 1, 1}); break;
            case CellState::Occupied:
                canvas.cell(i, belief.height_m(i) >= 0 ? obstacle_shade(belief.height_m(i)) : Rgb{0.15, 0.18, 0.25});
                break;
            default: break;
        }
    }
}

void paint_frontiers(Canvas& canvas, const FrontierMap& frontiers) {
    for (int i : frontiers.cells())
        canvas.cell(i, frontiers.type(i) == FrontierType::A ? colours::kFrontierA : colours::kFrontierB);
}

}  // namespace coex
