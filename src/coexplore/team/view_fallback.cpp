#include "coexplore/team/view_fallback.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "coexplore/map/grid_dijkstra.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {

// Whether a view at p may count unknown cell i: never missed, or missed from farther away than
// p by 1 / retry_distance_factor (a view far off sees a cell at a grazing angle or between its
// rays; a nearer one may see it).
bool still_promising(const BeliefMap& belief, Vec2 p, int i, const std::vector<float>& missed_from_m, const ViewParams& params,
                     const std::vector<std::uint8_t>* left_out) {
    if (left_out && (*left_out)[i]) return false;
    const float missed = missed_from_m[i];
    if (missed == std::numeric_limits<float>::infinity()) return true;
    const Vec2 c = belief.geometry().center(i);
    return std::hypot(c.x - p.x, c.y - p.y) < params.retry_distance_factor * missed;
}

// Whether cell (x, y) has a known free 4-neighbour: for an unknown cell, whether a laser ray can
// enter it from known space (walk_laser_ray steps 4-connected and stops at obstacles).
bool borders_free(const BeliefMap& belief, int x, int y) {
    const GridGeometry& g = belief.geometry();
    for (int k = 0; k < 4; ++k) {
        const int nx = x + kDx4[k], ny = y + kDy4[k];
        if (g.contains(nx, ny) && belief.state(g.index(nx, ny)) == CellState::Free) return true;
    }
    return false;
}

// A thread's working memory for promised_cells, kept between calls: the marks of the cells a
// view has counted (stamp[i] == the view's generation), the rays to cast, the cells.
struct CastScratch {
    std::vector<int> stamp;
    int generation = 0;
    std::vector<std::uint8_t> cast;
    std::vector<int> cells;
    int next_generation() {
        if (generation == std::numeric_limits<int>::max()) {  // wraps: every mark is cleared
            std::fill(stamp.begin(), stamp.end(), 0);
            generation = 0;
        }
        return ++generation;
    }
};

CastScratch& cast_scratch(int cells) {
    thread_local CastScratch scratch;
    if (scratch.stamp.size() != static_cast<std::size_t>(cells)) {
        scratch.stamp.assign(static_cast<std::size_t>(cells), 0);
        scratch.generation = 0;
    }
    return scratch;
}

// Candidates whose gains a thread casts at a time (the two threads take chunks from a counter).
constexpr std::size_t kCandidatesPerChunk = 16;

// The unknown cells a laser at p would reach on the belief, each once, leaving out those a view
// as near or nearer than retry_distance_factor x missed_from_m missed before.
// fan: ray_fan(params.rays); cast: when given, only the rays k with cast[k] (the others reach
// no unknown cell: RaysIntoUnknown).
void promised_cells(const BeliefMap& belief, Vec2 p, const std::vector<float>& missed_from_m, const std::vector<std::uint8_t>* left_out,
                    const ViewParams& params, const std::vector<Vec2>& fan, CastScratch& marks, std::vector<int>& out,
                    const std::vector<std::uint8_t>* cast = nullptr) {
    const int generation = marks.next_generation();
    std::vector<int>& stamp = marks.stamp;
    const GridGeometry& g = belief.geometry();
    out.clear();
    thread_local LaserDisk disk;
    disk.reset(g, p, params.laser_range_m);
    for (int k = 0; k < params.rays; ++k) {
        if (cast && !(*cast)[k]) continue;
        double unknown_m = 0;
        walk_laser_ray(g, disk, fan[k], [&](int i) {
            const CellState s = belief.state(i);
            if (s == CellState::Occupied || s == CellState::Outside) return false;
            if (s != CellState::Unknown) return true;
            unknown_m += g.resolution_m;
            if (stamp[i] != generation && still_promising(belief, p, i, missed_from_m, params, left_out)) {
                stamp[i] = generation;
                out.push_back(i);
            }
            return unknown_m < params.max_unknown_m;
        });
    }
}

