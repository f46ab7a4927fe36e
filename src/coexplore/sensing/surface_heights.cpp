#include "coexplore/sensing/surface_heights.hpp"

#include <algorithm>

namespace coex {

void expected_surface_heights(const BeliefMap& belief, float unseen_obstacle_m, std::vector<float>& out) {
    const GridGeometry& g = belief.geometry();
    out.assign(static_cast<std::size_t>(g.size()), 0.0f);
    auto occupied_height = [&](int i) { return belief.height_m(i) >= 0 ? belief.height_m(i) : unseen_obstacle_m; };
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const int i = g.index(x, y);
            const CellState s = belief.state(i);
            if (s == CellState::Occupied) {
                out[i] = occupied_height(i);
            } else if (s == CellState::Unknown) {
                float z = 0.0f;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        if (g.contains(x + dx, y + dy) && belief.state(g.index(x + dx, y + dy)) == CellState::Occupied)
                            z = std::max(z, occupied_height(g.index(x + dx, y + dy)));
                out[i] = z;
            }
        }
}

}  // namespace coex
