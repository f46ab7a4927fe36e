#include "coexplore/traj/time_allocation.hpp"

#include <algorithm>
#include <cmath>

#include "coexplore/util/error.hpp"

namespace coex {

namespace {
// Time at which a trapezoidal profile over total length L, starting at speed v0 and ending at
// rest, has covered distance s: accelerate at a from v0 to the peak, cruise at v, decelerate at
// a. The peak is v, or lower when L is too short to reach it (never below v0); a start too fast
// to stop within L at a decelerates from the start, at the rate that stops at L.
double time_at(double s, double total, double v0, double v, double a) {
    v0 = std::min(v0, v);
    if (v0 * v0 >= 2 * a * total) {  // too fast to stop at a: decelerate over the whole length, v(s)^2 = v0^2 - 2 b s
        const double b = v0 * v0 / (2 * total);
        return (v0 - std::sqrt(std::max(0.0, v0 * v0 - 2 * b * s))) / b;
    }
    double peak = v;
    if ((2 * v * v - v0 * v0) / (2 * a) > total) peak = std::sqrt((2 * a * total + v0 * v0) / 2);
    const double d_acc = (peak * peak - v0 * v0) / (2 * a), t_acc = (peak - v0) / a;
    if (s <= d_acc) return (std::sqrt(v0 * v0 + 2 * a * s) - v0) / a;
    const double d_dec = peak * peak / (2 * a), cruise_end = total - d_dec;
    const double t_cruise_end = t_acc + std::max(0.0, cruise_end - d_acc) / peak;
    if (s <= cruise_end) return t_acc + (s - d_acc) / peak;
    return t_cruise_end + (peak - std::sqrt(std::max(0.0, peak * peak - 2 * a * (s - cruise_end)))) / a;
}
}  // namespace

double speed_along_first_segment(const std::vector<Vec2>& points, Vec2 v) {
    if (points.size() < 2) return 0.0;
    const double dx = points[1].x - points[0].x, dy = points[1].y - points[0].y, len = std::hypot(dx, dy);
    return len > 1e-9 ? std::max(0.0, (v.x * dx + v.y * dy) / len) : 0.0;
}

std::vector<double> trapezoidal_durations(const std::vector<Vec2>& points, double v, double a, double min_duration_s,
                                          double start_speed_mps) {
    require(v > 0.0 && a > 0.0, "trapezoidal_durations: limits must be positive");
    require(start_speed_mps >= 0.0, "trapezoidal_durations: the start speed must not be negative");
    std::vector<double> cumulative{0.0};
    for (std::size_t k = 1; k < points.size(); ++k)
        cumulative.push_back(cumulative.back() + std::hypot(points[k].x - points[k - 1].x, points[k].y - points[k - 1].y));
    const double total = cumulative.back();
    std::vector<double> durations;
    double before = 0.0;  // the profile's time at the previous point
    for (std::size_t k = 1; k < cumulative.size(); ++k) {
        const double at = total > 0 ? time_at(cumulative[k], total, start_speed_mps, v, a) : 0.0;
        durations.push_back(std::max(min_duration_s, at - before));
        before = at;
    }
    return durations;
}

}  // namespace coex
