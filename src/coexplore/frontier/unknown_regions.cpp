#include "coexplore/frontier/unknown_regions.hpp"

#include "coexplore/map/grid.hpp"
#include "coexplore/map/span_fill.hpp"

namespace coex {

void UnknownRegions::label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded) {
    // Regions are numbered in the order of their first cell by index, whatever the order of the
    // fill (span_fill).
    const GridGeometry& g = belief.geometry();
    label_.assign(static_cast<std::size_t>(g.size()), -1);
    cell_count_.clear();
    auto open = [&](int i) { return label_[i] < 0 && belief.state(i) == CellState::Unknown && !(excluded && (*excluded)[i]); };
    for (int seed = 0; seed < g.size(); ++seed) {
        if (!open(seed)) continue;
        const int id = static_cast<int>(cell_count_.size());
        int count = 0;
        span_fill(
            g, seed, [&](int i, int, int) { return open(i); },
            [&](int i) {
                label_[i] = id;
                ++count;
            },
            stack_);
        cell_count_.push_back(count);
    }
}

int UnknownRegions::region_next_to(const GridGeometry& g, int i) const {
    const Cell c = g.cell_of_index(i);
    int best = -1;
    for (int k = 0; k < 4; ++k) {
        const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
        if (!g.contains(nx, ny)) continue;
        const int r = label_[g.index(nx, ny)];
        if (r >= 0 && (best < 0 || cell_count_[r] > cell_count_[best])) best = r;
    }
    return best;
}

}  // namespace coex