// The rays of a view that can reach an unknown cell. A laser ray (walk_laser_ray: 4-connected
// steps from a free cell) stops at occupied and outside cells, so the first unknown cell it
// enters, and each one it enters again after free space, has a free 4-neighbour: an entry
// cell. A ray that passes no entry cell within the range counts nothing; one passes a cell only
// if its direction lies within the angle that the cell's bounding circle subtends. When the
// map has few entry cells (the end of an exploration, where a view search that finds nothing
// costs most), only the rays within those angles are cast: the same gains, bit for bit.
class RaysIntoUnknown {
public:
    static constexpr std::size_t kMaxEntries = 1024;  // beyond it every ray is cast
    RaysIntoUnknown(const BeliefMap& belief, const ViewParams& params) : range_m_(params.laser_range_m), too_many_(!params.only_rays_into_unknown) {
        if (too_many_) return;
        const GridGeometry& g = belief.geometry();
        res_ = g.resolution_m;
        const GridBox kb = belief.known_box();
        for (int y = std::max(kb.y0 - 1, 0); y < std::min(kb.y1 + 1, g.height) && !too_many_; ++y)
            for (int x = std::max(kb.x0 - 1, 0); x < std::min(kb.x1 + 1, g.width); ++x) {
                if (belief.state(g.index(x, y)) != CellState::Unknown || !borders_free(belief, x, y)) continue;
                if (entries_.size() == kMaxEntries) {
                    too_many_ = true;
                    break;
                }
                entries_.push_back(g.center(Cell{x, y}));
            }
    }
    /// The rays of fan(rays) from p to cast, in `out` (null: all of them); valid until the
    /// next call with the same buffer (one per thread).
    const std::vector<std::uint8_t>* from(Vec2 p, int rays, std::vector<std::uint8_t>& out) const {
        if (too_many_) return nullptr;
        constexpr double kTwoPi = 6.283185307179586476925286766559;
        out.assign(static_cast<std::size_t>(rays), 0);
        const double r = 0.5 * std::sqrt(2.0) * res_ * 1.01;  // the bounding circle of a cell, with a margin
        const double reach = range_m_ + r;
        for (const Vec2 e : entries_) {
            const double dx = e.x - p.x, dy = e.y - p.y;
            if (std::abs(dx) > reach || std::abs(dy) > reach) continue;
            const double d = std::hypot(dx, dy);
            if (d > reach) continue;
            if (d <= r * 1.5) {
                std::fill(out.begin(), out.end(), 1);
                break;
            }
            const double a = std::atan2(dy, dx), half = std::asin(r / d) + 1e-9;
            const int k0 = static_cast<int>(std::floor((a - half) * rays / kTwoPi)), k1 = static_cast<int>(std::ceil((a + half) * rays / kTwoPi));
            for (int k = k0; k <= k1; ++k) out[static_cast<std::size_t>(((k % rays) + rays) % rays)] = 1;
        }
        return &out;
    }

private:
    double range_m_ = 0, res_ = 0;
    bool too_many_ = false;
    std::vector<Vec2> entries_;
};

// The octile distance [cells] of each cell to the nearest source: an unknown cell that
// some view may still promise (still_promising) and has a known free 4-neighbour, where every laser ray that sees unknown space
// enters it. A candidate farther than the laser's range from every source can promise nothing,
// so the candidates below are only those near one: else the nearest max_candidates by driving
// distance could all lie in known space, far from the unknown (a warehouse's aisles along the
// far side of a hall), and no view would be found while one exists. Two chamfer passes over
// the known box grown by a cell, where every source and every passable cell lies.
void near_unknown_distances(const BeliefMap& belief, const std::vector<float>& missed_from_m, const std::vector<std::uint8_t>* left_out,
                            const ViewParams& params, std::vector<float>& dist) {
    const GridGeometry& g = belief.geometry();
    const GridBox kb = belief.known_box();
    dist.assign(static_cast<std::size_t>(g.size()), std::numeric_limits<float>::infinity());
    if (kb.empty()) return;
    const GridBox b{std::max(kb.x0 - 1, 0), std::max(kb.y0 - 1, 0), std::min(kb.x1 + 1, g.width), std::min(kb.y1 + 1, g.height)};
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) {
            const int i = g.index(x, y);
            if (belief.state(i) != CellState::Unknown || params.retry_distance_factor * missed_from_m[i] < g.resolution_m || (left_out && (*left_out)[i]))
                continue;
            if (borders_free(belief, x, y)) dist[i] = 0.0f;
        }
    constexpr float kDiagonal = 1.41421356f;
    auto relax = [&](int i, int x, int y, int dx, int dy, float w) {
        const int nx = x + dx, ny = y + dy;
        if (b.contains(nx, ny)) dist[i] = std::min(dist[i], dist[g.index(nx, ny)] + w);
    };
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) {
            const int i = g.index(x, y);
            relax(i, x, y, -1, 0, 1.0f);
            relax(i, x, y, 0, -1, 1.0f);
            relax(i, x, y, -1, -1, kDiagonal);
            relax(i, x, y, 1, -1, kDiagonal);
        }
    for (int y = b.y1 - 1; y >= b.y0; --y)
        for (int x = b.x1 - 1; x >= b.x0; --x) {
            const int i = g.index(x, y);
            relax(i, x, y, 1, 0, 1.0f);
            relax(i, x, y, 0, 1, 1.0f);
            relax(i, x, y, 1, 1, kDiagonal);
            relax(i, x, y, -1, 1, kDiagonal);
        }
}

}  // namespace

