#include "coexplore/uav/uav_planner.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <type_traits>
#include <chrono>
#include <cmath>
#include <limits>

#include "coexplore/map/box_fill.hpp"
#include "coexplore/map/claim.hpp"
#include "coexplore/map/grid_dijkstra.hpp"
#include "coexplore/map/span_fill.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/sensing/surface_heights.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

namespace {
// Bits [a, a + n) of a bit array (bit i % 64 of word i / 64) as bits 0 .. n - 1, n in [1, 64].
std::uint64_t bits_at(const ZeroedArray<std::uint64_t>& bits, int a, int n) {
    const std::size_t k = static_cast<std::size_t>(a) >> 6;
    const int off = a & 63;
    std::uint64_t v = bits[k] >> off;
    if (off != 0 && off + n > 64) v |= bits[k + 1] << (64 - off);
    return n == 64 ? v : v & ((std::uint64_t{1} << n) - 1);
}

// Whether any of bits [a, a + n) is set, n >= 1.
bool any_bits(const ZeroedArray<std::uint64_t>& bits, int a, int n) {
    for (int k = 0; k < n; k += 64)
        if (bits_at(bits, a + k, std::min(64, n - k)) != 0) return true;
    return false;
}

// Sets the bits of the window's cells of a bit array over the grid to set(i); the others keep
// theirs.
template <class Set>
void set_window_bits(ZeroedArray<std::uint64_t>& bits, const GridGeometry& g, const GridBox& w, Set&& set) {
    bits.ensure_size(static_cast<std::size_t>(g.size()) / 64 + 1);
    for (int y = w.y0; y < w.y1; ++y) {
        const int row = g.index(0, y);
        for (int i = row + w.x0; i < row + w.x1; ++i) {
            const std::uint64_t bit = std::uint64_t{1} << (i & 63);
            std::uint64_t& word = bits[static_cast<std::size_t>(i) >> 6];
            word = set(i) ? word | bit : word & ~bit;
        }
    }
}
// Summed-area counts over the window of the cells i with counted(i): entry (ly + 1) W + lx + 1
// (W = w.x1 - w.x0 + 1) holds the count over local cells [0, lx] x [0, ly]; the first row and
// column are zeros. The table keeps its memory between plans.
template <class Counted>
void count_table(std::vector<int>& table, const GridGeometry& g, const GridBox& w, Counted&& counted) {
    const int W = w.x1 - w.x0 + 1;
    table.resize(std::max(table.size(), static_cast<std::size_t>(W) * (w.y1 - w.y0 + 1)));
    std::fill_n(table.begin(), W, 0);
    for (int y = w.y0; y < w.y1; ++y) {
        int* const at = table.data() + static_cast<std::size_t>(y - w.y0 + 1) * W + 1;  // at[k]: cell w.x0 + k of this row
        const int* const above = at - W;
        const int first = g.index(w.x0, y);
        at[-1] = 0;
        int row = 0;
        for (int k = 0; k < W - 1; ++k) {
            row += counted(first + k) ? 1 : 0;
            at[k] = above[k] + row;
        }
    }
}
}  // namespace

const char* to_string(UavSelector s) {
    switch (s) {
        case UavSelector::None: return "";
        case UavSelector::Primitive: return "primitive";
        case UavSelector::Global: return "global";
    }
    return "unknown";
}

const char* to_string(UavFailure f) {
    switch (f) {
        case UavFailure::None: return "";
        case UavFailure::GlobalTargetUnreachable: return "the global target cannot be reached without entering no-fly cells";
        case UavFailure::NothingToExplore: return "no primitive scores above zero and no frontier is left";
    }
    return "unknown";
}

UavPlanner::UavPlanner(UavPlannerParams params) : params_(params), camera_(params.camera) {
    require(params.accel_levels >= 2 && params.depth >= 1 && params.tau_s > 0 && params.max_speed_mps > 0 &&
                params.max_accel_mps2 > 0 && params.camera_samples >= 1,
            "UavPlanner: bad primitive parameters");
    require(params.rho > 0 || params.r_accel > 0, "UavPlanner: cost weights must not both be zero");
    require(params.global_rate_factor >= 0, "UavPlanner: global_rate_factor must not be negative");
    require(params.commit_s >= 0 && params.commit_s <= params.tau_s, "UavPlanner: commit_s must lie in [0, tau_s]");
    params_.camera.altitude_m = params.altitude_m;
    camera_ = DepthCamera(params_.camera);
}

bool UavPlanner::flyable_cell(CellState s, float h) const {
    if (s == CellState::Outside) return false;
    if (s == CellState::Unknown) return params_.airspace_free;
    if (s == CellState::Occupied) {
        if (h < 0) return params_.airspace_free;  // height not seen yet
        return h <= params_.altitude_m - params_.no_fly_margin_m;
    }
    return true;
}

bool UavPlanner::flyable(const BeliefMap& belief, int i) const { return flyable_cell(belief.state(i), belief.height_m(i)); }

double UavPlanner::cell_gain(const BeliefMap& belief, const FrontierMap& frontiers, int i) const {
    switch (frontiers.type(i)) {
        case FrontierType::A: return params_.w_a;
        case FrontierType::B: return params_.w_b;
        // The index is the frontier map's, unchecked there too: no bounds check per cell of
        // the window pass below.
        default: return belief.states()[static_cast<std::size_t>(i)] == CellState::Unknown ? params_.w_u : 0.0;
    }
}

bool UavPlanner::flyable_once_seen(const BeliefMap& belief, int i) const { return belief.state(i) == CellState::Unknown || flyable(belief, i); }

bool UavPlanner::BlockedCounts::clear(int x0, int x1, int y0, int y1) const {
    if (x0 < w.x0 || y0 < w.y0 || x1 >= w.x1 || y1 >= w.y1) return false;
    const int W = w.x1 - w.x0 + 1;
    x0 -= w.x0, x1 -= w.x0 - 1, y0 -= w.y0, y1 -= w.y0 - 1;
    return table[y1 * W + x1] - table[y0 * W + x1] - table[y1 * W + x0] + table[y0 * W + x0] == 0;
}

