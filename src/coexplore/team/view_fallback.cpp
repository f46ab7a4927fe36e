#include "coexplore/team/view_fallback.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coexplore/map/grid_dijkstra.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// The unknown cells a laser at p would reach on the belief (not dead), each once.
// fan: ray_fan(params.rays).
void promised_cells(const BeliefMap& belief, Vec2 p, const std::vector<std::uint8_t>& dead, const ViewParams& params, const std::vector<Vec2>& fan,
                    std::vector<int>& stamp, int generation, std::vector<int>& out) {
    const GridGeometry& g = belief.geometry();
    out.clear();
    for (int k = 0; k < params.rays; ++k) {
        double unknown_m = 0;
        walk_laser_ray(g, p, fan[k], params.laser_range_m, [&](int i) {
            const CellState s = belief.state(i);
            if (s == CellState::Occupied || s == CellState::Outside) return false;
            if (s != CellState::Unknown) return true;
            unknown_m += g.resolution_m;
            if (!dead[i] && stamp[i] != generation) {
                stamp[i] = generation;
                out.push_back(i);
            }
            return unknown_m < params.max_unknown_m;
        });
    }
}

// The octile distance [cells] of each cell to the nearest source: an unknown cell that
// is not dead and has a known free 4-neighbour, where every laser ray that sees unknown space
// enters it. A candidate farther than the laser's range from every source can promise nothing,
// so the candidates below are only those near one: else the nearest max_candidates by driving
// distance could all lie in known space, far from the unknown (a warehouse's aisles along the
// far side of a hall), and no view would be found while one exists. Two chamfer passes over
// the known box grown by a cell, where every source and every passable cell lies.
void near_unknown_distances(const BeliefMap& belief, const std::vector<std::uint8_t>& dead, std::vector<float>& dist) {
    const GridGeometry& g = belief.geometry();
    const GridBox kb = belief.known_box();
    dist.assign(static_cast<std::size_t>(g.size()), std::numeric_limits<float>::infinity());
    if (kb.empty()) return;
    const GridBox b{std::max(kb.x0 - 1, 0), std::max(kb.y0 - 1, 0), std::min(kb.x1 + 1, g.width), std::min(kb.y1 + 1, g.height)};
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) {
            const int i = g.index(x, y);
            if (belief.state(i) != CellState::Unknown || dead[i]) continue;
            for (int k = 0; k < 4; ++k) {
                const int nx = x + kDx4[k], ny = y + kDy4[k];
                if (g.contains(nx, ny) && belief.state(g.index(nx, ny)) == CellState::Free) {
                    dist[i] = 0.0f;
                    break;
                }
            }
        }
    constexpr float kDiagonal = 1.41421356f;
    auto relax = [&](int i, int x, int y, int dx, int dy, float w) {
        const int nx = x + dx, ny = y + dy;
        if (b.contains(nx, ny)) dist[i] = std::min(dist[i], dist[g.index(nx, ny)] + w);
    };
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) {
            const int i = g.index(x, y);
            relax(i, x, y, -1, 0, 1.0f);
            relax(i, x, y, 0, -1, 1.0f);
            relax(i, x, y, -1, -1, kDiagonal);
            relax(i, x, y, 1, -1, kDiagonal);
        }
    for (int y = b.y1 - 1; y >= b.y0; --y)
        for (int x = b.x1 - 1; x >= b.x0; --x) {
            const int i = g.index(x, y);
            relax(i, x, y, 1, 0, 1.0f);
            relax(i, x, y, 0, 1, 1.0f);
            relax(i, x, y, 1, 1, kDiagonal);
            relax(i, x, y, -1, 1, kDiagonal);
        }
}

}  // namespace

ViewChoice best_view(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable, const std::vector<std::uint8_t>& dead,
                     const ViewParams& params) {
    const GridGeometry& g = belief.geometry();
    require(static_cast<int>(passable.size()) == g.size() && static_cast<int>(dead.size()) == g.size(), "best_view: masks of the grid's size");
    require(params.rays > 0 && params.lattice_cells > 0 && params.max_candidates > 0, "best_view: bad parameters");
    ViewChoice best;
    if (start < 0 || start >= g.size()) return best;
    // Candidates in order of driving distance (the start may lie outside the configuration
    // space when an obstacle was seen late; it is passable for its own first step).
    std::vector<int> candidates;
    const double min_cells = params.min_distance_m / g.resolution_m;
    const double range_cells = params.laser_range_m / g.resolution_m;
    std::vector<float> near_unknown;
    near_unknown_distances(belief, dead, near_unknown);
    const GridDijkstra paths = grid_dijkstra_inline(
        g, start, [&](int j) { return j == start || passable[j] != 0; },
        [&](int i, double d) {
            const Cell c = g.cell_of_index(i);
            if (d >= min_cells && c.x % params.lattice_cells == 0 && c.y % params.lattice_cells == 0 && near_unknown[i] <= range_cells)
                candidates.push_back(i);
            return static_cast<int>(candidates.size()) < params.max_candidates;
        });
    std::vector<int> stamp(static_cast<std::size_t>(g.size()), 0), cells;
    const std::vector<Vec2> fan = ray_fan(params.rays);
    double best_score = 0;
    int generation = 0, chosen = -1;
    for (int i : candidates) {
        promised_cells(belief, g.center(i), dead, params, fan, stamp, ++generation, cells);
        if (static_cast<int>(cells.size()) < params.min_gain) continue;
        const double d_m = paths.distance_cells[i] * g.resolution_m;
        const double score = static_cast<double>(cells.size()) / (1.0 + d_m);
        if (score > best_score) {
            best_score = score;
            chosen = i;
            best.promised = cells;
            best.gain = static_cast<int>(cells.size());
            best.distance_m = d_m;
        }
    }
    if (chosen < 0) return best;
    for (int i = chosen; i >= 0; i = paths.parent[i]) best.cells.push_back(i);
    std::reverse(best.cells.begin(), best.cells.end());
    return best;
}

}  // namespace coex
