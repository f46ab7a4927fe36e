#include "coexplore/map/inflation.hpp"

#include <cmath>

#include "coexplore/map/span_fill.hpp"

namespace coex {

std::vector<Cell> disk_offsets(double radius_m, double resolution_m) {
    require(radius_m >= 0.0 && resolution_m > 0.0, "disk_offsets: bad radius or resolution");
    const int r = static_cast<int>(std::floor(radius_m / resolution_m + 1e-9));
    const double r2 = (radius_m / resolution_m) * (radius_m / resolution_m) + 1e-9;
    std::vector<Cell> offsets;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx)
            if (dx * dx + dy * dy <= r2) offsets.push_back({dx, dy});
    return offsets;
}

std::vector<std::uint8_t> inflate(const GridGeometry& g, const std::vector<std::uint8_t>& blocked, double radius_m) {
    require(static_cast<int>(blocked.size()) == g.size(), "inflate: mask size differs from the grid");
    const std::vector<Cell> disk = disk_offsets(radius_m, g.resolution_m);
    const int r = static_cast<int>(std::floor(radius_m / g.resolution_m + 1e-9));
    std::vector<std::uint8_t> out(blocked.size(), 0);
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            if (x < r || y < r || x >= g.width - r || y >= g.height - r) out[g.index(x, y)] = 1;
            if (!blocked[g.index(x, y)]) continue;
            for (const Cell& d : disk) {
                const int nx = x + d.x, ny = y + d.y;
                if (g.contains(nx, ny)) out[g.index(nx, ny)] = 1;
            }
        }
    return out;
}

std::vector<std::uint8_t> flood_fill(const GridGeometry& g, const std::vector<std::uint8_t>& passable, int start) {
    std::vector<std::uint8_t> reached(passable.size(), 0);
    std::vector<int> stack;
    span_fill(g, start, [&](int i, int, int) { return passable[i] && !reached[i]; }, [&](int i) { reached[i] = 1; }, stack);
    return reached;
}

}  // namespace coex
