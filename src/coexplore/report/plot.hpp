#pragma once
// A small line chart (axes, ticks, legend) drawn with cairo, for progress curves.
#include <string>
#include <vector>

#include "coexplore/report/canvas.hpp"

namespace coex {

struct PlotSeries {
    std::string label;
    Rgb colour;
    std::vector<double> x, y;
};

void write_line_plot(const std::string& png, const std::string& title, const std::string& x_label, const std::string& y_label,
                     const std::vector<PlotSeries>& series, double y_max);

}  // namespace coex
