#include "coexplore/sensing/laser_scanner.hpp"

#include <algorithm>
#include <atomic>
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

// A float strictly between lo and hi (lo < hi), near their middle; NaN when none exists.
float float_between(double lo, double hi) {
    const double mid = std::isinf(hi) ? lo + 0.5 : lo + 0.5 * (hi - lo);
    float r = static_cast<float>(mid);
    for (int k = 0; k < 4 && !(r > lo); ++k) r = std::nextafter(r, std::numeric_limits<float>::infinity());
    for (int k = 0; k < 4 && !(r < hi); ++k) r = std::nextafter(r, -std::numeric_limits<float>::infinity());
    return r > lo && r < hi ? r : std::numeric_limits<float>::quiet_NaN();
}

}  // namespace

std::uint32_t LaserScanner::reserve_marks(std::uint32_t n, std::size_t cells) {
    for (std::vector<std::uint32_t>& stamp : stamp_)
        if (!stamp.empty() && stamp.size() != cells) stamp.assign(cells, 0);
    if (stamp_[0].empty()) stamp_[0].assign(cells, 0);
    if (last_mark_ > std::numeric_limits<std::uint32_t>::max() - n) {  // wraps: every mark is cleared
        for (std::vector<std::uint32_t>& stamp : stamp_) std::fill(stamp.begin(), stamp.end(), 0);
        last_mark_ = 0;
    }
    const std::uint32_t first = last_mark_ + 1;
    last_mark_ += n;
    return first;
}

void LaserScanner::cast(const World& world, int k0, int k1, std::vector<std::uint32_t>& stamp_cells, std::uint32_t first_mark,
                        std::uint32_t mark, Observation& out) const {
    const GridGeometry& g = world.geometry();
    // Locals, not members, in the loop: the stores into stamp and out could alias the members.
    const unsigned char* explorable = world.explorable_flags().data();
    const unsigned char* obstacles = world.obstacle_flags().data();
    std::uint32_t* stamp = stamp_cells.data();
    for (int k = k0; k < k1; ++k)
        walk_laser_ray(g, disk_, fan_[k], [&](int i) {
            if (!explorable[i]) return false;
            const bool obstacle = obstacles[i] != 0;
            if (stamp[i] < first_mark) {  // not yet entered in this scan (by this thread)
                stamp[i] = mark;
                out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
            }
            return !obstacle;
        });
}

Observation LaserScanner::scan(const World& world, Vec2 p, WorkerThread* worker, const std::function<void()>& before) {
    const GridGeometry& g = world.geometry();
    const auto cells = static_cast<std::size_t>(g.size());
    disk_.reset(g, p, params_.range_m);
    const int rays = this->rays();
    Observation out;
    out.reserve(last_size_ + last_size_ / 4);  // consecutive scans see about as many cells
    if (!worker) {
        if (before) before();
        const std::uint32_t mark = reserve_marks(1, cells);
        cast(world, 0, rays, stamp_[0], mark, mark, out);
        last_size_ = out.size();
        return out;
    }
    // Two threads take chunks of consecutive rays in turn (an atomic counter: the calling
    // thread starts at once and the worker joins when it is awake), each marking a cell with
    // the first of its chunks that entered it in its own stamps (marks first + chunk). One
    // thread lists chunk c's cells in the order of its rays, less those its earlier chunks
    // entered; the merge then keeps, chunk by chunk, those the other thread did not enter in an
    // earlier chunk: each cell once, at the ray that entered it first, the order of one thread.
    // A cell's state does not depend on the ray that entered it.
    if (stamp_[1].size() != cells) stamp_[1].assign(cells, 0);
    const int chunks = std::min(kChunks, rays);
    const std::uint32_t first = reserve_marks(static_cast<std::uint32_t>(chunks), cells);
    chunk_out_.resize(static_cast<std::size_t>(chunks));
    chunk_thread_.assign(static_cast<std::size_t>(chunks), 0);
    for (Observation& c : chunk_out_) c.clear();
    std::atomic<std::size_t> next{0};
    const auto cast_chunks = [&](int thread) {
        take_chunks(next, static_cast<std::size_t>(chunks), 1, [&](std::size_t from, std::size_t) {
            const int c = static_cast<int>(from);
            chunk_thread_[c] = static_cast<std::uint8_t>(thread);
            cast(world, rays * c / chunks, rays * (c + 1) / chunks, stamp_[thread], first, first + static_cast<std::uint32_t>(c), chunk_out_[c]);
        });
    };
    run_both(worker, [&] { cast_chunks(1); }, [&] {
        if (before) before();
        cast_chunks(0);
    });
    for (int c = 0; c < chunks; ++c) {
        const std::uint32_t* other = stamp_[1 - chunk_thread_[c]].data();
        const std::uint32_t earlier = first + static_cast<std::uint32_t>(c);  // marks of the chunks before c
        for (const CellObservation& o : chunk_out_[c])
            if (!(other[o.index] >= first && other[o.index] < earlier)) out.push_back(o);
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
    const std::uint32_t mark = reserve_marks(1, static_cast<std::size_t>(g.size()));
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
            if (stamp_[0][i] == mark) continue;
            stamp_[0][i] = mark;
            const bool obstacle = r.obstacle[k] && j + 1 == cells.size() && !std::isinf(range);
            out.push_back({i, obstacle ? CellState::Occupied : CellState::Free, -1.0f});
        }
    }
    return out;
}

}  // namespace coex
