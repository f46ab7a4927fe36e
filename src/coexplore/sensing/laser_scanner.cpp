#include "coexplore/sensing/laser_scanner.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

LaserScanner::LaserScanner(LaserParams params) : params_(params) {
    require(params.range_m > 0.0, "LaserScanner: range must be positive");
    require(params.angular_resolution_deg > 0.0 && params.angular_resolution_deg <= 90.0,
            "LaserScanner: angular resolution must be in (0, 90] degrees");
    fan_ = ray_fan(rays());
}

Observation LaserScanner::scan(const World& world, Vec2 p) {
    const GridGeometry& g = world.geometry();
    if (stamp_.size() != static_cast<std::size_t>(g.size())) stamp_.assign(static_cast<std::size_t>(g.size()), 0);
    if (++generation_ == 0) {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        generation_ = 1;
    }
    Observation out;
    out.reserve(last_size_ + last_size_ / 4);  // consecutive scans see about as many cells
    const int rays = this->rays();
    disk_.reset(g, p, params_.range_m);
    // Locals, not members, in the loop: the stores into stamp and out could alias the members.
    const unsigned char* explorable = world.explorable_flags().data();
    const unsigned char* obstacles = world.obstacle_flags().data();
    std::uint32_t* stamp = stamp_.data();
    const std::uint32_t generation = generation_;
    for (int k = 0; k < rays; ++k)
        walk_laser_ray(g, disk_, fan_[k], [&](int i) {
            if (!explorable[i]) return false;
            const bool obstacle = obstacles[i] != 0;
            if (stamp[i] != generation) {
                stamp[i] = generation;
                out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
            }
            return !obstacle;
        });
    last_size_ = out.size();
    return out;
}

int LaserScanner::rays() const { return static_cast<int>(std::lround(360.0 / params_.angular_resolution_deg)); }

namespace {

// A float strictly between lo and hi (lo < hi), near their middle; NaN when none exists.
float float_between(double lo, double hi) {
    const double mid = std::isinf(hi) ? lo + 0.5 : lo + 0.5 * (hi - lo);
    float r = static_cast<float>(mid);
    for (int k = 0; k < 4 && !(r > lo); ++k) r = std::nextafter(r, std::numeric_limits<float>::infinity());
    for (int k = 0; k < 4 && !(r < hi); ++k) r = std::nextafter(r, -std::numeric_limits<float>::infinity());
    return r > lo && r < hi ? r : std::numeric_limits<float>::quiet_NaN();
}

}  // namespace

LaserRanges LaserScanner::ranges(const World& world, Vec2 p) const {
    const GridGeometry& g = world.geometry();
    const int rays = this->rays();
    LaserRanges out;
    out.range_m.resize(static_cast<std::size_t>(rays));
    out.obstacle.resize(static_cast<std::size_t>(rays));
    const LaserDisk disk(g, p, params_.range_m);
    for (int k = 0; k < rays; ++k) {
        // The entry of the last cell observed and of the cell after it (where the ray stopped).
        double last = -1, after = std::numeric_limits<double>::infinity();
        bool stopped = false, hit = false;
        walk_laser_ray_entries(g, disk, fan_[k], [&](int i, double entry) {
            if (stopped) {
                after = entry;
                return false;
            }
            if (!world.explorable(i)) {
                after = entry;
                stopped = true;
                return false;
            }
            last = entry;
            if (world.is_obstacle(i)) stopped = hit = true;
            return true;
        });
        float r = std::numeric_limits<float>::infinity();
        if (stopped) {
            // NaN when no float lies strictly inside the last cell (a ray grazing a corner by
            // less than a float's precision): the range cannot carry that ray.
            r = last < 0 ? 0.0f : float_between(last, after);
        }
        out.range_m[k] = r;
        out.obstacle[k] = hit ? 1 : 0;
    }
    return out;
}

Observation LaserScanner::observe_ranges(const GridGeometry& g, Vec2 p, const LaserRanges& r) {
    const int rays = this->rays();
    if (static_cast<int>(r.range_m.size()) != rays || r.obstacle.size() != r.range_m.size())
        throw InputError("laser scan", 0, "expected " + std::to_string(rays) + " ranges (one per " + std::to_string(params_.angular_resolution_deg) +
                                             " degrees), got " + std::to_string(r.range_m.size()));
    if (stamp_.size() != static_cast<std::size_t>(g.size())) stamp_.assign(static_cast<std::size_t>(g.size()), 0);
    if (++generation_ == 0) {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        generation_ = 1;
    }
    Observation out;
    std::vector<int> cells;
    disk_.reset(g, p, params_.range_m);
    for (int k = 0; k < rays; ++k) {
        const double range = r.range_m[k];
        if (std::isnan(range)) continue;  // no reading
        cells.clear();
        walk_laser_ray_entries(g, disk_, fan_[k], [&](int i, double entry) {
            if (!(entry < range)) return false;
            cells.push_back(i);
            return true;
        });
        for (std::size_t j = 0; j < cells.size(); ++j) {
            const int i = cells[j];
            if (stamp_[i] == generation_) continue;
            stamp_[i] = generation_;
            const bool obstacle = r.obstacle[k] && j + 1 == cells.size() && !std::isinf(range);
            out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
        }
    }
    return out;
}

}  // namespace coex
