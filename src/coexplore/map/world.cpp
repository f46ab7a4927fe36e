#include "coexplore/map/world.hpp"

namespace coex {

World::World(GridGeometry geometry)
    : geometry_(geometry),
      obstacle_(static_cast<std::size_t>(geometry.size()), 0),
      height_m_(static_cast<std::size_t>(geometry.size()), 0.0f),
      explorable_(static_cast<std::size_t>(geometry.size()), 1) {
    require(geometry.width > 0 && geometry.height > 0, "World: grid must have positive size");
    require(geometry.resolution_m > 0.0, "World: resolution must be positive");
    start_ = geometry.center(Cell{0, 0});
}

void World::set_obstacle(int i, double height_m) {
    require(height_m >= 0.0, "World: obstacle height must be non-negative");
    obstacle_[checked(i)] = 1;
    height_m_[i] = static_cast<float>(height_m);
    explorable_[i] = 1;
}

void World::set_free(int i) {
    obstacle_[checked(i)] = 0;
    height_m_[i] = 0.0f;
    explorable_[i] = 1;
}

void World::set_outside(int i) {
    obstacle_[checked(i)] = 0;
    height_m_[i] = 0.0f;
    explorable_[i] = 0;
}

int World::explorable_count() const {
    int n = 0;
    for (unsigned char e : explorable_) n += e;
    return n;
}

int World::obstacle_count() const {
    int n = 0;
    for (unsigned char o : obstacle_) n += o;
    return n;
}

int World::hidden_obstacle_count() const {
    int hidden = 0;
    const auto& g = geometry_;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const int i = g.index(x, y);
            if (!obstacle_[i]) continue;
            bool seen = false;
            for (int k = 0; k < 8 && !seen; ++k) {
                const int nx = x + kDx8[k], ny = y + kDy8[k];
                seen = g.contains(nx, ny) && is_free(g.index(nx, ny));
            }
            if (!seen) ++hidden;
        }
    return hidden;
}

}  // namespace coex
