#pragma once
// Connected regions of unknown cells (4-neighbours), for the UAV's global target selection in
// the team (UavPlannerParams::region_rate_targets): which unknown area a frontier cell opens
// onto, and how large that area is.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

class UnknownRegions {
public:
    /// Labels every unknown cell not marked in `excluded` (nullptr: none; the cells given up on
    /// as hopeless, say). Reuses its buffers between calls.
    void label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded);
    /// The same within `window` only: regions are the connected parts of the unknown cells
    /// inside it (a region that leaves the window is counted up to its edge; two parts joined
    /// only beyond it are two regions), numbered in the same order; cells outside are -1. The
    /// cost is the window's area. With the whole grid as the window, label(belief, excluded).
    void label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded, const GridBox& window);
    /// The same, and the sum of values[i] over each region's cells (value_sum), added cell by
    /// cell in the order of their index as the labels are found: the same sums, bit for bit, as a
    /// pass over the window after labelling, without that pass. values (a std::vector or a
    /// ZeroedArray of double) holds one per grid cell.
    template <typename PerCell>
    void label(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded, const GridBox& window, const PerCell& values) {
        require(values.size() == static_cast<std::size_t>(belief.geometry().size()), "UnknownRegions::label: one value per cell expected");
        label_cells(belief, excluded, window, values.data());
    }
    /// The region of cell i, or -1 when i is not a labelled unknown cell.
    int region_of(int i) const { return label_[static_cast<std::size_t>(i)]; }
    /// The region that cell i borders through a 4-neighbour (the one with the most cells when
    /// several), or -1 when none.
    int region_next_to(const GridGeometry& g, int i) const;
    int count() const { return static_cast<int>(cell_count_.size()); }
    int cell_count(int region) const { return cell_count_[static_cast<std::size_t>(region)]; }
    /// With values: their sum over the region's cells (0 after a label() without them).
    double value_sum(int region) const { return value_sum_[static_cast<std::size_t>(region)]; }

private:
    void label_cells(const BeliefMap& belief, const std::vector<std::uint8_t>* excluded, const GridBox& window, const double* values);
    std::vector<int> label_;
    GridBox window_;  ///< the window of the last call: label_ is -1 outside it
    std::vector<int> cell_count_;
    std::vector<double> value_sum_;
    std::vector<int> stack_;
};

}  // namespace coex
