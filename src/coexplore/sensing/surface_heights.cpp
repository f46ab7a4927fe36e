#include "coexplore/sensing/surface_heights.hpp"

#include <algorithm>

namespace coex {

float expected_surface_height(const BeliefMap& belief, int i, float unseen_obstacle_m) {
    auto occupied_height = [&](int j) { return belief.height_m(j) >= 0 ? belief.height_m(j) : unseen_obstacle_m; };
    const CellState s = belief.state(i);
    if (s == CellState::Occupied) return occupied_height(i);
    if (s != CellState::Unknown) return 0.0f;
    const GridGeometry& g = belief.geometry();
    const Cell c = g.cell_of_index(i);
    float z = 0.0f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (g.contains(c.x + dx, c.y + dy) && belief.state(g.index(c.x + dx, c.y + dy)) == CellState::Occupied)
                z = std::max(z, occupied_height(g.index(c.x + dx, c.y + dy)));
    return z;
}

void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, std::vector<float>& out) {
    expected_surface_heights(belief, unseen_obstacle_m, GridBox::all(belief.geometry()), out);
}

void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, const GridBox& window, std::vector<float>& out) {
    out.resize(static_cast<std::size_t>(belief.geometry().size()));
    expected_surface_heights(belief, unseen_obstacle_m, window, out.data());
}

void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, const GridBox& window, float* out) {
    const GridGeometry& g = belief.geometry();
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x) out[g.index(x, y)] = expected_surface_height(belief, g.index(x, y), unseen_obstacle_m);
}

}  // namespace coex
