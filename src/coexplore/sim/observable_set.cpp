#include "coexplore/sim/observable_set.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>

#include "coexplore/map/inflation.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/worker_thread.hpp"

namespace coex {

int count_set(const std::vector<std::uint8_t>& flags) {
    return static_cast<int>(std::count_if(flags.begin(), flags.end(), [](std::uint8_t f) { return f != 0; }));
}

namespace {

// Flood fill from the start cells over cells where ok[i]; 4- or 8-connected.
std::vector<std::uint8_t> component(const GridGeometry& g, const std::vector<std::uint8_t>& ok, const std::vector<Vec2>& starts, int neighbours) {
    std::vector<std::uint8_t> in(ok.size(), 0);
    std::vector<int> stack;
    for (const Vec2& s : starts) {
        const Cell c = g.cell_at(s);
        if (!g.contains(c) || !ok[g.index(c)] || in[g.index(c)]) continue;
        in[g.index(c)] = 1;
        stack.push_back(g.index(c));
    }
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < neighbours; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];  // the first four are the 4-neighbours
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (!ok[j] || in[j]) continue;
            in[j] = 1;
            stack.push_back(j);
        }
    }
    return in;
}

}  // namespace

namespace {
// Fewer poses than this per thread are cast on one thread (a thread's start costs about a pose).
constexpr std::size_t kPosesPerThread = 32;
constexpr std::size_t kPosesPerChunk = 8;
}  // namespace

std::vector<std::uint8_t> ugv_observable(const World& world, const std::vector<Vec2>& starts, const UgvReach& reach) {
    require(reach.pose_spacing_m >= 0 && reach.laser.range_m > 0 && reach.laser.angular_resolution_deg > 0 && (reach.threads == 1 || reach.threads == 2),
            "ugv_observable: bad parameters");
    const GridGeometry& g = world.geometry();
    const int n = g.size();
    std::vector<std::uint8_t> blocked(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) blocked[i] = world.is_free(i) ? 0 : 1;
    std::vector<std::uint8_t> clear = inflate(g, blocked, reach.planning_radius_m);
    for (std::uint8_t& c : clear) c = c ? 0 : 1;
    const std::vector<std::uint8_t> reachable = component(g, clear, starts, 4);

    // Poses: a greedy cover of the reachable cells by chessboard squares of half-side `spacing`,
    // plus the starts themselves (a UGV observes from its start even when it cannot move).
    const int spacing = static_cast<int>(std::floor(reach.pose_spacing_m / g.resolution_m + 1e-9));
    std::vector<Vec2> poses(starts.begin(), starts.end());
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
        if (!reachable[i] || covered[i]) continue;
        poses.push_back(g.center(i));
        const Cell c = g.cell_of_index(i);
        for (int y = std::max(0, c.y - spacing); y <= std::min(g.height - 1, c.y + spacing); ++y)
            for (int x = std::max(0, c.x - spacing); x <= std::min(g.width - 1, c.x + spacing); ++x) covered[g.index(x, y)] = 1;
    }

    // The simulator's laser (LaserScanner::scan: a ray ends in the first obstacle or outside
    // cell, which it observes only when it is an obstacle), with rays no sparser than one cell
    // at full range.
    const double step_rad = std::min(reach.laser.angular_resolution_deg * std::numbers::pi / 180.0, g.resolution_m / reach.laser.range_m);
    const int rays = static_cast<int>(std::ceil(2.0 * std::numbers::pi / step_rad));
    const std::vector<Vec2> fan = ray_fan(rays);
    // Raw pointers: the marks are bytes, which may alias anything but a local (LaserDisk::View).
    const unsigned char* explorable = world.explorable_flags().data();
    const unsigned char* obstacle = world.obstacle_flags().data();
    // The poses in chunks that the threads take from a counter (the poses' costs differ with
    // the open space around them, so fixed halves left one thread idle for a third of the time).
    // The marks are a union, the same whichever thread casts a pose, and in whichever order.
    std::atomic<std::size_t> next_chunk{0};
    auto cast = [&](std::vector<std::uint8_t>& seen) {
        seen.assign(static_cast<std::size_t>(n), 0);
        std::uint8_t* mark = seen.data();
        LaserDisk disk;
        take_chunks(next_chunk, poses.size(), kPosesPerChunk, [&](std::size_t from, std::size_t to) {
            for (std::size_t k = from; k < to; ++k) {
                disk.reset(g, poses[k], reach.laser.range_m);
                for (int r = 0; r < rays; ++r)
                    walk_laser_ray(g, disk, fan[r], [&](int i) {
                        if (!explorable[i]) return false;
                        mark[i] = 1;
                        return !obstacle[i];
                    });
            }
        });
    };
    // A second thread when there are many poses.
    std::vector<std::uint8_t> seen, other;
    std::thread second;
    if (reach.threads > 1 && poses.size() >= 2 * kPosesPerThread) second = std::thread(cast, std::ref(other));
    cast(seen);
    if (second.joinable()) {
        second.join();
        for (int i = 0; i < n; ++i) seen[i] |= other[i];
    }
    return seen;
}

