#pragma once
// A picture of a grid map: cells painted as pixels, vector overlays (lines, boxes, circles,
// text) drawn with cairo in metric coordinates, written as PNG atomically.
#include <cstdint>
#include <string>
#include <vector>

#include "coexplore/map/grid.hpp"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace coex {

struct Rgb {
    double r = 0, g = 0, b = 0;
};

class Canvas {
public:
    /// pixels_per_cell >= 1; margin_px around the map for titles.
    Canvas(const GridGeometry& geometry, int pixels_per_cell, int margin_px = 0);
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    /// Paints one cell (alpha-blended over what is there).
    void cell(int index, Rgb colour, double alpha = 1.0);
    void polyline(const std::vector<Vec2>& points, Rgb colour, double width_px, double alpha = 1.0);
    void segment(Vec2 a, Vec2 b, Rgb colour, double width_px, double alpha = 1.0);
    void box(Vec2 lo, Vec2 hi, Rgb colour, double width_px, double alpha = 1.0, bool filled = false);
    void circle(Vec2 centre, double radius_m, Rgb colour, double width_px, bool filled, double alpha = 1.0);
    /// Text in pixel coordinates of the whole image (margin included).
    void text(double x_px, double y_px, const std::string& s, double size_px, Rgb colour = {0, 0, 0});
    void write_png(const std::string& path);

    int width_px() const { return width_px_; }
    int height_px() const { return height_px_; }
    /// Pixel position of a metric point.
    double px(double x_m) const;
    double py(double y_m) const;

private:
    void flush_cells();
    GridGeometry g_;
    int scale_;
    int margin_;
    int width_px_;
    int height_px_;
    cairo_surface_t* surface_;
    cairo_t* cr_;
};

/// The picture on a cairo RGB24 image surface as PNG bytes (8-bit RGB); `path` names the file in
/// the error when encoding fails.
std::string encode_png(cairo_surface_t* surface, const std::string& path);

}  // namespace coex