bool ViewGainCache::matches(const BeliefMap& belief, const ViewParams& p) const {
    return g_ == belief.geometry() && revision_ == belief.revision() && !epoch_.empty() && p.laser_range_m == params_.laser_range_m &&
           p.rays == params_.rays && p.max_unknown_m == params_.max_unknown_m && p.retry_distance_factor == params_.retry_distance_factor;
}

void ViewGainCache::reset(const BeliefMap& belief, const ViewParams& p) {
    g_ = belief.geometry();
    params_ = p;
    revision_ = belief.revision();
    blocks_x_ = (g_.width + kBlock - 1) / kBlock;
    blocks_y_ = (g_.height + kBlock - 1) / kBlock;
    // A cell in a block k blocks away (Chebyshev) from a changed cell's lies at least
    // (k - 1) kBlock cells from it; rays read cells whose centres lie within the range.
    reach_blocks_ = static_cast<int>(std::floor((p.laser_range_m / g_.resolution_m + 1.0) / kBlock)) + 1;
    epoch_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 1);
    computed_.assign(static_cast<std::size_t>(g_.size()), 0);
    gain_.assign(static_cast<std::size_t>(g_.size()), 0);
    dirty_.assign(epoch_.size(), 0);
}

int ViewGainCache::block_of(int i) const {
    const Cell c = g_.cell_of_index(i);
    return c.y / kBlock * blocks_x_ + c.x / kBlock;
}

void ViewGainCache::note_changes(const BeliefMap& belief, const std::vector<int>& cells) {
    if (epoch_.empty() || !(g_ == belief.geometry())) return;  // nothing kept yet
    std::vector<int> blocks;
    for (int i : cells) {
        if (i < 0 || i >= g_.size()) continue;
        const int b = block_of(i);
        if (!dirty_[b]) {
            dirty_[b] = 1;
            blocks.push_back(b);
        }
    }
    for (int b : blocks) {
        dirty_[b] = 0;
        const int bx = b % blocks_x_, by = b / blocks_x_;
        for (int y = std::max(by - reach_blocks_, 0); y <= std::min(by + reach_blocks_, blocks_y_ - 1); ++y)
            for (int x = std::max(bx - reach_blocks_, 0); x <= std::min(bx + reach_blocks_, blocks_x_ - 1); ++x) {
                std::uint32_t& e = epoch_[y * blocks_x_ + x];
                if (++e == 0) e = 1;  // 0 stands for "never computed"
            }
    }
    revision_ = belief.revision();
}

