#include "coexplore/sensing/laser_scanner.hpp"

#include <algorithm>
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

namespace {

// A new generation of marks: every cell's stamp differs from it (the stamps are cleared when
// the counter wraps, and sized to the grid).
std::uint32_t next_generation(std::vector<std::uint32_t>& stamp, std::uint32_t& generation, std::size_t cells) {
    if (stamp.size() != cells) stamp.assign(cells, 0);
    if (++generation == 0) {
        std::fill(stamp.begin(), stamp.end(), 0);
        generation = 1;
    }
    return generation;
}

// A float strictly between lo and hi (lo < hi), near their middle; NaN when none exists.
float float_between(double lo, double hi) {
    const double mid = std::isinf(hi) ? lo + 0.5 : lo + 0.5 * (hi - lo);
    float r = static_cast<float>(mid);
    for (int k = 0; k < 4 && !(r > lo); ++k) r = std::nextafter(r, std::numeric_limits<float>::infinity());
    for (int k = 0; k < 4 && !(r < hi); ++k) r = std::nextafter(r, -std::numeric_limits<float>::infinity());
    return r > lo && r < hi ? r : std::numeric_limits<float>::quiet_NaN();
}

}  // namespace

void LaserScanner::cast(const World& world, int k0, int k1, std::vector<std::uint32_t>& stamp_cells, std::uint32_t generation,
                        Observation& out) const {
    const GridGeometry& g = world.geometry();
    // Locals, not members, in the loop: the stores into stamp and out could alias the members.
    const unsigned char* explorable = world.explorable_flags().data();
    const unsigned char* obstacles = world.obstacle_flags().data();
    std::uint32_t* stamp = stamp_cells.data();
    for (int k = k0; k < k1; ++k)
        walk_laser_ray(g, disk_, fan_[k], [&](int i) {
            if (!explorable[i]) return false;
            const bool obstacle = obstacles[i] != 0;
            if (stamp[i] != generation) {
                stamp[i] = generation;
                out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
            }
            return !obstacle;
        });
}

Observation LaserScanner::scan(const World& world, Vec2 p, WorkerThread* worker) {
    const GridGeometry& g = world.geometry();
    const auto cells = static_cast<std::size_t>(g.size());
    const std::uint32_t generation = next_generation(stamp_, generation_, cells);
    disk_.reset(g, p, params_.range_m);
    const int rays = this->rays();
    Observation out;
    out.reserve(last_size_ + last_size_ / 4);  // consecutive scans see about as many cells
    if (!worker) {
        cast(world, 0, rays, stamp_, generation, out);
    } else {
        // Rays [0, half) on the worker, [half, rays) here, each half with its own marks. The
        // sequential scan lists the first half's cells, then those of the second half's that
        // the first half did not enter, in the second half's order: the merge below. A cell's
        // state does not depend on the ray that entered it.
        const std::uint32_t second_generation = next_generation(stamp_second_, generation_second_, cells);
        const int half = rays / 2;
        Observation second;
        second.reserve(last_size_ / 2 + last_size_ / 8);
        run_both(
            worker, [&] { cast(world, 0, half, stamp_, generation, out); },
            [&] { cast(world, half, rays, stamp_second_, second_generation, second); });
        for (const CellObservation& o : second)
            if (stamp_[o.index] != generation) {
                stamp_[o.index] = generation;
                out.push_back(o);
            }
    }
    last_size_ = out.size();
    return out;
}

int LaserScanner::rays() const { return static_cast<int>(std::lround(360.0 / params_.angular_resolution_deg)); }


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
    next_generation(stamp_, generation_, static_cast<std::size_t>(g.size()));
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
