#include "coexplore/report/plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coexplore/report/canvas.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {
double nice_step(double range) {
    const double raw = range / 6.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * mag) return m * mag;
    return 10 * mag;
}
}  // namespace

void write_line_plot(const std::string& png, const std::string& title, const std::string& x_label, const std::string& y_label,
                     const std::vector<PlotSeries>& series, double y_max) {
    const int w = 800, h = 500, left = 70, right = 20, top = 40, bottom = 60;
    double x_max = 1e-9;
    for (const PlotSeries& s : series)
        for (double x : s.x) x_max = std::max(x_max, x);
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    auto px = [&](double x) { return left + (w - left - right) * x / x_max; };
    auto py = [&](double y) { return h - bottom - (h - top - bottom) * y / y_max; };
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 12);
    cairo_set_line_width(cr, 1.0);
    char buf[64];
    for (double x = 0, step = nice_step(x_max); x <= x_max + 1e-9; x += step) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, px(x), py(0));
        cairo_line_to(cr, px(x), py(y_max));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        std::snprintf(buf, sizeof buf, "%g", x);
        cairo_move_to(cr, px(x) - 8, h - bottom + 18);
        cairo_show_text(cr, buf);
    }
    for (double y = 0, step = nice_step(y_max); y <= y_max + 1e-9; y += step) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, px(0), py(y));
        cairo_line_to(cr, px(x_max), py(y));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        std::snprintf(buf, sizeof buf, "%g", y);
        cairo_move_to(cr, 25, py(y) + 4);
        cairo_show_text(cr, buf);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, left, top, w - left - right, h - top - bottom);
    cairo_stroke(cr);
    cairo_move_to(cr, w / 2.0 - 40, h - 15);
    cairo_show_text(cr, x_label.c_str());
    cairo_save(cr);
    cairo_move_to(cr, 15, h / 2.0 + 40);
    cairo_rotate(cr, -M_PI / 2);
    cairo_show_text(cr, y_label.c_str());
    cairo_restore(cr);
    cairo_set_font_size(cr, 15);
    cairo_move_to(cr, left, 25);
    cairo_show_text(cr, title.c_str());
    cairo_set_font_size(cr, 12);
    for (std::size_t k = 0; k < series.size(); ++k) {
        const PlotSeries& s = series[k];
        cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
        cairo_set_line_width(cr, 2.0);
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (i == 0) cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
            else cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
        }
        cairo_stroke(cr);
        const double ly = h - bottom - 20 - 18.0 * static_cast<double>(series.size() - 1 - k);
        cairo_move_to(cr, w - right - 190, ly);
        cairo_line_to(cr, w - right - 165, ly);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_move_to(cr, w - right - 160, ly + 4);
        cairo_show_text(cr, s.label.c_str());
    }
    cairo_destroy(cr);
    std::string bytes;
    try {
        bytes = encode_png(surface, png);
    } catch (...) {
        cairo_surface_destroy(surface);
        throw;
    }
    cairo_surface_destroy(surface);
    write_file_atomically(png, bytes);
}

}  // namespace coex
