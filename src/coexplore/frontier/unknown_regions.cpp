#include "coexplore/frontier/unknown_regions.hpp"

#include "coexplore/map/box_fill.hpp"
#include "coexplore/map/grid.hpp"
#include "coexplore/map/span_fill.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

void UnknownRegions::label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded) {
    label(belief, excluded, GridBox::all(belief.geometry()));
}

void UnknownRegions::label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded, const GridBox& window) {
    label_cells(belief, excluded, window, nullptr);
}

void UnknownRegions::label_cells(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded, const GridBox& window, const double* values) {
    // Regions are numbered in the order of their first cell by index, whatever the order of the
    // fill (span_fill). Only the last call's window (window_) holds labels: resetting it leaves
    // -1 everywhere, so only that window and this one are passed over.
    const GridGeometry& g = belief.geometry();
    require(GridBox::all(g).contains(window), "UnknownRegions::label: the window must lie in the grid");
    if (label_.size() != static_cast<std::size_t>(g.size())) {
        label_.assign(static_cast<std::size_t>(g.size()), -1);
        window_ = GridBox{};
    }
    fill_box(g, window_, -1, label_);  // -1 everywhere now
    window_ = window;
    cell_count_.clear();
    value_sum_.clear();
    const std::vector<CellState>& states = belief.states();  // i is a cell of the window: no bounds check per cell
    // An unknown cell not yet labelled nor excluded (the state first: most cells are known).
    auto unlabelled = [&](int i) { return states[static_cast<std::size_t>(i)] == CellState::Unknown && label_[i] < 0 && !(excluded && (*excluded)[i]); };
    auto open = [&](int i, int x, int y) { return window.contains(x, y) && unlabelled(i); };
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x) {
            const int seed = g.index(x, y);
            if (unlabelled(seed)) {  // open(seed, x, y): the window holds it
                const int id = static_cast<int>(cell_count_.size());
                int count = 0;
                span_fill(g, seed, open,
                          [&](int i) {
                              label_[i] = id;
                              ++count;
                          },
                          stack_);
                cell_count_.push_back(count);
                value_sum_.push_back(0.0);
            }
            // The cell's label is final here (an earlier fill or this one gave it): its value is
            // added in the order of the index.
            if (values && label_[seed] >= 0) value_sum_[static_cast<std::size_t>(label_[seed])] += values[seed];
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
