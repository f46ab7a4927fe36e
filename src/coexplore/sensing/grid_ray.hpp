#pragma once
// Cell-by-cell traversal of a segment over a grid (Amanatides & Woo, "A fast voxel traversal
// algorithm", 1987). Calls visit(cell, t_enter) in order, t in [0, 1] along the segment;
// stops early when visit returns false. With corners_both, a segment through a grid corner
// also visits the two cells beside the corner (else it steps into one of them only): a point
// exactly on the corner belongs to all four cells.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// The traversal in cells: from (ax, ay) along (dx, dy), both in cells from the grid's origin.
template <typename Visit>
void traverse_cells(double ax, double ay, double dx, double dy, Visit&& visit, bool corners_both = false) {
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

template <typename Visit>
void traverse_segment(const GridGeometry& g, Vec2 a, Vec2 b, Visit&& visit, bool corners_both = false) {
    traverse_cells((a.x - g.origin_x_m) / g.resolution_m, (a.y - g.origin_y_m) / g.resolution_m, (b.x - a.x) / g.resolution_m,
                   (b.y - a.y) / g.resolution_m, std::forward<Visit>(visit), corners_both);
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

/// The cells a laser ray from p may enter: those of the grid whose centres lie within range_m
/// of p, `(cx - p.x)^2 + (cy - p.y)^2 <= (range_m + 1e-9)^2` in doubles (cx, cy the centre as
/// GridGeometry::center computes it). Built once per pose, as one interval of columns per row,
/// so that a ray's walk tests each cell with two integer comparisons instead of the distance.
/// The intervals are exact: along a row the computed x offset of the centre only grows with the
/// column, so its square falls to a minimum (the valley) and rises again, and the cells within
/// range are one run around the valley; the rows farther from p hold shorter runs of it (reset).
class LaserDisk {
public:
    LaserDisk() = default;
    LaserDisk(const GridGeometry& g, Vec2 p, double range_m) { reset(g, p, range_m); }
    void reset(const GridGeometry& g, Vec2 p, double range_m) {
        p_ = p;
        range_m_ = range_m;
        // What traverse_segment computes of the segment's start, the same for every ray.
        ax_ = (p.x - g.origin_x_m) / g.resolution_m;
        ay_ = (p.y - g.origin_y_m) / g.resolution_m;
        const double range2 = (range_m + 1e-9) * (range_m + 1e-9);
        rows_ = 0;
        // Candidate columns and rows: those within the range's cell count (and 2 more) of p's cell, in the grid.
        const double reach = std::ceil(range_m / g.resolution_m) + 2;
        const double fx = std::floor(ax_), fy = std::floor(ay_);
        const double x0 = std::max(fx - reach, 0.0), x1 = std::min(fx + reach, g.width - 1.0);
        const double y0 = std::max(fy - reach, 0.0), y1 = std::min(fy + reach, g.height - 1.0);
        if (!(x0 <= x1 && y0 <= y1)) return;  // no candidate (p far outside the grid, or NaN)
        x0_ = static_cast<int>(x0);
        y0_ = static_cast<int>(y0);
        const int nx = static_cast<int>(x1) - x0_ + 1, ny = static_cast<int>(y1) - y0_ + 1;
        dxx_.resize(static_cast<std::size_t>(nx));
        int valley = 0;
        for (int k = 0; k < nx; ++k) {
            const double dx = g.center(Cell{x0_ + k, 0}).x - p.x;
            dxx_[k] = dx * dx;
            if (dxx_[k] < dxx_[valley]) valley = k;
        }
        // Each row's cells within range are one run around the valley column, and a row whose
        // squared y offset is larger holds a sub-run of it (dxx + dyy grows with dyy in doubles
        // too). So the rows are taken from the nearest (the valley row) outwards, up and then
        // down, and each run's ends are walked inwards from the last row's: O(nx + ny) tests
        // for the same intervals (rather than two binary searches per row).
        lo_.resize(static_cast<std::size_t>(ny));
        hi_.resize(static_cast<std::size_t>(ny));
        dyy_.resize(static_cast<std::size_t>(ny));
        int valley_row = 0;
        for (int r = 0; r < ny; ++r) {
            const double dy = g.center(Cell{0, y0_ + r}).y - p.y;
            dyy_[r] = dy * dy;
            if (dyy_[r] < dyy_[valley_row]) valley_row = r;
        }
        int first = 0, last = nx - 1;  // the valley row's run, where both directions start
        auto runs = [&](int from, int to, int step, int lo, int hi) {
            for (int r = from; r != to; r += step) {
                const double dyy = dyy_[r];
                const auto in = [&](int k) { return !(dxx_[k] + dyy > range2); };
                if (!in(valley)) {  // and every row beyond it
                    for (; r != to; r += step) lo_[r] = 1, hi_[r] = 0;
                    return;
                }
                while (!in(hi)) --hi;  // stops at the valley at the latest
                while (!in(lo)) ++lo;
                lo_[r] = x0_ + lo;
                hi_[r] = x0_ + hi;
                if (r == valley_row) first = lo, last = hi;
            }
        };
        runs(valley_row, ny, 1, 0, nx - 1);
        runs(valley_row - 1, -1, -1, first, last);
        rows_ = static_cast<unsigned>(ny);
    }
    /// Whether cell (x, y) lies in the grid and within range of p.
    bool inside(int x, int y) const { return view().inside(x, y); }
    Vec2 origin() const { return p_; }
    double range_m() const { return range_m_; }

    /// inside() on copies of the disk's fields, for the walk's inner loop: a compiler must
    /// reload a member after every store through a char pointer (a walk's visit marks cells in
    /// byte arrays), but not a local.
    struct View {
        const int* lo;
        const int* hi;
        int y0;
        unsigned rows;
        bool inside(int x, int y) const {
            const unsigned r = static_cast<unsigned>(y - y0);
            return r < rows && x >= lo[r] && x <= hi[r];
        }
    };
    View view() const { return {lo_.data(), hi_.data(), y0_, rows_}; }
    /// p in cells from the grid's origin, as traverse_segment computes it.
    double ax() const { return ax_; }
    double ay() const { return ay_; }

private:
    Vec2 p_{};
    double range_m_ = 0;
    double ax_ = 0, ay_ = 0;
    int x0_ = 0, y0_ = 0;
    unsigned rows_ = 0;
    std::vector<double> dxx_;    // squared x offset of each candidate column's centre
    std::vector<double> dyy_;    // squared y offset of each candidate row's centre
    std::vector<int> lo_, hi_;   // per row from y0_: the columns within range (lo > hi: none)
};

/// One laser ray from the disk's origin p along the unit `direction` (cos angle, sin angle;
/// ray_fan gives a fan of them once for every cast): its cells in order up to the disk's range,
/// measured to the cell centre (so that a full turn of rays covers the disk of the range); a
/// cell outside the grid ends it. Calls visit(index, entry_m), entry_m the distance along the
/// ray at which it enters the cell, and stops when visit returns false.
/// The walk is traverse_segment(p, p + range_m direction) in the same arithmetic, the cells and
/// the entries bit for bit, with the start in cells (what depends on p alone) taken from the disk.
template <typename Visit>
void walk_laser_ray_entries(const GridGeometry& g, const LaserDisk& disk, Vec2 direction, Visit&& visit) {
    const Vec2 p = disk.origin();
    const double range_m = disk.range_m();
    const Vec2 end{p.x + range_m * direction.x, p.y + range_m * direction.y};
    const LaserDisk::View in = disk.view();
    const int width = g.width;
    traverse_cells(disk.ax(), disk.ay(), (end.x - p.x) / g.resolution_m, (end.y - p.y) / g.resolution_m, [&](Cell c, double t) {
        if (!in.inside(c.x, c.y)) return false;
        return visit(c.y * width + c.x, t * range_m);
    });
}

/// The same walk calling visit(index). Shared by LaserScanner (over the ground truth),
/// preview_laser_view and the view fallback (over the belief map) and the observable reference.
template <typename Visit>
void walk_laser_ray(const GridGeometry& g, const LaserDisk& disk, Vec2 direction, Visit&& visit) {
    walk_laser_ray_entries(g, disk, direction, [&](int i, double) { return visit(i); });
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
