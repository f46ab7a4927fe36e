#pragma once
// Safe flight corridor for the ground vehicle (as in Btraj, Gao et al. ICRA 2018): a chain of
// axis-aligned boxes of free configuration space grown around points of the path, each box
// overlapping the next.
#include <algorithm>
#include <functional>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

struct Box {
    double xmin = 0, ymin = 0, xmax = 0, ymax = 0;  ///< [m]
    bool contains(Vec2 p, double eps = 1e-9) const {
        return p.x >= xmin - eps && p.x <= xmax + eps && p.y >= ymin - eps && p.y <= ymax + eps;
    }
    bool overlaps(const Box& o) const { return xmin < o.xmax && o.xmin < xmax && ymin < o.ymax && o.ymin < ymax; }
    /// The closed boxes share at least a segment of positive length (an overlap or a common
    /// face): a path can pass from one to the other.
    bool connects(const Box& o) const {
        const Box i = intersection(o);
        const double wx = i.xmax - i.xmin, wy = i.ymax - i.ymin;
        return wx >= 0 && wy >= 0 && (wx > 0 || wy > 0);
    }
    /// The common part of two boxes (xmin > xmax or ymin > ymax when they are apart).
    Box intersection(const Box& o) const {
        return {std::max(xmin, o.xmin), std::max(ymin, o.ymin), std::min(xmax, o.xmax), std::min(ymax, o.ymax)};
    }
    Vec2 center() const { return {(xmin + xmax) / 2, (ymin + ymax) / 2}; }
};

/// The metric box covered by the cells lo .. hi (inclusive, lo <= hi on both axes).
Box cell_range_box(const GridGeometry& g, Cell lo, Cell hi);

struct CorridorParams {
    double max_half_size_m = 2.0;  ///< growth limit from the seed cell in each direction
    double sample_step_m = 0.05;   ///< path sampling for seeding boxes
    bool prune_redundant = true;   ///< drop boxes that a later overlapping box makes unnecessary
};

/// free(i): whether a vehicle centre may be anywhere in cell i. Boxes are unions of whole free
/// cells. Returns an empty corridor when the path leaves free space.
std::vector<Box> build_corridor(const GridGeometry& g, const std::function<bool(int)>& free,
                                const std::vector<Vec2>& path, const CorridorParams& params = {});

}  // namespace coex