bool UavPlanner::segment_flyable(const BeliefMap& belief, const UavState& s, Vec2 a, double t0, double t1, bool once_seen,
                                 const BlockedCounts* blocked) const {
    const GridGeometry& g = belief.geometry();
    const double tau = t1 - t0;
    if (tau < 0) return true;
    const UavState from = propagate(s, a, t0);
    // The counts are of the cells not flyable once seen, which with airspace_free are the
    // cells not flyable.
    if (blocked && (once_seen || params_.airspace_free)) {
        // Each axis is a parabola over [0, tau]: its range is that of the ends and of the vertex
        // when it lies inside. The samples below are computed by the same formula, so they lie
        // in the range up to rounding, and a cell more on each side holds them.
        auto range = [&](double p, double v, double acc, double& lo, double& hi) {
            const double end = p + v * tau + 0.5 * acc * tau * tau;
            lo = std::min(p, end), hi = std::max(p, end);
            if (acc != 0) {
                const double t = -v / acc;
                if (t > 0 && t < tau) {
                    const double top = p + v * t + 0.5 * acc * t * t;
                    lo = std::min(lo, top), hi = std::max(hi, top);
                }
            }
        };
        double x0, x1, y0, y1;
        range(from.p.x, from.v.x, a.x, x0, x1);
        range(from.p.y, from.v.y, a.y, y0, y1);
        const Cell lo = g.cell_at({x0, y0}), hi = g.cell_at({x1, y1});
        if (blocked->clear(lo.x - 1, hi.x + 1, lo.y - 1, hi.y + 1)) return true;
    }
    const double speed = std::max(std::hypot(from.v.x, from.v.y), std::hypot(from.v.x + a.x * tau, from.v.y + a.y * tau)) + 0.5 * std::hypot(a.x, a.y) * tau;
    const int n = std::max(2, static_cast<int>(std::ceil(speed * tau / (0.5 * g.resolution_m))));
    for (int k = 0; k <= n; ++k) {
        const UavState q = propagate(from, a, tau * k / n);
        const Cell c = g.cell_at(q.p);
        if (!g.contains(c)) return false;
        const int i = g.index(c);
        if (!(once_seen ? flyable_once_seen(belief, i) : flyable(belief, i))) return false;
    }
    return true;
}

bool UavPlanner::stop_flyable(const BeliefMap& belief, const UavState& s, double decel_mps2) const {
    const double speed = std::hypot(s.v.x, s.v.y);
    if (speed == 0) return segment_flyable(belief, s, {}, 0, 0);
    // The stop is the primitive of acceleration -decel v / |v| over |v| / decel.
    return segment_flyable(belief, s, {-decel_mps2 * s.v.x / speed, -decel_mps2 * s.v.y / speed}, 0, speed / decel_mps2);
}

Vec2 UavPlanner::saturated(Vec2 v0, Vec2 a) const {
    // The end velocity v0 + a tau projected onto the disc |v| <= max_speed (a radial scaling):
    // the projection onto a convex set does not move points closer to it apart, so with |v0|
    // within the limit the new acceleration is no longer than a.
    const double tau = params_.tau_s, vmax = params_.max_speed_mps;
    const Vec2 v{v0.x + a.x * tau, v0.y + a.y * tau};
    const double speed = std::hypot(v.x, v.y);
    if (speed <= vmax) return a;
    const double k = vmax / speed;
    return {(v.x * k - v0.x) / tau, (v.y * k - v0.y) / tau};
}

bool UavPlanner::primitive_flyable(const BeliefMap& belief, const UavState& s, Vec2 a, int depth, const BlockedCounts* blocked) const {
    const double tau = params_.tau_s;
    if (params_.airspace_free || params_.commit_s <= 0) return segment_flyable(belief, s, a, 0, tau, false, blocked);
    // commit_s (<= tau): the deeper primitives start after the first one, when the UAV will have
    // replanned; a first one flies its first commit_s over flyable cells and can stop over them
    // from there.
    if (depth > 1) return segment_flyable(belief, s, a, 0, tau, true, blocked);
    const double h = params_.commit_s;
    return segment_flyable(belief, s, a, 0, h) && stop_flyable(belief, propagate(s, a, h), params_.max_accel_mps2) &&
           segment_flyable(belief, s, a, h, tau, true, blocked);
}

GridBox UavPlanner::window(const BeliefMap& belief, const UavState& uav) const {
    // What plan() reads: the footprints of the tree's camera samples and of the hover poses over
    // frontier cells, and the neighbours of frontier cells. Along an untrimmed primitive the
    // speed on each axis is linear in time between its start and its end, so it stays within
    // max(|v0|, max_speed) on the first level and max_speed on the others.
    const GridGeometry& g = belief.geometry();
    const double v0 = std::max(std::abs(uav.v.x), std::abs(uav.v.y));
    const double reach_m = params_.tau_s * (std::max(v0, params_.max_speed_mps) + (params_.depth - 1) * params_.max_speed_mps);
    const Vec2 half = camera_.footprint_half_extent_m();
    const int margin = static_cast<int>(std::ceil((reach_m + std::max(half.x, half.y)) / g.resolution_m)) + 2;
    GridBox core = belief.known_box();
    const Cell c = g.cell_at(uav.p);
    if (g.contains(c)) core = core.with(c.x, c.y);
    if (core.empty()) return core;
    return {std::max(0, core.x0 - margin), std::max(0, core.y0 - margin), std::min(g.width, core.x1 + margin), std::min(g.height, core.y1 + margin)};
}

void UavPlanner::note_changes(const BeliefMap& belief, const std::vector<int>& changed) {
    if (!reach_valid_ || &belief != reach_belief_) return;
    const GridGeometry& g = belief.geometry();
    for (int i : changed) {
        if (i < 0 || i >= g.size()) continue;
        const bool fly = flyable(belief, i);
        const Cell c = g.cell_of_index(i);
        if (!fly && i != reach_start_ && reach_window_.contains(c.x, c.y) && reach_[i]) {
            reach_valid_ = false;  // a cell of the component lost its flyability: it may split
            pending_.clear();
            return;
        }
        if (fly) pending_.push_back(i);
        if (i == reach_start_ && !fly) reach_start_flyable_ = false;  // the component may hang on it now
    }
    if (pending_.size() > static_cast<std::size_t>(g.size()) / 4) {  // plans without a fill for long: start anew
        reach_valid_ = false;
        pending_.clear();
        return;
    }
    reach_revision_ = belief.revision();
}

