#include "coexplore/map/unknown_cells.hpp"

#include <cmath>
#include <vector>

#include "coexplore/map/source_grid.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

std::string to_string(UnknownCells u) {
    switch (u) {
        case UnknownCells::Auto: return "auto";
        case UnknownCells::Free: return "free";
        case UnknownCells::Occupied: return "occupied";
        case UnknownCells::Outside: return "outside";
    }
    return "auto";
}

UnknownCells parse_unknown_cells(const std::string& text, const std::string& where, int line) {
    for (UnknownCells u : {UnknownCells::Auto, UnknownCells::Free, UnknownCells::Occupied, UnknownCells::Outside})
        if (text == to_string(u)) return u;
    throw InputError(where, line, "unknown cells must be auto, free, occupied or outside, not '" + text + "'");
}

namespace {

// Chessboard distance of every cell to the nearest known cell (multi-source BFS over
// 8-neighbours); known cells 0; a grid without known cells gets a large value everywhere.
std::vector<int> distance_to_known(const SourceGrid& s) {
    const GridGeometry& g = s.geometry;
    const int n = g.size();
    std::vector<int> d(static_cast<std::size_t>(n), -1);
    std::vector<int> queue;
    queue.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        if (s.cells[i] != SourceCell::Unknown) {
            d[i] = 0;
            queue.push_back(i);
        }
    for (std::size_t h = 0; h < queue.size(); ++h) {
        const int i = queue[h];
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (d[j] >= 0) continue;
            d[j] = d[i] + 1;
            queue.push_back(j);
        }
    }
    for (int& v : d)
        if (v < 0) v = g.width + g.height;
    return d;
}

// Dilation of `mask` by a (2k+1) x (2k+1) square (separable running counts), cells within k of
// the grid's edge included: the grid continues as unknown beyond its edge.
std::vector<unsigned char> dilate_to_edge(const GridGeometry& g, const std::vector<unsigned char>& mask, int k) {
    const int w = g.width, h = g.height;
    std::vector<unsigned char> rows(mask.size(), 0), out(mask.size(), 0);
    for (int y = 0; y < h; ++y) {
        int count = 0;  // set cells in [x - k, x + k] of this row
        for (int x = 0; x < std::min(w, k); ++x) count += mask[g.index(x, y)];
        for (int x = 0; x < w; ++x) {
            if (x + k < w) count += mask[g.index(x + k, y)];
            if (x - k - 1 >= 0) count -= mask[g.index(x - k - 1, y)];
            rows[g.index(x, y)] = count > 0 || x < k || x >= w - k;
        }
    }
    for (int x = 0; x < w; ++x) {
        int count = 0;
        for (int y = 0; y < std::min(h, k); ++y) count += rows[g.index(x, y)];
        for (int y = 0; y < h; ++y) {
            if (y + k < h) count += rows[g.index(x, y + k)];
            if (y - k - 1 >= 0) count -= rows[g.index(x, y - k - 1)];
            out[g.index(x, y)] = count > 0 || y < k || y >= h - k;
        }
    }
    return out;
}

// 8-connected components of the cells where member[i]; label -1 elsewhere. Returns the count.
int label_components(const GridGeometry& g, const std::vector<unsigned char>& member, std::vector<int>& label) {
    label.assign(member.size(), -1);
    std::vector<int> stack;
    int count = 0;
    for (int s = 0; s < g.size(); ++s) {
        if (!member[s] || label[s] >= 0) continue;
        label[s] = count;
        stack.push_back(s);
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            const Cell c = g.cell_of_index(i);
            for (int k = 0; k < 8; ++k) {
                const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
                if (!g.contains(nx, ny)) continue;
                const int j = g.index(nx, ny);
                if (!member[j] || label[j] >= 0) continue;
                label[j] = count;
                stack.push_back(j);
            }
        }
        ++count;
    }
    return count;
}

