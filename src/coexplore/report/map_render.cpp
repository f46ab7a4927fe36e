#include "coexplore/report/map_render.hpp"

#include <iterator>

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
    static constexpr Rgb kUgvs[] = {colours::kUgv, {0.05, 0.60, 0.85}, {0.35, 0.10, 0.75}, {0.05, 0.45, 0.45}};
    static constexpr Rgb kUavs[] = {colours::kUav, {0.95, 0.50, 0.05}, {0.80, 0.10, 0.60}, {0.55, 0.25, 0.05}};
    const int n = static_cast<int>(std::size(kUgvs));
    return (kind == VehicleKind::Ground ? kUgvs : kUavs)[((k % n) + n) % n];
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