void UavPlanner::flood_flyable(const BeliefMap& belief, Vec2 from, const GridBox& window) {
    // grid_route moves 8-connected without cutting corners: a diagonal step needs both cells
    // beside it flyable, and then the 4-connected route through either reaches the same cell.
    // So its component is the 4-connected one over the flyable cells.
    const GridGeometry& g = belief.geometry();
    const Cell s = g.cell_at(from);
    const int start = window.contains(s.x, s.y) ? g.index(s) : -1;  // grid_route starts at the UAV's cell whatever it is
    auto open = [&](int i, int x, int y) { return window.contains(x, y) && !reach_[i] && (i == start || flyable(belief, i)); };
    auto mark = [&](int i) { reach_[i] = 1; };
    // Kept from the last plan when no cell of it lost its flyability, every change was noted,
    // the window only grew and the start is the same (or both starts are flyable cells of it):
    // the old component then lies in the new one, and every cell the new one adds is reached
    // from it through a cell noted as changed or across the old window's edge, whence the fills
    // below start. The union is the new component, as a fill anew would give it.
    const bool same_start = start == reach_start_ || (reach_start_flyable_ && start >= 0 && reach_window_.contains(s.x, s.y) && reach_[start] &&
                                                      flyable(belief, start));
    const bool keep = reach_valid_ && reach_belief_ == &belief && reach_revision_ == belief.revision() &&
                      reach_.size() == static_cast<std::size_t>(g.size()) && !reach_window_.empty() && window.contains(reach_window_) && start >= 0 &&
                      same_start;
    if (!keep) {
        reach_.ensure_size(static_cast<std::size_t>(g.size()));
        fill_box(g, window, std::uint8_t{0}, reach_);
        if (start >= 0) span_fill(g, start, open, mark, fill_stack_);
    } else {
        const GridBox& old = reach_window_;
        // The cells new to the window start unreached: the rows below and above the old window,
        // and beside it on its rows.
        fill_box(g, GridBox{window.x0, window.y0, window.x1, old.y0}, std::uint8_t{0}, reach_);
        fill_box(g, GridBox{window.x0, old.y1, window.x1, window.y1}, std::uint8_t{0}, reach_);
        fill_box(g, GridBox{window.x0, old.y0, old.x0, old.y1}, std::uint8_t{0}, reach_);
        fill_box(g, GridBox{old.x1, old.y0, window.x1, old.y1}, std::uint8_t{0}, reach_);
        auto next_to_reached = [&](int i) {
            const Cell c = g.cell_of_index(i);
            for (int k = 0; k < 4; ++k) {
                const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
                if (window.contains(nx, ny) && reach_[g.index(nx, ny)]) return true;
            }
            return false;
        };
        for (int i : pending_) {
            const Cell c = g.cell_of_index(i);
            if (open(i, c.x, c.y) && next_to_reached(i)) span_fill(g, i, open, mark, fill_stack_);
        }
        if (!(window == old)) {
            // Across the old window's edge: from each reached cell on it.
            auto across = [&](int x, int y, int nx, int ny) {
                if (old.contains(nx, ny) || !window.contains(nx, ny) || !reach_[g.index(x, y)]) return;
                const int n = g.index(nx, ny);
                if (open(n, nx, ny)) span_fill(g, n, open, mark, fill_stack_);
            };
            for (int x = old.x0; x < old.x1; ++x) {
                across(x, old.y0, x, old.y0 - 1);
                across(x, old.y1 - 1, x, old.y1);
            }
            for (int y = old.y0; y < old.y1; ++y) {
                across(old.x0, y, old.x0 - 1, y);
                across(old.x1 - 1, y, old.x1, y);
            }
        }
    }
    reach_valid_ = start >= 0;
    reach_belief_ = &belief;
    reach_revision_ = belief.revision();
    reach_window_ = window;
    reach_start_ = start;
    reach_start_flyable_ = start >= 0 && flyable(belief, start);
    pending_.clear();
}

std::vector<Vec2> UavPlanner::grid_route(const BeliefMap& belief, Vec2 from, Vec2 to) {
    // A* over flyable cells, 8-connected without cutting corners, Euclidean heuristic.
    const GridGeometry& g = belief.geometry();
    const int s = g.index(g.cell_at(from)), t = g.index(g.cell_at(to));
    const Cell goal = g.cell_of_index(t);
    GridDijkstra& r = route_search_;
    grid_astar_into(
        g, s, [&](int j) { return flyable(belief, j); }, [&](int i, double) { return i != t; },
        [&](int i) {
            const Cell a = g.cell_of_index(i);
            return std::hypot(a.x - goal.x, a.y - goal.y);
        },
        1e-9, r);
    if (r.parent[t] < 0 && s != t) return {};
    std::vector<Vec2> route;
    for (int i = t; i != -1; i = r.parent[i]) route.push_back(g.center(i));
    std::reverse(route.begin(), route.end());
    route.front() = from;
    return route;
}

