#pragma once
// UAV downward depth camera: a pinhole camera at altitude h looking straight down with a
// rectangular field of view. It sees a ground cell or an obstacle top of height z when the cell
// centre at height z lies inside the view frustum and the line of sight to it passes above every
// obstacle on the way (perspective occlusion). Obstacle cells are observed with their heights.
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/sensing/grid_ray.hpp"

namespace coex {

struct CameraParams {
    double altitude_m = 2.0;
    double fov_x_deg = 60.0;
    double fov_y_deg = 60.0;
    /// Side of the footprint on flat ground [m]: 2 h tan(fov / 2).
    double footprint_x_m() const;
    double footprint_y_m() const;
};

/// Field of view that gives a footprint side at the altitude: 2 atan(side / (2 h)) [deg].
double fov_for_footprint_deg(double footprint_side_m, double altitude_m);

/// Perspective occlusion: whether some cell other than i on the line of sight from the camera
/// at (p, h) to cell i's surface at height z has a top above that line. top(j) is cell j's top
/// [m] (-infinity where nothing stands). DepthCamera::capture asks it of the ground truth, the
/// coordinator's hopeless rule of the belief.
template <typename Top>
bool sight_line_blocked(const GridGeometry& g, Vec2 p, double h, int i, double z, Top&& top) {
    bool blocked = false;
    traverse_segment(g, p, g.center(i), [&](Cell q, double t) {
        if (!g.contains(q)) return true;
        const int j = g.index(q);
        if (j == i) return false;
        if (top(j) > h - t * (h - z) + 1e-9) {
            blocked = true;
            return false;
        }
        return true;
    });
    return blocked;
}

class DepthCamera {
public:
    explicit DepthCamera(CameraParams params = {});
    const CameraParams& params() const { return params_; }
    /// One frame from the horizontal position p [m] at the camera's altitude.
    Observation capture(const World& world, Vec2 p) const;
    /// Cells of the flat-ground footprint (no occlusion), used to predict what a pose would see.
    void footprint_cells(const GridGeometry& g, Vec2 p, std::vector<int>& out) const;
    /// The same footprint as an inclusive cell range (empty when x0 > x1 or y0 > y1); with z_m,
    /// the cells whose surface at that height is in view (surface_in_view).
    void footprint_range(const GridGeometry& g, Vec2 p, int& x0, int& x1, int& y0, int& y1, double z_m = 0.0) const;
    /// What a pose is predicted to see (no occlusion): with surface_m (expected heights, one per
    /// cell of g: expected_surface_heights) the footprint cells whose surface lies in view at its height;
    /// without, the flat footprint (footprint_cells).
    void predicted_cells(const GridGeometry& g, Vec2 p, const float* surface_m, std::vector<int>& out) const;
    /// Whether a surface at height z [m] centred at c is inside the frustum from p: below the
    /// camera and within (altitude - z) tan(fov / 2) of p on both axes.
    bool surface_in_view(Vec2 p, Vec2 c, double z) const;
    /// Whether a footprint cell centred at c with expected surface height surface_m is predicted
    /// in view from p: ground (surface_m <= 0) always, a raised surface when surface_in_view.
    bool predicted_in_view(Vec2 p, Vec2 c, float surface_m) const { return surface_m <= 0.0f || surface_in_view(p, c, surface_m); }
    /// Half the footprint's extent on the ground [m]: altitude tan(fov / 2) on each axis.
    Vec2 footprint_half_extent_m() const { return {params_.altitude_m * tan_half_x_, params_.altitude_m * tan_half_y_}; }

private:
    CameraParams params_;
    double tan_half_x_;
    double tan_half_y_;
};

}  // namespace coex
