#pragma once
// Grid indexing shared by every map (C++17-clean, like every header the ROS nodes include): cell (ix, iy) covers
// [origin_x + ix*res, origin_x + (ix+1)*res) x [origin_y + iy*res, ...); iy = 0 is the smallest y.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "coexplore/util/error.hpp"

namespace coex {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;
    friend bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
    friend bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
};

struct Cell {
    int x = 0;
    int y = 0;
    friend bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
    friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

struct GridGeometry {
    int width = 0;              ///< cells along x
    int height = 0;             ///< cells along y
    double resolution_m = 0.1;  ///< [m/cell]
    double origin_x_m = 0.0;    ///< x of the lower-left corner [m]
    double origin_y_m = 0.0;    ///< y of the lower-left corner [m]

    int size() const { return width * height; }
    bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
    bool contains(Cell c) const { return contains(c.x, c.y); }
    int index(int ix, int iy) const { return iy * width + ix; }
    int index(Cell c) const { return index(c.x, c.y); }
    Cell cell_of_index(int i) const { return {i % width, i / width}; }
    /// Cell containing the metric point (may lie outside the grid: check with contains()).
    Cell cell_at(Vec2 p) const {
        return {static_cast<int>(std::floor((p.x - origin_x_m) / resolution_m)),
                static_cast<int>(std::floor((p.y - origin_y_m) / resolution_m))};
    }
    Vec2 center(Cell c) const {
        return {origin_x_m + (c.x + 0.5) * resolution_m, origin_y_m + (c.y + 0.5) * resolution_m};
    }
    Vec2 center(int i) const { return center(cell_of_index(i)); }
    bool contains_point(Vec2 p) const { return contains(cell_at(p)); }
    double width_m() const { return width * resolution_m; }
    double height_m() const { return height * resolution_m; }
    friend bool operator==(const GridGeometry& a, const GridGeometry& b) {
        return a.width == b.width && a.height == b.height && a.resolution_m == b.resolution_m && a.origin_x_m == b.origin_x_m &&
               a.origin_y_m == b.origin_y_m;
    }
    friend bool operator!=(const GridGeometry& a, const GridGeometry& b) { return !(a == b); }
};

/// A rectangle of cells [x0, x1) x [y0, y1): where work over a grid can stop (GridBox::all for
/// the whole grid). Empty when x0 >= x1 or y0 >= y1.
struct GridBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    static GridBox all(const GridGeometry& g) { return {0, 0, g.width, g.height}; }
    bool empty() const { return x0 >= x1 || y0 >= y1; }
    bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
    /// Whether every cell of b lies in this box (an empty b lies in any box).
    bool contains(const GridBox& b) const { return b.empty() || (x0 <= b.x0 && y0 <= b.y0 && b.x1 <= x1 && b.y1 <= y1); }
    /// The smallest box holding this one and cell (x, y).
    GridBox with(int x, int y) const {
        if (empty()) return {x, y, x + 1, y + 1};
        return {x < x0 ? x : x0, y < y0 ? y : y0, x + 1 > x1 ? x + 1 : x1, y + 1 > y1 ? y + 1 : y1};
    }
    /// The smallest box holding both.
    GridBox united(const GridBox& b) const {
        if (b.empty()) return *this;
        if (empty()) return b;
        return {x0 < b.x0 ? x0 : b.x0, y0 < b.y0 ? y0 : b.y0, x1 > b.x1 ? x1 : b.x1, y1 > b.y1 ? y1 : b.y1};
    }
    friend bool operator==(const GridBox& a, const GridBox& b) { return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1; }
};

/// Copies the cells of `box` (inside g) from one per-cell array of g to another, row by row.
template <class T>
void copy_box(const GridGeometry& g, const GridBox& box, const T* from, T* to) {
    if (box.empty()) return;
    for (int y = box.y0; y < box.y1; ++y) {
        const int a = g.index(box.x0, y);
        std::copy(from + a, from + a + (box.x1 - box.x0), to + a);
    }
}

/// The largest grid any loader accepts, an image in a file or a planning grid: 2^25 cells (for
/// example 5792 x 5792, a 579 m square at 0.1 m). The sizes are checked before anything is
/// allocated, so a header that claims a huge image costs nothing.
inline constexpr std::int64_t kMaxGridCells = std::int64_t{1} << 25;

/// Whether a width x height grid (given as doubles so that a size computed from metres cannot
/// overflow) has at least one cell and at most kMaxGridCells.
inline bool grid_size_ok(double width, double height) {
    return width >= 1.0 && height >= 1.0 && width * height <= static_cast<double>(kMaxGridCells);
}

/// Throws InputError(file, line, ...) unless grid_size_ok(width, height).
inline void require_grid_size(double width, double height, const std::string& file, int line, const std::string& what = "grid") {
    if (grid_size_ok(width, height)) return;
    std::ostringstream m;
    m.precision(6);
    m << what << " of " << width << " x " << height << " cells";
    if (width >= 1.0 && height >= 1.0) m << " is larger than the limit of " << kMaxGridCells << " cells";
    else m << " is empty";
    throw InputError(file, line, m.str());
}

/// 4-neighbour offsets (right, left, up, down).
inline constexpr int kDx4[4] = {1, -1, 0, 0};
inline constexpr int kDy4[4] = {0, 0, 1, -1};
/// 8-neighbour offsets.
inline constexpr int kDx8[8] = {1, -1, 0, 0, 1, 1, -1, -1};
inline constexpr int kDy8[8] = {0, 0, 1, -1, 1, -1, 1, -1};

}  // namespace coex