std::vector<std::uint8_t> uav_observable(const World& world, const std::vector<Vec2>& starts, const UavReach& reach) {
    const GridGeometry& g = world.geometry();
    const int n = g.size();
    const double h = reach.camera.altitude_m;
    require(h > 0 && reach.camera.fov_x_deg > 0 && reach.camera.fov_x_deg < 180 && reach.camera.fov_y_deg > 0 && reach.camera.fov_y_deg < 180,
            "uav_observable: bad camera");
    std::vector<std::uint8_t> flyable(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i)
        flyable[i] = world.explorable(i) && (!world.is_obstacle(i) || world.height_m(i) <= h - reach.no_fly_margin_m);
    const std::vector<std::uint8_t> poses = component(g, flyable, starts, 8);

    // Summed-area table of the poses: sum[(y + 1) (w + 1) + x + 1] = poses in [0, x] x [0, y].
    const int w = g.width;
    std::vector<int> sum(static_cast<std::size_t>((w + 1) * (g.height + 1)), 0);
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < w; ++x)
            sum[(y + 1) * (w + 1) + x + 1] = poses[g.index(x, y)] + sum[y * (w + 1) + x + 1] + sum[(y + 1) * (w + 1) + x] - sum[y * (w + 1) + x];
    auto poses_in = [&](int x0, int x1, int y0, int y1) {
        x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, w - 1), y1 = std::min(y1, g.height - 1);
        if (x0 > x1 || y0 > y1) return 0;
        return sum[(y1 + 1) * (w + 1) + x1 + 1] - sum[y0 * (w + 1) + x1 + 1] - sum[(y1 + 1) * (w + 1) + x0] + sum[y0 * (w + 1) + x0];
    };
    const double tan_x = std::tan(reach.camera.fov_x_deg * std::numbers::pi / 360.0), tan_y = std::tan(reach.camera.fov_y_deg * std::numbers::pi / 360.0);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(n), 0);
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < w; ++x) {
            const int i = g.index(x, y);
            if (!world.explorable(i)) continue;
            const double z = world.is_obstacle(i) ? world.height_m(i) : 0.0;
            if (!(z < h)) continue;
            // Poses whose centres lie within (h - z) tan(fov / 2) of this cell's centre, both
            // axes (cell centres are whole cells apart, so the reach is a cell count).
            const int rx = static_cast<int>(std::floor((h - z) * tan_x / g.resolution_m + 1e-9));
            const int ry = static_cast<int>(std::floor((h - z) * tan_y / g.resolution_m + 1e-9));
            seen[i] = poses_in(x - rx, x + rx, y - ry, y + ry) > 0;
        }
    return seen;
}

}  // namespace coex
