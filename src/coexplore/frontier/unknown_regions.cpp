#include "coexplore/frontier/unknown_regions.hpp"

#include "coexplore/map/grid.hpp"

namespace coex {

void UnknownRegions::label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded) {
    const GridGeometry& g = belief.geometry();
    label_.assign(static_cast<std::size_t>(g.size()), -1);
    cell_count_.clear();
    auto open = [&](int i) { return label_[i] < 0 && belief.state(i) == CellState::Unknown && !(excluded && (*excluded)[i]); };
    for (int seed = 0; seed < g.size(); ++seed) {
        if (!open(seed)) continue;
        const int id = static_cast<int>(cell_count_.size());
        cell_count_.push_back(0);
        label_[seed] = id;
        stack_.assign(1, seed);
        while (!stack_.empty()) {
            const int i = stack_.back();
            stack_.pop_back();
            ++cell_count_[id];
            const Cell c = g.cell_of_index(i);
            for (int k = 0; k < 4; ++k) {
                const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
                if (!g.contains(nx, ny)) continue;
                const int j = g.index(nx, ny);
                if (!open(j)) continue;
                label_[j] = id;
                stack_.push_back(j);
            }
        }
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
