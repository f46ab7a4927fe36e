#include "coexplore/report/canvas.hpp"

#include <cairo.h>
#include <png.h>

#include <cmath>
#include <cstring>

#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

Canvas::Canvas(const GridGeometry& geometry, int pixels_per_cell, int margin_px)
    : g_(geometry), scale_(pixels_per_cell), margin_(margin_px) {
    require(pixels_per_cell >= 1 && margin_px >= 0, "Canvas: bad scale");
    width_px_ = g_.width * scale_ + 2 * margin_;
    height_px_ = g_.height * scale_ + 2 * margin_;
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px_, height_px_);
    cr_ = cairo_create(surface_);
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
}

Canvas::~Canvas() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
}

double Canvas::px(double x_m) const { return margin_ + (x_m - g_.origin_x_m) / g_.resolution_m * scale_; }
double Canvas::py(double y_m) const { return margin_ + (g_.height - (y_m - g_.origin_y_m) / g_.resolution_m) * scale_; }

void Canvas::cell(int index, Rgb c, double alpha) {
    const Cell cc = g_.cell_of_index(index);
    cairo_surface_flush(surface_);
    unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    const int x0 = margin_ + cc.x * scale_, y0 = margin_ + (g_.height - 1 - cc.y) * scale_;
    for (int y = y0; y < y0 + scale_; ++y)
        for (int x = x0; x < x0 + scale_; ++x) {
            auto* p = reinterpret_cast<std::uint32_t*>(data + y * stride) + x;
            const double r = ((*p >> 16) & 0xFF) / 255.0, g = ((*p >> 8) & 0xFF) / 255.0, b = (*p & 0xFF) / 255.0;
            auto mix = [&](double old, double nw) { return static_cast<std::uint32_t>(std::lround(255.0 * (old * (1 - alpha) + nw * alpha))); };
            *p = (mix(r, c.r) << 16) | (mix(g, c.g) << 8) | mix(b, c.b);
        }
    cairo_surface_mark_dirty(surface_);
}

void Canvas::polyline(const std::vector<Vec2>& points, Rgb c, double width_px, double alpha) {
    if (points.size() < 2) return;
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
    cairo_set_line_width(cr_, width_px);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
    cairo_move_to(cr_, px(points[0].x), py(points[0].y));
    for (std::size_t k = 1; k < points.size(); ++k) cairo_line_to(cr_, px(points[k].x), py(points[k].y));
    cairo_stroke(cr_);
}

void Canvas::segment(Vec2 a, Vec2 b, Rgb c, double width_px, double alpha) { polyline({a, b}, c, width_px, alpha); }

void Canvas::box(Vec2 lo, Vec2 hi, Rgb c, double width_px, double alpha, bool filled) {
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
    cairo_rectangle(cr_, px(lo.x), py(hi.y), px(hi.x) - px(lo.x), py(lo.y) - py(hi.y));
    if (filled) {
        cairo_fill(cr_);
    } else {
        cairo_set_line_width(cr_, width_px);
        cairo_stroke(cr_);
    }
}

void Canvas::circle(Vec2 centre, double radius_m, Rgb c, double width_px, bool filled, double alpha) {
    cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, px(centre.x), py(centre.y), radius_m / g_.resolution_m * scale_, 0, 2 * M_PI);
    if (filled) {
        cairo_fill(cr_);
    } else {
        cairo_set_line_width(cr_, width_px);
        cairo_stroke(cr_);
    }
}

void Canvas::text(double x_px, double y_px, const std::string& s, double size_px, Rgb c) {
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size_px);
    cairo_set_source_rgb(cr_, c.r, c.g, c.b);
    cairo_move_to(cr_, x_px, y_px);
    cairo_show_text(cr_, s.c_str());
}

std::string encode_png(cairo_surface_t* surface, const std::string& path) {
    require(cairo_image_surface_get_format(surface) == CAIRO_FORMAT_RGB24, "encode_png: an RGB24 surface");
    cairo_surface_flush(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
    // RGB24: each pixel a 32-bit word 0x00RRGGBB in the machine's byte order.
    std::vector<unsigned char> rgb(static_cast<std::size_t>(3) * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (int y = 0; y < h; ++y) {
        const unsigned char* row = data + static_cast<std::size_t>(y) * static_cast<std::size_t>(stride);
        unsigned char* out = rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 3;
        for (int x = 0; x < w; ++x, out += 3) {
            std::uint32_t p;
            std::memcpy(&p, row + 4 * static_cast<std::size_t>(x), 4);
            out[0] = static_cast<unsigned char>(p >> 16);
            out[1] = static_cast<unsigned char>(p >> 8);
            out[2] = static_cast<unsigned char>(p);
        }
    }
    // libpng's simplified API (errors in the struct, no longjmp), its fast setting: cairo's own
    // writer took 25-37 ms per picture of a 200 x 200 run, 3-5 % of the run; this one 7-12 ms,
    // for files of about the same size (trajectories) or up to 4 times larger (flat maps).
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(w);
    png.height = static_cast<png_uint_32>(h);
    png.format = PNG_FORMAT_RGB;
    png.flags = PNG_IMAGE_FLAG_FAST;
    png_alloc_size_t size = PNG_IMAGE_PNG_SIZE_MAX(png);
    std::string bytes(size, '\0');
    const bool ok = png_image_write_to_memory(&png, bytes.data(), &size, 0, rgb.data(), 0, nullptr) != 0;
    png_image_free(&png);
    if (!ok) throw InputError(path, 0, "cannot encode PNG");
    bytes.resize(size);
    return bytes;
}

void Canvas::write_png(const std::string& path) { write_file_atomically(path, encode_png(surface_, path)); }

}  // namespace coex
