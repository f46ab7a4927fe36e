#include "coexplore/ugv/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace coex {

namespace {

struct CellBox {
    int x0, y0, x1, y1;  // inclusive
};

bool strip_free(const GridGeometry& g, const std::function<bool(int)>& free, int x0, int y0, int x1, int y1) {
    if (x0 < 0 || y0 < 0 || x1 >= g.width || y1 >= g.height) return false;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (!free(g.index(x, y))) return false;
    return true;
}

// Grows the box b (all free) side by side while the new strip is free, up to limit cells from seed.
CellBox grow_box(const GridGeometry& g, const std::function<bool(int)>& free, CellBox b, Cell seed, int limit) {
    bool grew = true;
    while (grew) {
        grew = false;
        if (b.x1 - seed.x < limit && strip_free(g, free, b.x1 + 1, b.y0, b.x1 + 1, b.y1)) ++b.x1, grew = true;
        if (seed.x - b.x0 < limit && strip_free(g, free, b.x0 - 1, b.y0, b.x0 - 1, b.y1)) --b.x0, grew = true;
        if (b.y1 - seed.y < limit && strip_free(g, free, b.x0, b.y1 + 1, b.x1, b.y1 + 1)) ++b.y1, grew = true;
        if (seed.y - b.y0 < limit && strip_free(g, free, b.x0, b.y0 - 1, b.x1, b.y0 - 1)) --b.y0, grew = true;
    }
    return b;
}

CellBox grow(const GridGeometry& g, const std::function<bool(int)>& free, Cell seed, int limit) {
    return grow_box(g, free, CellBox{seed.x, seed.y, seed.x, seed.y}, seed, limit);
}

Box to_metric(const GridGeometry& g, const CellBox& b) { return cell_range_box(g, {b.x0, b.y0}, {b.x1, b.y1}); }

}  // namespace

Box cell_range_box(const GridGeometry& g, Cell lo, Cell hi) {
    return {g.origin_x_m + lo.x * g.resolution_m, g.origin_y_m + lo.y * g.resolution_m,
            g.origin_x_m + (hi.x + 1) * g.resolution_m, g.origin_y_m + (hi.y + 1) * g.resolution_m};
}

std::vector<Box> build_corridor(const GridGeometry& g, const std::function<bool(int)>& free,
                                const std::vector<Vec2>& path, const CorridorParams& params) {
    std::vector<Box> boxes;
    if (path.empty()) return boxes;
    // Dense samples of the path.
    std::vector<Vec2> samples{path.front()};
    for (std::size_t k = 1; k < path.size(); ++k) {
        const double len = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
        const int n = std::max(1, static_cast<int>(std::ceil(len / params.sample_step_m)));
        for (int s = 1; s <= n; ++s) {
            const double t = static_cast<double>(s) / n;
            samples.push_back({path[k - 1].x + t * (path[k].x - path[k - 1].x), path[k - 1].y + t * (path[k].y - path[k - 1].y)});
        }
    }
    for (const Vec2& p : samples) {
        const Cell c = g.cell_at(p);
        if (!g.contains(c) || !free(g.index(c))) return {};
    }
    const int limit = std::max(1, static_cast<int>(std::lround(params.max_half_size_m / g.resolution_m)));
    // Boxes are grown and tested in cells: a box always holds the cell of its seed, so every
    // round advances past at least one sample and the loop ends.
    auto holds = [&](const CellBox& b, std::size_t k) {
        const Cell c = g.cell_at(samples[k]);
        return c.x >= b.x0 && c.x <= b.x1 && c.y >= b.y0 && c.y <= b.y1;
    };
    std::vector<CellBox> cells;
    std::vector<std::size_t> first_held, last_held;  // samples each box was created to cover
    std::size_t k = 0;
    while (k < samples.size()) {
        // Seed at the last sample inside the previous box, so that consecutive boxes overlap.
        CellBox cb = grow(g, free, g.cell_at(samples[cells.empty() ? k : k - 1]), limit);
        if (!holds(cb, k)) {
            // Grow from the cell of the last sample inside towards the next one, one axis at a
            // time (x then y, or y then x), so that the new box still shares that cell with the
            // previous box; else from the next sample alone.
            const Cell a = g.cell_at(samples[k - 1]), b = g.cell_at(samples[k]);
            auto extend = [&](CellBox box, bool x_first) -> std::optional<CellBox> {
                for (int pass = 0; pass < 2; ++pass) {
                    const bool along_x = (pass == 0) == x_first;
                    CellBox next = box;
                    if (along_x) next.x0 = std::min(next.x0, b.x), next.x1 = std::max(next.x1, b.x);
                    else next.y0 = std::min(next.y0, b.y), next.y1 = std::max(next.y1, b.y);
                    if (!strip_free(g, free, next.x0, next.y0, next.x1, next.y1)) return std::nullopt;
                    box = next;
                }
                return box;
            };
            const CellBox start{a.x, a.y, a.x, a.y};
            std::optional<CellBox> pair = extend(start, true);
            if (!pair) pair = extend(start, false);
            cb = pair ? grow_box(g, free, *pair, b, limit) : grow(g, free, b, limit);
        }
        cells.push_back(cb);
        first_held.push_back(k);
        while (k < samples.size() && holds(cb, k)) ++k;
        last_held.push_back(k - 1);
    }
    // Redundant boxes: around a corner the loop above makes several nearly equal boxes, each
    // covering a few more samples; their overlaps are almost the same point, which gives the
    // trajectory's time allocation near-zero pieces. Keep from each kept box the farthest later
    // box that overlaps it (with area) such that every step between consecutive samples from
    // the last one of the kept box to the first one of the later box lies in one of the two
    // (both ends in the same box, which is convex), so that the path stays in the union.
    std::vector<Box> metric;
    for (const CellBox& cb : cells) metric.push_back(to_metric(g, cb));
    auto bridges = [&](std::size_t i, std::size_t j) {
        for (std::size_t s = last_held[i]; s < first_held[j]; ++s) {
            const bool in_i = metric[i].contains(samples[s]) && metric[i].contains(samples[s + 1]);
            const bool in_j = metric[j].contains(samples[s]) && metric[j].contains(samples[s + 1]);
            if (!in_i && !in_j) return false;
        }
        return true;
    };
    std::size_t i = 0;
    boxes.push_back(metric[0]);
    while (i + 1 < cells.size()) {
        std::size_t next = i + 1;
        for (std::size_t j = cells.size() - 1; params.prune_redundant && j > i + 1; --j)
            if (metric[i].overlaps(metric[j]) && bridges(i, j)) {  // overlaps: a shared area, not just a face
                next = j;
                break;
            }
        boxes.push_back(metric[next]);
        i = next;
    }
    return boxes;
}

}  // namespace coex
