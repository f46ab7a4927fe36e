#include "coexplore/map/start_pose.hpp"

#include <cmath>
#include <limits>
#include <queue>

#include "coexplore/map/inflation.hpp"

namespace coex {

namespace {

std::vector<std::uint8_t> blocked_cells(const World& world) {
    const int n = world.geometry().size();
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) blocked[i] = !world.is_free(i);  // is_free: explorable and no obstacle
    return blocked;
}

}  // namespace

std::optional<StartChoice> choose_start(const World& world, double clearance_m) {
    const GridGeometry& g = world.geometry();
    std::vector<std::uint8_t> traversable = inflate(g, blocked_cells(world), clearance_m);
    for (std::uint8_t& c : traversable) c = !c;
    // Label the 4-connected regions; keep the largest (the first found wins a tie).
    std::vector<int> region(static_cast<std::size_t>(g.size()), -1);
    std::vector<int> stack;
    int regions = 0, best_region = -1, best_size = 0;
    for (int seed = 0; seed < g.size(); ++seed) {
        if (!traversable[seed] || region[seed] >= 0) continue;
        int size = 0;
        region[seed] = regions;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            ++size;
            const Cell c = g.cell_of_index(i);
            for (int k = 0; k < 4; ++k) {
                const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
                if (!g.contains(nx, ny)) continue;
                const int j = g.index(nx, ny);
                if (traversable[j] && region[j] < 0) {
                    region[j] = regions;
                    stack.push_back(j);
                }
            }
        }
        if (size > best_size) best_size = size, best_region = regions;
        ++regions;
    }
    if (best_region < 0) return std::nullopt;
    // In it, the cell nearest the lower-left corner (index order breaks ties: lowest y, then x).
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < g.size(); ++i) {
        if (region[i] != best_region) continue;
        const Cell c = g.cell_of_index(i);
        const double d2 = (c.x + 0.5) * (c.x + 0.5) + (c.y + 0.5) * (c.y + 0.5);
        if (d2 < best_d2) best_d2 = d2, best = i;
    }
    return StartChoice{g.center(best), best_size, regions};
}

std::vector<Vec2> spread_starts(const World& world, Vec2 first, int count, double clearance_m, double spacing_m) {
    const GridGeometry& g = world.geometry();
    std::vector<Vec2> out;
    if (count <= 0) return out;
    out.push_back(first);
    const Cell fc = g.cell_at(first);
    if (!g.contains(fc)) return out;
    std::vector<std::uint8_t> traversable = inflate(g, blocked_cells(world), clearance_m);
    for (std::uint8_t& c : traversable) c = !c;
    // Breadth-first from the first start over traversable cells: the nearest cells first.
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(g.size()), 0);
    std::queue<int> queue;
    queue.push(g.index(fc));
    seen[g.index(fc)] = 1;
    while (!queue.empty() && static_cast<int>(out.size()) < count) {
        const int i = queue.front();
        queue.pop();
        const Vec2 p = g.center(i);
        bool apart = traversable[i] != 0;
        for (const Vec2& q : out) apart = apart && std::hypot(p.x - q.x, p.y - q.y) >= spacing_m;
        if (apart) out.push_back(p);
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 4; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (!seen[j] && (traversable[j] || j == g.index(fc))) {
                seen[j] = 1;
                queue.push(j);
            }
        }
    }
    return out;
}

}  // namespace coex
