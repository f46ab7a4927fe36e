#pragma once
// UGV laser: 360 degrees in the horizontal plane. Each ray walks the grid cell by cell
// (Amanatides & Woo 1987) up to the range; cells along it are observed free, the first obstacle
// cell is observed occupied and stops the ray. Obstacle interiors are never seen.
#include <cstdint>
#include <functional>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/worker_thread.hpp"

namespace coex {

struct LaserParams {
    double range_m = 6.0;
    double angular_resolution_deg = 0.5;
};

/// A scan as ranges, the form of a sensor_msgs/LaserScan: ray k at angle 2 pi k / rays() from +x.
/// range_m[k] = +inf: every cell of the ray up to the range was observed free. Finite: the cells
/// the ray enters before range_m[k] were observed, the last one an obstacle when obstacle[k]
/// (else the ray ended there without a return, at the edge of the explorable area). Each finite
/// range lies strictly inside its last cell, as a float, so that observe_ranges() gives back
/// the cells of scan() exactly; NaN when no float does (a ray that grazes its last cell by less
/// than a float's precision), and observe_ranges() skips that ray.
struct LaserRanges {
    std::vector<float> range_m;
    std::vector<std::uint8_t> obstacle;
};

class LaserScanner {
public:
    explicit LaserScanner(LaserParams params = {});
    const LaserParams& params() const { return params_; }
    /// One scan from position p [m]; each cell appears once in the result, in the order in
    /// which the rays 0, 1, ... first enter it. With a worker, the rays are cast in chunks on
    /// both threads and merged into the same cells in the same order (WorkerThread: the worker
    /// runs nothing else meanwhile). `before`, when given, is other work of the caller's that this
    /// thread does before it takes rays, while the worker begins on them (the simulator's camera
    /// captures: the frame's sensing on both threads); it must not touch the scanner.
    Observation scan(const World& world, Vec2 p, WorkerThread* worker = nullptr, const std::function<void()>& before = {});
    /// Rays per turn: 360 / angular resolution, rounded.
    int rays() const;
    /// The same scan as ranges (LaserRanges).
    LaserRanges ranges(const World& world, Vec2 p) const;
    /// What a scan of ranges from p observed on a grid: observe_ranges(g, p, ranges(w, p)) ==
    /// scan(w, p), cell for cell and in the same order. Throws InputError when the ranges are
    /// not rays() long.
    Observation observe_ranges(const GridGeometry& g, Vec2 p, const LaserRanges& r);

private:
    /// Chunks of rays a scan on two threads is cast in: a thread that starts late (a worker
    /// waking, 40-150 us here) leaves the other more chunks instead of being waited for.
    static constexpr int kChunks = 16;
    /// Marks first .. first + n - 1, above every mark in the stamps (cleared when they would wrap).
    std::uint32_t reserve_marks(std::uint32_t n, std::size_t cells);
    /// The cells rays [k0, k1) enter that `stamp` does not hold a mark >= first_mark for, each
    /// once, in order; marks them with `mark`.
    void cast(const World& world, int k0, int k1, std::vector<std::uint32_t>& stamp, std::uint32_t first_mark, std::uint32_t mark,
              Observation& out) const;

    LaserParams params_;
    std::vector<std::uint32_t> stamp_[2];  ///< per thread: the mark of the first chunk that entered each cell
    std::uint32_t last_mark_ = 0;          ///< the last mark handed out (marks only grow)
    std::vector<Observation> chunk_out_;   ///< a scan on two threads: each chunk's new cells
    std::vector<std::uint8_t> chunk_thread_;  ///< the thread that cast each chunk
    std::vector<Vec2> fan_;  ///< ray_fan(rays()): the directions of the rays
    LaserDisk disk_;         ///< the cells within range of the last scan's position
    std::size_t last_size_ = 0;  ///< cells of the last scan: the next one reserves that many
};

}  // namespace coex
