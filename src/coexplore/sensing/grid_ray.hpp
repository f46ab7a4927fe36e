#pragma once
// Cell-by-cell traversal of a segment over a grid (Amanatides & Woo, "A fast voxel traversal
// algorithm", 1987). Calls visit(cell, t_enter) in order, t in [0, 1] along the segment;
// stops early when visit returns false. With corners_both, a segment through a grid corner
// also visits the two cells beside the corner (else it steps into one of them only): a point
// exactly on the corner belongs to all four cells.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

template <typename Visit>
void traverse_segment(const GridGeometry& g, Vec2 a, Vec2 b, Visit&& visit, bool corners_both = false) {
    const double ax = (a.x - g.origin_x_m) / g.resolution_m, ay = (a.y - g.origin_y_m) / g.resolution_m;
    const double dx = (b.x - a.x) / g.resolution_m, dy = (b.y - a.y) / g.resolution_m;
    int cx = static_cast<int>(std::floor(ax)), cy = static_cast<int>(std::floor(ay));
    const int end_x = static_cast<int>(std::floor(ax + dx)), end_y = static_cast<int>(std::floor(ay + dy));
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double t_delta_x = dx != 0 ? std::abs(1.0 / dx) : inf;
    const double t_delta_y = dy != 0 ? std::abs(1.0 / dy) : inf;
    double t_max_x = dx != 0 ? ((step_x > 0 ? (cx + 1 - ax) : (ax - cx)) * t_delta_x) : inf;
    double t_max_y = dy != 0 ? ((step_y > 0 ? (cy + 1 - ay) : (ay - cy)) * t_delta_y) : inf;
    double t = 0.0;
    for (int guard = 0; guard < 1 << 20; ++guard) {
        if (!visit(Cell{cx, cy}, t)) return;
        if (cx == end_x && cy == end_y) return;
        if (corners_both && std::abs(t_max_x - t_max_y) <= 1e-12 && t_max_x <= 1.0) {
            if (!visit(Cell{cx + step_x, cy}, t_max_x)) return;
            if (!visit(Cell{cx, cy + step_y}, t_max_y)) return;
            t = t_max_x;
            t_max_x += t_delta_x;
            t_max_y += t_delta_y;
            cx += step_x;
            cy += step_y;
            if (t > 1.0) return;
            continue;
        }
        if (t_max_x < t_max_y) {
            t = t_max_x;
            t_max_x += t_delta_x;
            cx += step_x;
        } else {
            t = t_max_y;
            t_max_y += t_delta_y;
            cy += step_y;
        }
        if (t > 1.0) return;
    }
}

/// Whether every cell the segment a-b touches (corners included) lies in the grid and satisfies ok(index).
template <typename CellOk>
bool segment_clear(const GridGeometry& g, Vec2 a, Vec2 b, CellOk&& ok) {
    bool clear = true;
    traverse_segment(
        g, a, b,
        [&](Cell c, double) {
            clear = g.contains(c) && ok(g.index(c));
            return clear;
        },
        true);
    return clear;
}

/// A route pulled taut (string pulling): from each kept point, jump to the farthest later point
/// that visible(a, b) can reach in a straight line. The first and last points are kept. Used on
/// grid paths of cell centres, whose 0.1 m zig-zags no vehicle should fly.
template <typename Visible>
std::vector<Vec2> shortcut_path(const std::vector<Vec2>& raw, Visible&& visible) {
    std::vector<Vec2> path;
    if (raw.empty()) return path;
    std::size_t i = 0;
    path.push_back(raw[0]);
    while (i + 1 < raw.size()) {
        std::size_t j = i + 1;
        while (j + 1 < raw.size() && visible(raw[i], raw[j + 1])) ++j;
        path.push_back(raw[j]);
        i = j;
    }
    return path;
}

/// One laser ray from p along the unit `direction` (cos angle, sin angle; ray_fan gives a fan of
/// them once for every cast): its cells in order up to `range_m`, measured to the cell centre
/// (so that a full turn of rays covers the disk of the range); a cell outside the grid ends it.
/// Calls visit(index, entry_m), entry_m the distance along the ray at which it enters the cell,
/// and stops when visit returns false.
template <typename Visit>
void walk_laser_ray_entries(const GridGeometry& g, Vec2 p, Vec2 direction, double range_m, Visit&& visit) {
    const Vec2 end{p.x + range_m * direction.x, p.y + range_m * direction.y};
    const double range2 = (range_m + 1e-9) * (range_m + 1e-9);
    traverse_segment(g, p, end, [&](Cell c, double t) {
        if (!g.contains(c)) return false;
        const Vec2 centre = g.center(c);
        const double dx = centre.x - p.x, dy = centre.y - p.y;
        if (dx * dx + dy * dy > range2) return false;
        return visit(g.index(c), t * range_m);
    });
}

/// The same walk calling visit(index). Shared by LaserScanner (over the ground truth) and
/// preview_laser_view (over the belief map).
template <typename Visit>
void walk_laser_ray(const GridGeometry& g, Vec2 p, Vec2 direction, double range_m, Visit&& visit) {
    walk_laser_ray_entries(g, p, direction, range_m, [&](int i, double) { return visit(i); });
}

/// The unit directions of `rays` rays evenly around the circle, ray k at angle 2 pi k / rays
/// (the same values as cos and sin of that angle at each cast).
inline std::vector<Vec2> ray_fan(int rays) {
    constexpr double kPi = 3.141592653589793238462643383279502884;  // std::numbers::pi (this header is also built as C++17)
    std::vector<Vec2> out;
    out.reserve(static_cast<std::size_t>(std::max(rays, 0)));
    for (int k = 0; k < rays; ++k) {
        const double angle = 2.0 * kPi * k / rays;
        out.push_back({std::cos(angle), std::sin(angle)});
    }
    return out;
}

}  // namespace coex