namespace {
// best_view's candidates in order of driving distance and the search that found them; they
// depend on the lattice and near_unknown, not on the fan.
struct ViewCandidates {
    std::vector<int> cells;
    GridDijkstra paths;
};

ViewCandidates view_candidates(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable, const std::vector<float>& near_unknown,
                               const ViewParams& params) {
    const GridGeometry& g = belief.geometry();
    // The start may lie outside the configuration space when an obstacle was seen late; it is
    // passable for its own first step.
    ViewCandidates out;
    const double min_cells = params.min_distance_m / g.resolution_m;
    const double range_cells = params.laser_range_m / g.resolution_m;
    out.paths = grid_dijkstra_inline(
        g, start, [&](int j) { return j == start || passable[j] != 0; },
        [&](int i, double d) {
            const Cell c = g.cell_of_index(i);
            if (d >= min_cells && c.x % params.lattice_cells == 0 && c.y % params.lattice_cells == 0 && near_unknown[i] <= range_cells)
                out.cells.push_back(i);
            return static_cast<int>(out.cells.size()) < params.max_candidates;
        });
    return out;
}

// best_view among the given candidates.
ViewChoice choose_view(const BeliefMap& belief, const ViewCandidates& found, const std::vector<float>& missed_from_m, const ViewParams& params,
                       ViewGainCache* cache, const std::vector<std::uint8_t>* left_out, WorkerThread* worker) {
    const GridGeometry& g = belief.geometry();
    ViewChoice best;
    const std::vector<int>& candidates = found.cells;
    const GridDijkstra& paths = found.paths;
    const std::vector<Vec2> fan = ray_fan(params.rays);
    if (cache) cache->prepare(belief, params);
    RaysIntoUnknown rays_into_unknown(belief, params);
    // The gains: from the cache where it holds them, else cast; the casts of many candidates on
    // two threads (chunks taken from a counter, each thread with its own marks; a gain is a
    // count of distinct cells, the same on either thread). Then the choice in candidate order.
    std::vector<int> gains(candidates.size(), 0), missing;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const int i = candidates[k];
        if (!cache || !cache->lookup(i, gains[k])) missing.push_back(static_cast<int>(k));
    }
    std::atomic<std::size_t> next_chunk{0};
    auto cast_chunks = [&] {
        CastScratch& scratch = cast_scratch(g.size());
        take_chunks(next_chunk, missing.size(), kCandidatesPerChunk, [&](std::size_t from, std::size_t to) {
            for (std::size_t m = from; m < to; ++m) {
                const int k = missing[m];
                const Vec2 p = g.center(candidates[k]);
                promised_cells(belief, p, missed_from_m, left_out, params, fan, scratch, scratch.cells, rays_into_unknown.from(p, params.rays, scratch.cast));
                gains[k] = static_cast<int>(scratch.cells.size());
            }
        });
    };
    if (worker && missing.size() >= 2 * kCandidatesPerChunk) run_both(worker, cast_chunks, cast_chunks);
    else cast_chunks();
    if (cache)
        for (const int k : missing) cache->store(candidates[k], gains[k]);
    double best_score = 0;
    int chosen = -1;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const int i = candidates[k], gain = gains[k];
        if (gain < params.min_gain) continue;
        const double d_m = paths.distance_cells[i] * g.resolution_m;
        const double score = static_cast<double>(gain) / (1.0 + d_m);
        if (score > best_score) {
            best_score = score;
            chosen = i;
            best.gain = gain;
            best.distance_m = d_m;
        }
    }
    if (chosen < 0) return best;
    promised_cells(belief, g.center(chosen), missed_from_m, left_out, params, fan, cast_scratch(g.size()), best.promised);
    for (int i = chosen; i >= 0; i = paths.parent[i]) best.cells.push_back(i);
    std::reverse(best.cells.begin(), best.cells.end());
    return best;
}

// best_view's checks of its inputs, then near_unknown_distances; false (and nothing computed)
// when start is no cell of the grid.
bool view_sources(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable, const std::vector<float>& missed_from_m,
                  const ViewParams& params, const std::vector<std::uint8_t>* left_out, std::vector<float>& near_unknown) {
    const GridGeometry& g = belief.geometry();
    require(static_cast<int>(passable.size()) == g.size() && static_cast<int>(missed_from_m.size()) == g.size(), "best_view: masks of the grid's size");
    require(params.rays > 0 && params.lattice_cells > 0 && params.max_candidates > 0, "best_view: bad parameters");
    if (start < 0 || start >= g.size()) return false;
    near_unknown_distances(belief, missed_from_m, left_out, params, near_unknown);
    return true;
}

}  // namespace

ViewChoice best_view(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable, const std::vector<float>& missed_from_m,
                     const ViewParams& params, ViewGainCache* cache, const std::vector<std::uint8_t>* left_out, WorkerThread* worker) {
    std::vector<float> near_unknown;
    if (!view_sources(belief, start, passable, missed_from_m, params, left_out, near_unknown)) return {};
    return choose_view(belief, view_candidates(belief, start, passable, near_unknown, params), missed_from_m, params, cache, left_out, worker);
}

ViewChoice best_view_coarse_then_dense(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable,
                                       const std::vector<float>& missed_from_m, ViewParams params, int dense_rays, ViewGainCache* coarse_cache,
                                       ViewGainCache* dense_cache, const std::vector<std::uint8_t>* left_out, WorkerThread* worker) {
    // best_view up to three times, its sources of unknown cells found once, and the lattice's
    // candidates once for both fans (neither depends on the fan).
    require(dense_rays > 0, "best_view: bad parameters");
    std::vector<float> near_unknown;
    if (!view_sources(belief, start, passable, missed_from_m, params, left_out, near_unknown)) return {};
    const ViewCandidates lattice = view_candidates(belief, start, passable, near_unknown, params);
    ViewChoice v = choose_view(belief, lattice, missed_from_m, params, coarse_cache, left_out, worker);
    if (!v.cells.empty()) return v;
    if (dense_rays > params.rays) {
        params.rays = dense_rays;
        v = choose_view(belief, lattice, missed_from_m, params, dense_cache, left_out, worker);
        if (!v.cells.empty()) return v;
    } else {
        dense_cache = coarse_cache;
    }
    if (!params.every_cell_last || params.lattice_cells <= 1) return v;
    params.lattice_cells = 1;
    return choose_view(belief, view_candidates(belief, start, passable, near_unknown, params), missed_from_m, params, dense_cache, left_out, worker);
}

}  // namespace coex
