#include "coexplore/traj/time_allocation.hpp"

#include <algorithm>
#include <cmath>

#include "coexplore/util/error.hpp"

namespace coex {

namespace {
// Time at which a rest-to-rest trapezoidal profile over total length L has covered distance s.
double time_at(double s, double total, double v, double a) {
    const double ramp = v * v / a;  // distance spent accelerating plus decelerating at full speed
    if (total < ramp) {             // triangle profile with peak speed sqrt(a L)
        const double half = total / 2.0;
        if (s <= half) return std::sqrt(2.0 * s / a);
        const double peak_t = std::sqrt(total / a);
        return 2.0 * peak_t - std::sqrt(2.0 * std::max(0.0, total - s) / a);
    }
    const double d_acc = ramp / 2.0, t_acc = v / a;
    if (s <= d_acc) return std::sqrt(2.0 * s / a);
    const double cruise_end = total - d_acc, t_cruise_end = t_acc + (cruise_end - d_acc) / v;
    if (s <= cruise_end) return t_acc + (s - d_acc) / v;
    return t_cruise_end + t_acc - std::sqrt(2.0 * std::max(0.0, total - s) / a);
}
}  // namespace

std::vector<double> trapezoidal_durations(const std::vector<Vec2>& points, double v, double a, double min_duration_s) {
    require(v > 0.0 && a > 0.0, "trapezoidal_durations: limits must be positive");
    std::vector<double> cumulative{0.0};
    for (std::size_t k = 1; k < points.size(); ++k)
        cumulative.push_back(cumulative.back() + std::hypot(points[k].x - points[k - 1].x, points[k].y - points[k - 1].y));
    const double total = cumulative.back();
    std::vector<double> durations;
    for (std::size_t k = 1; k < cumulative.size(); ++k)
        durations.push_back(std::max(min_duration_s, time_at(cumulative[k], total, v, a) - time_at(cumulative[k - 1], total, v, a)));
    return durations;
}

}  // namespace coex
