#include "coexplore/ugv/corridor.hpp"

#include <algorithm>
#include <cmath>

namespace coex {

namespace {

struct CellBox {
    int x0, y0, x1, y1;  // inclusive
};

bool strip_free(const GridGeometry& g, const std::function<bool(int)>& free, int x0, int y0, int x1, int y1) {
    if (x0 < 0 || y0 < 0 || x1 >= g.width || y1 >= g.height) return false;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (!free(g.index(x, y))) return false;
    return true;
}

CellBox grow(const GridGeometry& g, const std::function<bool(int)>& free, Cell seed, int limit) {
    CellBox b{seed.x, seed.y, seed.x, seed.y};
    bool grew = true;
    while (grew) {
        grew = false;
        if (b.x1 - seed.x < limit && strip_free(g, free, b.x1 + 1, b.y0, b.x1 + 1, b.y1)) ++b.x1, grew = true;
        if (seed.x - b.x0 < limit && strip_free(g, free, b.x0 - 1, b.y0, b.x0 - 1, b.y1)) --b.x0, grew = true;
        if (b.y1 - seed.y < limit && strip_free(g, free, b.x0, b.y1 + 1, b.x1, b.y1 + 1)) ++b.y1, grew = true;
        if (seed.y - b.y0 < limit && strip_free(g, free, b.x0, b.y0 - 1, b.x1, b.y0 - 1)) --b.y0, grew = true;
    }
    return b;
}

Box to_metric(const GridGeometry& g, const CellBox& b) {
    return {g.origin_x_m + b.x0 * g.resolution_m, g.origin_y_m + b.y0 * g.resolution_m,
            g.origin_x_m + (b.x1 + 1) * g.resolution_m, g.origin_y_m + (b.y1 + 1) * g.resolution_m};
}

}  // namespace

std::vector<Box> build_corridor(const GridGeometry& g, const std::function<bool(int)>& free,
                                const std::vector<Vec2>& path, const CorridorParams& params) {
    std::vector<Box> boxes;
    if (path.empty()) return boxes;
    // Dense samples of the path.
    std::vector<Vec2> samples{path.front()};
    for (std::size_t k = 1; k < path.size(); ++k) {
        const double len = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / params.sample_step_m)));
        for (int s = 1; s <= n; ++s) {
            const double t = static_cast<double>(s) / n;
            samples.push_back({path[k - 1].x + t * (path[k].x - path[k - 1].x), path[k - 1].y + t * (path[k].y - path[k - 1].y)});
        }
    }
    for (const Vec2& p : samples) {
        const Cell c = g.cell_at(p);
        if (!g.contains(c) || !free(g.index(c))) return {};
    }
    const int limit = std::max(1, static_cast<int>(std::lround(params.max_half_size_m / g.resolution_m)));
    std::size_t k = 0;
    while (k < samples.size()) {
        // Seed at the last sample inside the previous box, so that consecutive boxes overlap.
        const std::size_t seed_index = boxes.empty() ? k : k - 1;
        Box box = to_metric(g, grow(g, free, g.cell_at(samples[seed_index]), limit));
        if (!box.contains(samples[k], -1e-9)) box = to_metric(g, grow(g, free, g.cell_at(samples[k]), limit));
        boxes.push_back(box);
        while (k < samples.size() && box.contains(samples[k], -1e-9)) ++k;
    }
    return boxes;
}

}  // namespace coex