UavPlan UavPlanner::plan(const BeliefMap& belief, const FrontierMap& frontiers, const UavState& uav, const Vec2* ugv_target,
                         const std::vector<std::uint8_t>* hopeless, const std::vector<std::uint8_t>* left_to_ugv,
                         const std::vector<float>* gain_weights, UavTargets targets, const std::vector<std::uint8_t>* raised) {
    const auto t0 = std::chrono::steady_clock::now();
    const GridGeometry& g = belief.geometry();
    const GridBox w = window(belief, uav);
    const std::size_t grid_cells = static_cast<std::size_t>(g.size());
    seen_count_.ensure_size(grid_cells);
    UavPlan out;
    std::vector<std::vector<int>> children(1);  // children[0]: of the root; children[k + 1]: of primitive k
    // The tree, grown level by level; children only from primitives that survive trimming.
    std::vector<Vec2> accels;
    for (int ix = 0; ix < params_.accel_levels; ++ix)
        for (int iy = 0; iy < params_.accel_levels; ++iy) {
            const double step = 2.0 * params_.max_accel_mps2 / (params_.accel_levels - 1);
            accels.push_back({-params_.max_accel_mps2 + ix * step, -params_.max_accel_mps2 + iy * step});
        }
    const int W = w.x1 - w.x0 + 1;  // the row length of the summed-area tables over the window
    // The window's cells not flyable once seen, counted (BlockedCounts): most paths of the
    // tree pass over none, and then need no look at their cells.
    const BlockedCounts blocked = [&] {
        const CellState* const state = belief.states().data();
        const float* const height = belief.heights_m().data();
        count_table(blocked_count_, g, w, [&](int i) {
            // !flyable_once_seen, without the belief's bounds checks (the window lies in the map).
            return state[i] != CellState::Unknown && !flyable_cell(state[i], height[i]);
        });
        return BlockedCounts{blocked_count_.data(), w};
    }();
    // The children of a primitive (the root for parent -1), appended to `into` in the order of
    // the levels; each depends on its parent's end state only, so the parents of a level may be
    // taken by either thread.
    auto grow_children = [&](int parent, int d, std::vector<Primitive>& into) {
        const UavState start = parent < 0 ? uav : out.tree[parent].end;
        const std::size_t first_child = into.size();
        for (const Vec2& level : accels) {
            const Vec2 a = params_.saturate_speed ? saturated(start.v, level) : level;
            if (params_.saturate_speed && std::any_of(into.begin() + static_cast<std::ptrdiff_t>(first_child), into.end(),
                                                      [&](const Primitive& q) { return q.accel.x == a.x && q.accel.y == a.y; }))
                continue;  // a sibling's duplicate
            Primitive p;
            p.parent = parent;
            p.depth = d;
            p.accel = a;
            p.start = start;
            p.end = propagate(start, a, params_.tau_s);
            // Speed is linear in time, so convex along the primitive: the end state bounds
            // it (the paper's Fig. 3 trimming, per axis; with saturate_speed, of the speed).
            if (params_.saturate_speed ? std::hypot(p.end.v.x, p.end.v.y) > params_.max_speed_mps * (1 + 1e-9)
                                       : std::abs(p.end.v.x) > params_.max_speed_mps + 1e-12 || std::abs(p.end.v.y) > params_.max_speed_mps + 1e-12)
                p.trimmed = TrimReason::Speed;
            else if (!g.contains_point(p.end.p)) p.trimmed = TrimReason::LeavesMap;
            else if (!primitive_flyable(belief, start, a, d, &blocked)) p.trimmed = TrimReason::NoFly;
            into.push_back(p);
        }
    };
    // Appends a level's primitives to the tree, with their ids in children and next.
    auto add_level = [&](const std::vector<Primitive>& level, std::vector<int>& next) {
        for (const Primitive& p : level) {
            const int id = static_cast<int>(out.tree.size());
            out.tree.push_back(p);
            children.emplace_back();
            children[p.parent + 1].push_back(id);
            if (p.trimmed == TrimReason::None) next.push_back(id);
            else ++out.trimmed;
        }
    };
    // Level d's children of the parents `level_parents`, one list per parent; by chunks of
    // parents taken from `next_parent` (grow_level may run on both threads at once).
    std::vector<int> level_parents;
    std::vector<std::vector<Primitive>> by_parent;
    std::atomic<std::size_t> next_parent{0};
    auto grow_level = [&](int d) {
        take_chunks(next_parent, level_parents.size(), 1, [&](std::size_t from, std::size_t to) {
            for (std::size_t k = from; k < to; ++k) grow_children(level_parents[k], d, by_parent[k]);
        });
    };
    auto start_level = [&](std::vector<int>&& parents) {
        level_parents = std::move(parents);
        by_parent.assign(level_parents.size(), {});
        next_parent.store(0, std::memory_order_relaxed);
    };
    auto end_level = [&] {
        std::vector<int> next;
        for (const std::vector<Primitive>& level : by_parent) add_level(level, next);
        return next;
    };
    auto fill_gains = [&] {
        // Gain along each path, counting every cell once (a cell counts on its first sighting on the
        // way from the root), and the LQMT cost (Eq. cost) of constant-acceleration pieces.
        // Eq. UAV_info_gain weight of every cell, looked up once per plan.
        // The cells given up on (hopeless) and those left to others (left_to_ugv) gain nothing; the
        // rest are weighted by gain_weights. Only the window is read (window()).
        // cell_gain in passes over the window's rows (the same values): w_u at unknown cells and 0
        // at the others, then the frontier cells' weights (they are known cells), then the
        // weights and the cells of no gain.
        gain_.ensure_size(grid_cells);
        double* const gain = gain_.data();
        const CellState* const state = belief.states().data();
        const double w_u = params_.w_u;
        for (int y = w.y0; y < w.y1; ++y)
            for (int i = g.index(w.x0, y), end = g.index(w.x1, y); i < end; ++i) gain[i] = state[i] == CellState::Unknown ? w_u : 0.0;
        for (int i : frontiers.cells()) {
            const Cell c = g.cell_of_index(i);
            if (w.contains(c.x, c.y)) gain[i] = cell_gain(belief, frontiers, i);
        }
        for (int y = w.y0; y < w.y1; ++y) {
            const int first = g.index(w.x0, y), end = g.index(w.x1, y);
            if (gain_weights) {
                const float* const weight = gain_weights->data();
                for (int i = first; i < end; ++i) gain[i] *= static_cast<double>(weight[i]);
            }
            for (const std::vector<std::uint8_t>* none : {hopeless, left_to_ugv})
                if (none)
                    for (int i = first; i < end; ++i)
                        if ((*none)[static_cast<std::size_t>(i)]) gain[i] = 0.0;
        }
        if (hopeless) {
            // A frontier cell of either type whose unknown neighbours are all hopeless cannot be
            // resolved by flying over it (else the UAV shuttles over it for ever).
            for (int i : frontiers.cells()) {
                const Cell c = g.cell_of_index(i);
                bool hope = false;
                for (int k = 0; k < 4 && !hope; ++k) {
                    const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
                    hope = g.contains(nx, ny) && belief.state(g.index(nx, ny)) == CellState::Unknown && !(*hopeless)[g.index(nx, ny)];
                }
                if (!hope) gain_[i] = 0.0;
            }
        }
        if (ugv_target) {
            claim_.ensure_size(grid_cells);
            fill_box(g, w, std::uint8_t{0}, claim_);
            // The UGV's claim (Sec. 3.2, "left to the UGV"): frontier A, and with claim_unknown the
            // unknown cells, around its target.
            mark_claim(
                g, *ugv_target, params_.ugv_claim_radius_m,
                [&](int i) { return frontiers.type(i) == FrontierType::A || (params_.claim_unknown && belief.state(i) == CellState::Unknown); }, claim_);
            for (int y = w.y0; y < w.y1; ++y)
                for (int x = w.x0; x < w.x1; ++x)
                    if (claim_[g.index(x, y)]) gain_[g.index(x, y)] = 0.0;
        }
        set_window_bits(gain_nonzero_, g, w, [&](int i) { return gain_[i] != 0.0; });
        // Summed-area counts of those cells over the window: a footprint without any adds
        // nothing to a path's gain (the rectangles' scoring skips it).
        count_table(nonzero_count_, g, w, [&](int i) { return gain_[i] != 0.0; });
    };
    // gain += gain_[i] for i = a, ..., b in order, skipping the cells of no gain (gain_nonzero_:
    // every gain is +0.0 or positive, and x + 0.0 == x, so the same sum, bit for bit).
    auto add_gains = [&](double& gain, int a, int b) {
        for (int k = a >> 6; k <= b >> 6; ++k) {
            std::uint64_t bits = gain_nonzero_[static_cast<std::size_t>(k)];
            if (k == a >> 6) bits &= ~std::uint64_t{0} << (a & 63);
            if (k == b >> 6) bits &= ~std::uint64_t{0} >> (63 - (b & 63));
            for (; bits != 0; bits &= bits - 1) gain += gain_[(k << 6) + std::countr_zero(bits)];
        }
    };
    // Sum over the cell range [x0, x1] x [y0, y1], clipped to the window, of a summed-area table
    // over the window (entry (ly + 1) W + lx + 1 holds the sum over local cells [0, lx] x [0, ly]).
    auto window_sum = [&](const auto& table, int x0, int x1, int y0, int y1) {
        x0 = std::max(x0, w.x0) - w.x0, x1 = std::min(x1, w.x1 - 1) - w.x0;
        y0 = std::max(y0, w.y0) - w.y0, y1 = std::min(y1, w.y1 - 1) - w.y0;
        using Value = std::decay_t<decltype(table[0])>;
        if (x0 > x1 || y0 > y1) return Value{0};
        return table[(y1 + 1) * W + x1 + 1] - table[y0 * W + x1 + 1] - table[(y1 + 1) * W + x0] + table[y0 * W + x0];
    };
    const float* surface = nullptr;  // expected surface heights, when predicting with them
    if (params_.unseen_obstacle_height_m >= 0) {
        surface_m_.ensure_size(grid_cells);
        surface = surface_m_.data();
        raised = nullptr;  // the heights include the raised cells' expectation
    }
    auto prediction_tables = [&] {
        if (surface) {
            expected_surface_heights(belief, static_cast<float>(params_.unseen_obstacle_height_m), w, surface_m_.data());
        } else if (raised) {
            // Summed-area counts of the raised cells over the window: most footprints hold none,
            // and keep every cell without a look at each.
            count_table(raised_count_, g, w, [&](int i) { return (*raised)[static_cast<std::size_t>(i)] != 0; });
            set_window_bits(raised_bits_, g, w, [&](int i) { return (*raised)[static_cast<std::size_t>(i)] != 0; });
        }
    };
    // The first level here (a few primitives), then the deeper levels' parents by chunks on
    // both threads, the worker first building the prediction's tables and this thread filling
    // the cell gains: disjoint state (the tables, raised_count_ and surface_m_ there; gain_ and
    // claim_ here; each parent's children in by_parent[k] by the thread that took k).
    start_level({-1});
    grow_level(1);
    std::vector<int> parents = end_level();
    if (params_.depth == 1) {
        run_both(worker_, prediction_tables, fill_gains);
    }
    for (int d = 2; d <= params_.depth; ++d) {
        start_level(std::move(parents));
        if (d == 2) {
            run_both(
                worker_,
                [&] {
                    prediction_tables();
                    grow_level(d);
                },
                [&] {
                    fill_gains();
                    grow_level(d);
                });
        } else {
            run_both(worker_, [&] { grow_level(d); }, [&] { grow_level(d); });
        }
        parents = end_level();
    }
    out.primitives = static_cast<int>(out.tree.size());
    // What a pose at p is predicted to see: the footprint, less the raised cells beyond their
    // tops' footprint (surface_in_view at raised_top_m), or by the expected heights.
    auto predict = [&](Vec2 p, std::vector<int>& cells) {
        if (!raised) {
            camera_.predicted_cells(g, p, surface, cells);
            return;
        }
        camera_.footprint_cells(g, p, cells);
        int x0, x1, y0, y1;
        camera_.footprint_range(g, p, x0, x1, y0, y1);
        if (window_sum(raised_count_, x0, x1, y0, y1) == 0) return;
        std::erase_if(cells, [&](int i) { return (*raised)[i] && !camera_.surface_in_view(p, g.center(i), params_.raised_top_m); });
    };
    // The tree walked depth first from the root: see(pose, depth, gain) adds to gain what a camera
    // pose of a primitive at that depth newly sees on its path, forget(depth) drops that
    // primitive's poses once its subtree is done. Only the subtrees of first-level primitives
    // children[0][begin, end) are walked.
    auto score_tree = [&](auto&& see, auto&& forget, std::size_t begin, std::size_t end) {
        auto visit = [&](auto& self, int id, double gain, double cost) -> void {
            Primitive& p = out.tree[id];
            for (int k = 1; k <= params_.camera_samples; ++k) see(propagate(p.start, p.accel, params_.tau_s * k / params_.camera_samples).p, p.depth, gain);
            cost += (params_.r_accel * (p.accel.x * p.accel.x + p.accel.y * p.accel.y) + params_.rho) * params_.tau_s;
            p.info_gain = gain;
            p.cost = cost;
            p.score = gain / cost;
            for (int child : children[id + 1])
                if (out.tree[child].trimmed == TrimReason::None) self(self, child, gain, cost);
            forget(p.depth);
        };
        for (std::size_t k = begin; k < end; ++k)
            if (out.tree[children[0][k]].trimmed == TrimReason::None) visit(visit, children[0][k], 0.0, 0.0);
    };
    // The primitives' gains (Sec. 3.2, Eq. UAV_info_gain over LQMT cost) in the subtrees of
    // children[0][begin, end): by rectangles, each part with its own sightings (two parts may run
    // at once); cell by cell, one part at a time (one count per cell).
    const bool by_cells = surface || !params_.rectangle_gains;
    auto score_primitives = [&](std::size_t begin, std::size_t end) {
        if (by_cells) {
            // Cell by cell: a count per cell of the sightings on the path so far.
            std::vector<std::vector<int>> counted_at(static_cast<std::size_t>(params_.depth) + 1);
            // The cells under the UAV now are seen already: they count for no primitive.
            std::vector<int> here;
            predict(uav.p, here);
            for (int c : here) ++seen_count_[c];
            score_tree(
                [&](Vec2 q, int depth, double& gain) {
                    predict(q, footprint_);
                    for (int c : footprint_) {
                        if (seen_count_[c]++ == 0) gain += gain_[c];
                        counted_at[depth].push_back(c);
                    }
                },
                [&](int depth) {
                    for (int c : counted_at[depth]) --seen_count_[c];
                    counted_at[depth].clear();
                },
                begin, end);
            for (int c : here) --seen_count_[c];
        } else {
            // The flat footprint is a rectangle of cells, and a raised cell is predicted seen only in
            // the smaller rectangle of its top's view (surface_in_view at raised_top_m, separable in
            // x and y): a cell is new to a path when no earlier rectangle on it (for a raised cell:
            // no earlier top view) holds it. Each footprint's new cells are added in the order of
            // the count above (rows, then columns), so the sums are the same, bit for bit, without
            // a count per cell.
            struct Sight {
                int x0, x1, y0, y1;      // the footprint's cells
                int tx0, tx1, ty0, ty1;  // the raised cells' view within it (when `raised`)
                Vec2 p;
                bool raised;  // its rectangle holds raised cells
            };
            std::vector<Sight> sights;  // the UAV's pose now, then the samples along the path
            sights.reserve(static_cast<std::size_t>(params_.depth * params_.camera_samples) + 1);
            const double top = params_.raised_top_m;
            auto push_sight = [&](Vec2 p) {
                Sight s{0, -1, 0, -1, 0, -1, 0, -1, p, false};
                camera_.footprint_range(g, p, s.x0, s.x1, s.y0, s.y1);
                s.raised = raised && window_sum(raised_count_, s.x0, s.x1, s.y0, s.y1) != 0;
                if (s.raised) {
                    s.tx0 = s.ty0 = std::numeric_limits<int>::max();
                    s.tx1 = s.ty1 = std::numeric_limits<int>::min();
                    for (int x = s.x0; x <= s.x1; ++x)
                        if (camera_.surface_in_view(p, Vec2{g.center(Cell{x, 0}).x, p.y}, top)) s.tx0 = std::min(s.tx0, x), s.tx1 = std::max(s.tx1, x);
                    for (int y = s.y0; y <= s.y1; ++y)
                        if (camera_.surface_in_view(p, Vec2{p.x, g.center(Cell{0, y}).y}, top)) s.ty0 = std::min(s.ty0, y), s.ty1 = std::max(s.ty1, y);
                }
                sights.push_back(s);
            };
            std::vector<std::pair<int, int>> runs;  // of a band of rows: the columns earlier footprints cover
            std::vector<std::uint8_t> cover;        // of a row with raised cells wider than 64: 1 in an earlier footprint, 2 in an earlier top view
            std::vector<std::pair<int, int>> fresh;  // of a band of rows: the columns no earlier footprint covers
            auto add_new_cells = [&](double& gain) {
                const std::size_t before = sights.size() - 1;
                const Sight& s = sights.back();
                if (const int n = s.x1 - s.x0 + 1; n <= 64) {
                    // A footprint's row fits in 64 cells (at the usual resolutions): each row as
                    // bits, bit k for column s.x0 + k. The earlier rectangles on the row are marked
                    // in two words (0: footprints, 1: top views); the cells that gain and no
                    // earlier rectangle covers (for a raised cell: no earlier top view, and within
                    // this one's) are added from the left, the order of the runs below, so the
                    // same sum (the zeros skipped add nothing).
                    auto columns = [&](int from, int to) {  // columns [from, to] of the row, as bits from s.x0
                        if (from > to) return std::uint64_t{0};  // an empty top view (INT_MAX, INT_MIN)
                        from = std::max(from, s.x0) - s.x0;
                        to = std::min(to, s.x1) - s.x0;
                        return from <= to ? (~std::uint64_t{0} >> (63 - to)) & (~std::uint64_t{0} << from) : std::uint64_t{0};
                    };
                    for (int y = s.y0; y <= s.y1; ++y) {
                        const int first = g.index(s.x0, y);
                        const std::uint64_t row_raised = s.raised ? bits_at(raised_bits_, first, n) : 0;
                        std::uint64_t word[2] = {0, 0};
                        for (std::size_t j = 0; j < before; ++j) {
                            const Sight& e = sights[j];
                            if (y >= e.y0 && y <= e.y1) word[0] |= columns(e.x0, e.x1);
                            if (row_raised != 0 && e.raised && y >= e.ty0 && y <= e.ty1) word[1] |= columns(e.tx0, e.tx1);
                        }
                        const std::uint64_t top_view = row_raised != 0 && y >= s.ty0 && y <= s.ty1 ? columns(s.tx0, s.tx1) : 0;
                        std::uint64_t take = bits_at(gain_nonzero_, first, n) & ((row_raised & top_view & ~word[1]) | (~row_raised & ~word[0]));
                        for (; take != 0; take &= take - 1) gain += gain_[first + std::countr_zero(take)];
                    }
                    return;
                }
                // Wider footprints:
                // Bands of rows over which the same earlier footprints cover the row: their uncovered
                // runs are found once per band.
                int band_end = s.y0 - 1;
                for (int y = s.y0; y <= s.y1; ++y) {
                    const int row = g.index(0, y);
                    if (y > band_end) {
                        band_end = s.y1;
                        runs.clear();
                        for (std::size_t j = 0; j < before; ++j) {
                            const Sight& e = sights[j];
                            if (e.y0 > y) band_end = std::min(band_end, e.y0 - 1);  // covers from e.y0 on
                            if (y < e.y0 || y > e.y1) continue;
                            band_end = std::min(band_end, e.y1);  // covers up to e.y1
                            if (e.x1 >= s.x0 && e.x0 <= s.x1) runs.emplace_back(e.x0, e.x1);
                        }
                        std::sort(runs.begin(), runs.end());
                        fresh.clear();
                        int x = s.x0;
                        for (const auto& [from, to] : runs) {
                            if (from > x) fresh.emplace_back(x, std::min(from - 1, s.x1));
                            x = std::max(x, to + 1);
                        }
                        if (x <= s.x1) fresh.emplace_back(x, s.x1);
                    }
                    if (!s.raised || !any_bits(raised_bits_, row + s.x0, s.x1 - s.x0 + 1)) {
                        // No raised cell on this row of the footprint: the cells outside the runs of
                        // the earlier footprints, from the left.
                        for (const auto& [from, to] : fresh) add_gains(gain, row + from, row + to);
                        continue;
                    }
                    // The row cell by cell, with the marks of the earlier rectangles on it: kind 0 an
                    // earlier footprint, kind 1 an earlier top view. covered(kind, x) reads them.
                    const bool top_row = y >= s.ty0 && y <= s.ty1;
                    auto mark_earlier = [&](auto&& mark) {  // mark(from, to, kind) for each earlier rectangle on the row
                        for (std::size_t j = 0; j < before; ++j) {
                            const Sight& e = sights[j];
                            if (y >= e.y0 && y <= e.y1) mark(e.x0, e.x1, 0);
                            if (e.raised && y >= e.ty0 && y <= e.ty1) mark(e.tx0, e.tx1, 1);
                        }
                    };
                    auto add_row = [&](auto&& covered) {
                        for (int x = s.x0; x <= s.x1; ++x) {
                            const int i = row + x;
                            if ((*raised)[i]) {
                                if (top_row && x >= s.tx0 && x <= s.tx1 && !covered(1, x)) gain += gain_[i];
                            } else if (!covered(0, x)) {
                                gain += gain_[i];
                            }
                        }
                    };
                    cover.assign(static_cast<std::size_t>(s.x1 - s.x0 + 1), 0);
                    mark_earlier([&](int from, int to, int kind) {
                        for (int x = std::max(from, s.x0); x <= std::min(to, s.x1); ++x) cover[x - s.x0] |= static_cast<std::uint8_t>(1 << kind);
                    });
                    add_row([&](int kind, int x) { return (cover[x - s.x0] >> kind & 1) != 0; });
                }
            };
            push_sight(uav.p);  // seen already: it counts for no primitive
            score_tree(
                [&](Vec2 q, int, double& gain) {
                    push_sight(q);
                    const Sight& s = sights.back();
                    if (window_sum(nonzero_count_, s.x0, s.x1, s.y0, s.y1) != 0) add_new_cells(gain);
                },
                [&](int) { sights.resize(sights.size() - static_cast<std::size_t>(params_.camera_samples)); }, begin, end);
        }
    };
    // By rectangles the first-level subtrees are taken one at a time from a shared counter, by
    // both threads at once (each subtree's gains are its own: the same whichever thread scores it).
    const std::size_t all = children[0].size();
    std::atomic<std::size_t> next_subtree{0};
    auto score_subtrees = [&] { take_chunks(next_subtree, all, 1, score_primitives); };
    auto pick_best = [&] {
        for (int id = 0; id < out.primitives; ++id) {
            const Primitive& p = out.tree[id];
            if (p.trimmed == TrimReason::None && p.score > 0 && (out.best < 0 || p.score > out.tree[out.best].score)) out.best = id;
        }
    };
    // The global selector's tables (they read the final gain_ only): the summed-area tables of
    // the cell gains (build_tables), and with region_rate_targets each region's gain, its
    // unknown cells and the frontier cells next to it (label_regions).
    struct RegionTarget {
        double gain = 0, cell_gain = 0, dist = 0, ratio = 0;  // and its best frontier cell by footprint gain per metre
        int cell = -1;
    };
    std::vector<RegionTarget> by_region;
    std::vector<int> region_next_to_frontier;  // per entry of frontiers.cells()
    const std::vector<int>& frontier_cells = frontiers.cells();
    auto build_tables = [&] {
        // Summed-area table of the cell gains over the window: each hover footprint is a box sum
        // in O(1).
        // Every entry is written but the first row and column (zeros); the table keeps its
        // memory between plans (a window that grows would otherwise cost fresh pages each plan).
        const std::size_t entries = static_cast<std::size_t>(W) * (w.y1 - w.y0 + 1);
        // The raised cells (plan()'s `raised`) are seen from a smaller footprint: their gains
        // go to a table of their own, built in the same pass.
        auto reserve = [&](ZeroedArray<double>& table) {
            if (table.size() < entries) table = ZeroedArray<double>(std::max(entries, static_cast<std::size_t>(g.width + 1) * (g.height + 1)));
            std::fill_n(table.begin(), W, 0.0);
            for (int y = w.y0; y < w.y1; ++y) table[static_cast<std::size_t>(y - w.y0 + 1) * W] = 0.0;
        };
        reserve(gain_sum_);
        if (raised) reserve(raised_sum_);
        for (int y = w.y0; y < w.y1; ++y) {
            // Entry k of a row is that of cell w.x0 + k (the table's column k + 1).
            const std::size_t first = static_cast<std::size_t>(y - w.y0 + 1) * W + 1;
            double* const at = gain_sum_.data() + first;
            const double* const above = at - W;
            const double* const cell = gain_.data() + g.index(w.x0, y);
            const int n = W - 1;
            double row = 0;
            if (!raised) {
                for (int k = 0; k < n; ++k) {
                    row += cell[k];
                    at[k] = above[k] + row;
                }
                continue;
            }
            double* const at_raised = raised_sum_.data() + first;
            const double* const above_raised = at_raised - W;
            const std::uint8_t* const flags = raised->data() + g.index(w.x0, y);
            double row_raised = 0;
            for (int k = 0; k < n; ++k) {
                if (flags[k]) {
                    row_raised += cell[k];
                } else {
                    row += cell[k];
                }
                at[k] = above[k] + row;
                at_raised[k] = above_raised[k] + row_raised;
            }
        }
    };
    auto label_regions = [&] {
        if (!params_.region_rate_targets) return;
        regions_.label(belief, hopeless, w, gain_);  // each region's cell gains summed in index order
        by_region.assign(static_cast<std::size_t>(regions_.count()), RegionTarget{});
        for (int r = 0; r < regions_.count(); ++r) by_region[r].gain = regions_.value_sum(r);
        region_next_to_frontier.resize(frontier_cells.size());
        for (std::size_t k = 0; k < frontier_cells.size(); ++k) {
            const int r = region_next_to_frontier[k] = regions_.region_next_to(g, frontier_cells[k]);
            if (r >= 0) by_region[r].gain += gain_[frontier_cells[k]];
        }
    };
    // Only targets the route can reach: an unreachable best target would be chosen again at
    // every plan, each ending in "no target" (a frontier beyond a no-fly strip).
    auto flood = [&] { flood_flyable(belief, uav.p, w); };
    // With global_rate_factor the global selector runs at every plan: its unknown regions are
    // labelled on the worker (when there is one; the largest part, 60-70 % of the tables on the
    // 20 m and 100 m mazes), then the flyable component, while this thread builds the summed-area
    // tables; by rectangles both then score subtrees until none is left, cell by cell this thread
    // scores the whole tree first (disjoint state: regions_, by_region and reach_ there, the tables
    // here, each subtree's primitives and sightings with the thread that took it).
    const bool global_always = params_.global_rate_factor > 0;
    if (global_always) {
        run_both(
            worker_,
            [&] {
                label_regions();
                flood();
                if (!by_cells) score_subtrees();
            },
            [&] {
                if (by_cells) score_primitives(0, all);
                build_tables();
                if (!by_cells) score_subtrees();
            });
    } else if (by_cells) {
        score_primitives(0, all);
    } else {
        run_both(worker_, score_subtrees, score_subtrees);
    }
    pick_best();
    if (targets == UavTargets::GlobalOnly) out.best = -1;
    // Global target selector: every frontier cell; gain as if hovering above it, cost the
    // Euclidean distance from the UAV; the best score wins (lowest index on ties).
    double best_score = 0;
    int best_cell = -1;
    double best_gain = 0, best_cost = 0;
    double leave_score = 0;  // the best footprint gain per metre: whether a global target replaces the primitive
    if (global_always || out.best < 0) {
        if (!global_always) {
            build_tables();
            label_regions();
            flood();
        }
        // The footprint's range is clipped to the map already (DepthCamera::footprint_range),
        // and a frontier cell's lies in the window (window()); window_sum's clip is a guard.
        // The gain of hovering at q: the ground footprint's, and the raised cells' within theirs.
        auto hover_gain = [&](Vec2 q) {
            int x0, x1, y0, y1;
            camera_.footprint_range(g, q, x0, x1, y0, y1);
            double gain = window_sum(gain_sum_, x0, x1, y0, y1);
            if (raised) {
                camera_.footprint_range(g, q, x0, x1, y0, y1, params_.raised_top_m);
                gain += window_sum(raised_sum_, x0, x1, y0, y1);
            }
            return gain;
        };
        for (std::size_t k = 0; k < frontier_cells.size(); ++k) {
            const int c = frontier_cells[k];
            if (!reach_[c]) continue;
            const Vec2 q = g.center(c);
            const double dist = std::hypot(q.x - uav.p.x, q.y - uav.p.y);
            if (dist < 1e-9) continue;
            const double gain = hover_gain(q);
            if (gain < 1e-9) continue;  // rounding of the table: an all-zero footprint gains nothing
            if (gain / dist > best_score) {
                best_score = gain / dist;
                best_cell = c;
                best_gain = gain;
                best_cost = dist;
            }
            if (params_.region_rate_targets)
                if (const int r = region_next_to_frontier[k]; r >= 0 && gain / dist > by_region[r].ratio)
                    by_region[r] = {by_region[r].gain, gain, dist, gain / dist, c};
        }
        leave_score = best_score;
        if (params_.region_rate_targets) {
            // Rate of clearing region r from its best cell: gain / (flight + sweep), the sweep
            // being its area at the footprint's width and full speed; a pocket smaller than one
            // footprint gains at least its footprint. Whether to leave the primitives at all is
            // still decided by the best footprint per metre (leave_score).
            int x0, x1, y0, y1;
            camera_.footprint_range(g, uav.p, x0, x1, y0, y1);
            const double v = params_.max_speed_mps, width = (x1 - x0 + 1) * g.resolution_m, cell_area = g.resolution_m * g.resolution_m;
            double best_rate = 0;
            for (int r = 0; r < regions_.count(); ++r) {
                const RegionTarget& t = by_region[r];
                if (t.cell < 0) continue;
                const double rate = std::max(t.cell_gain, t.gain) / (t.dist / v + regions_.cell_count(r) * cell_area / (width * v));
                if (rate > best_rate) {
                    best_rate = rate;
                    best_cell = t.cell;
                    best_gain = t.cell_gain;
                    best_cost = t.dist;
                    best_score = t.ratio;
                }
            }
        }
    }
    // Beyond the paper, which flies to a global target only when no primitive gains anything:
    // the global target also wins when its gain per second of flight at full speed exceeds
    // global_rate_factor times the best primitive's score (gain per unit of Eq. cost, about per
    // second with rho = 1), so that the UAV leaves a few leftover cells for a large unknown area.
    // The primitive stays the answer when the global target turns out unreachable.
    const bool prefer_global = out.best < 0 || (best_cell >= 0 && params_.global_rate_factor > 0 &&
                                                leave_score * params_.max_speed_mps > params_.global_rate_factor * out.tree[out.best].score);
    if (prefer_global && best_cell >= 0) {
        const Vec2 target = g.center(best_cell);
        const bool straight = params_.airspace_free && segment_clear(g, uav.p, target, [&](int k) { return flyable(belief, k); });
        const std::vector<Vec2> route = straight ? std::vector<Vec2>{uav.p, target} : grid_route(belief, uav.p, target);
        if (!route.empty()) {
            out.best = -1;
            out.ok = true;
            out.selector = UavSelector::Global;
            out.target = target;
            out.score = best_score;
            out.info_gain = best_gain;
            out.cost = best_cost;
            double t = 0;
            out.path.push_back({0.0, route[0]});
            for (std::size_t k = 1; k < route.size(); ++k) {
                t += std::hypot(route[k].x - route[k - 1].x, route[k].y - route[k - 1].y) / params_.max_speed_mps;
                out.path.push_back({t, route[k]});
            }
        } else if (out.best < 0) {
            out.failure = UavFailure::GlobalTargetUnreachable;
        }
    } else if (out.best < 0) {
        out.failure = UavFailure::NothingToExplore;
    }
    if (!out.ok && out.best >= 0) {
        out.ok = true;
        out.selector = UavSelector::Primitive;
        const Primitive& best = out.tree[out.best];
        out.score = best.score;
        out.info_gain = best.info_gain;
        out.cost = best.cost;
        out.target = best.end.p;
        std::vector<int> chain;
        for (int id = out.best; id >= 0; id = out.tree[id].parent) chain.push_back(id);
        std::reverse(chain.begin(), chain.end());
        out.path.push_back({0.0, uav.p});
        double t = 0;
        for (int id : chain) {
            const Primitive& p = out.tree[id];
            for (int k = 1; k <= 4; ++k) out.path.push_back({t + params_.tau_s * k / 4, propagate(p.start, p.accel, params_.tau_s * k / 4).p});
            t += params_.tau_s;
        }
    }
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

}  // namespace coex