// The cells the speckle rule settles: thin streaks and small enclosed blobs.
std::vector<unsigned char> speckle_cells(const SourceGrid& s, const SpeckleRule& rule) {
    const GridGeometry& g = s.geometry;
    const int n = g.size();
    const int k = static_cast<int>(std::floor(rule.thin_half_width_m / g.resolution_m + 1e-9));
    std::vector<unsigned char> speckle(static_cast<std::size_t>(n), 0);
    // Thin: not within k of an unknown cell that lies more than k from every known cell
    // (a morphological opening of the unknown set by the square of half-width k).
    std::vector<unsigned char> core(static_cast<std::size_t>(n), 0), opened;
    if (k >= 1) {
        const std::vector<int> d = distance_to_known(s);
        for (int i = 0; i < n; ++i) core[i] = s.cells[i] == SourceCell::Unknown && d[i] > k;
        opened = dilate_to_edge(g, core, k);
    } else {
        opened.assign(static_cast<std::size_t>(n), 1);
    }
    std::vector<unsigned char> wide(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
        if (s.cells[i] != SourceCell::Unknown) continue;
        if (opened[i]) wide[i] = 1;
        else speckle[i] = 1;
    }
    // Small enclosed blobs of what is left.
    std::vector<int> label;
    const int blobs = label_components(g, wide, label);
    std::vector<int> area(static_cast<std::size_t>(blobs), 0);
    std::vector<unsigned char> at_edge(static_cast<std::size_t>(blobs), 0);
    for (int i = 0; i < n; ++i) {
        if (label[i] < 0) continue;
        ++area[label[i]];
        const Cell c = g.cell_of_index(i);
        if (c.x == 0 || c.y == 0 || c.x == g.width - 1 || c.y == g.height - 1) at_edge[label[i]] = 1;
    }
    const double cell_area = g.resolution_m * g.resolution_m;
    for (int i = 0; i < n; ++i)
        if (label[i] >= 0 && !at_edge[label[i]] && area[label[i]] * cell_area <= rule.max_blob_area_m2 + 1e-12) speckle[i] = 1;
    return speckle;
}

}  // namespace

void settle_unknown_cells(SourceGrid& grid, UnknownCells mode, double obstacle_height_m, const SpeckleRule& rule) {
    const GridGeometry& g = grid.geometry;
    const bool heights = !grid.height_m.empty();
    auto make = [&](int i, SourceCell to) {
        grid.cells[i] = to;
        if (heights) grid.height_m[i] = to == SourceCell::Occupied ? static_cast<float>(obstacle_height_m) : 0.0f;
    };
    if (mode == UnknownCells::Outside) return;
    if (mode == UnknownCells::Free || mode == UnknownCells::Occupied) {
        const SourceCell to = mode == UnknownCells::Free ? SourceCell::Free : SourceCell::Occupied;
        for (int i = 0; i < g.size(); ++i)
            if (grid.cells[i] == SourceCell::Unknown) make(i, to);
        return;
    }
    // Auto: each component of speckle takes the majority state of its known 4-neighbours.
    const std::vector<unsigned char> speckle = speckle_cells(grid, rule);
    std::vector<int> label;
    const int parts = label_components(g, speckle, label);
    std::vector<int> free_votes(static_cast<std::size_t>(parts), 0), occupied_votes(static_cast<std::size_t>(parts), 0);
    for (int i = 0; i < g.size(); ++i) {
        if (label[i] < 0) continue;
        const Cell c = g.cell_of_index(i);
        for (int k = 0; k < 4; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            if (!g.contains(nx, ny)) continue;
            const SourceCell v = grid.cells[g.index(nx, ny)];
            if (v == SourceCell::Free) ++free_votes[label[i]];
            else if (v == SourceCell::Occupied) ++occupied_votes[label[i]];
        }
    }
    for (int i = 0; i < g.size(); ++i)
        if (label[i] >= 0) make(i, free_votes[label[i]] >= occupied_votes[label[i]] ? SourceCell::Free : SourceCell::Occupied);
}

int wall_in_outside(World& world, double obstacle_height_m) {
    const GridGeometry& g = world.geometry();
    std::vector<int> edge;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const int i = g.index(x, y);
            if (world.explorable(i)) continue;
            for (int k = 0; k < 8; ++k) {
                const int nx = x + kDx8[k], ny = y + kDy8[k];
                if (g.contains(nx, ny) && world.is_free(g.index(nx, ny))) {
                    edge.push_back(i);
                    break;
                }
            }
        }
    for (int i : edge) world.set_obstacle(i, obstacle_height_m);
    return static_cast<int>(edge.size());
}

}  // namespace coex
