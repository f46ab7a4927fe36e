#include "coexplore/sensing/depth_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {
double deg2rad(double d) { return d * std::numbers::pi / 180.0; }
}  // namespace

double CameraParams::footprint_x_m() const { return 2.0 * altitude_m * std::tan(deg2rad(fov_x_deg) / 2.0); }
double CameraParams::footprint_y_m() const { return 2.0 * altitude_m * std::tan(deg2rad(fov_y_deg) / 2.0); }

double fov_for_footprint_deg(double footprint_side_m, double altitude_m) {
    require(footprint_side_m > 0.0 && altitude_m > 0.0, "fov_for_footprint_deg: positive sizes required");
    return 2.0 * std::atan(footprint_side_m / (2.0 * altitude_m)) * 180.0 / std::numbers::pi;
}

DepthCamera::DepthCamera(CameraParams params) : params_(params) {
    require(params.altitude_m > 0.0, "DepthCamera: altitude must be positive");
    require(params.fov_x_deg > 0.0 && params.fov_x_deg < 180.0 && params.fov_y_deg > 0.0 && params.fov_y_deg < 180.0,
            "DepthCamera: field of view must be in (0, 180) degrees");
    tan_half_x_ = std::tan(deg2rad(params.fov_x_deg) / 2.0);
    tan_half_y_ = std::tan(deg2rad(params.fov_y_deg) / 2.0);
}

void DepthCamera::footprint_range(const GridGeometry& g, Vec2 p, int& x0, int& x1, int& y0, int& y1, double z_m) const {
    if (!(z_m < params_.altitude_m)) {
        x0 = y0 = 0;
        x1 = y1 = -1;
        return;
    }
    const double hx = (params_.altitude_m - z_m) * tan_half_x_, hy = (params_.altitude_m - z_m) * tan_half_y_;
    // The footprint is a rectangle: the cells whose centres lie in it form one range per axis,
    // centre_x(ix) = origin + (ix + 0.5) res within [p.x - hx, p.x + hx].
    auto range = [](double lo_m, double hi_m, double origin, double res, int n, int& first, int& last) {
        first = std::max(0, static_cast<int>(std::ceil((lo_m - origin) / res - 0.5)));
        last = std::min(n - 1, static_cast<int>(std::floor((hi_m - origin) / res - 0.5)));
        while (first <= last && origin + (first + 0.5) * res < lo_m) ++first;   // guard rounding
        while (last >= first && origin + (last + 0.5) * res > hi_m) --last;
    };
    range(p.x - hx, p.x + hx, g.origin_x_m, g.resolution_m, g.width, x0, x1);
    range(p.y - hy, p.y + hy, g.origin_y_m, g.resolution_m, g.height, y0, y1);
}

void DepthCamera::footprint_cells(const GridGeometry& g, Vec2 p, std::vector<int>& out) const {
    out.clear();
    int x0, x1, y0, y1;
    footprint_range(g, p, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) out.push_back(g.index(x, y));
}

void DepthCamera::predicted_cells(const GridGeometry& g, Vec2 p, const float* surface_m, std::vector<int>& out) const {
    footprint_cells(g, p, out);
    if (!surface_m) return;
    // Ground cells of the footprint are in view by construction; raised surfaces only nearer p.
    std::erase_if(out, [&](int i) { return !predicted_in_view(p, g.center(i), surface_m[i]); });
}

bool DepthCamera::surface_in_view(Vec2 p, Vec2 c, double z) const {
    const double h = params_.altitude_m;
    return z < h && std::abs(c.x - p.x) <= (h - z) * tan_half_x_ && std::abs(c.y - p.y) <= (h - z) * tan_half_y_;
}

Observation DepthCamera::capture(const World& world, Vec2 p) const {
    const GridGeometry& g = world.geometry();
    const double h = params_.altitude_m;
    std::vector<int> cells;
    footprint_cells(g, p, cells);
    Observation out;
    out.reserve(cells.size());
    for (int i : cells) {
        if (!world.explorable(i)) continue;
        const bool obstacle = world.is_obstacle(i);
        const double z = obstacle ? world.height_m(i) : 0.0;
        const Vec2 c = g.center(i);
        if (!surface_in_view(p, c, z)) continue;  // at or above the camera, or outside the frustum at z
        // Line of sight from (p, h) to (c, z): blocked by any other cell whose top is above it.
        constexpr double kNothing = -std::numeric_limits<double>::infinity();
        if (sight_line_blocked(g, p, h, i, z, [&](int j) { return world.is_obstacle(j) ? world.height_m(j) : kNothing; })) continue;
        out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, static_cast<float>(z)});
    }
    return out;
}

}  // namespace coex
