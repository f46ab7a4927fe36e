#include "coexplore/field/zero_components.hpp"

#include <limits>

namespace coex {

void ZeroComponents::reset() {
    if (base_ > std::numeric_limits<std::uint32_t>::max() - 6) stamp_ = {};  // wraps: start again
    base_ += 3;
}

bool ZeroComponents::zero(const GridGeometry& g, const FieldCellKind* kind, const double* fixed, int i) {
    if (kind[i] != FieldCellKind::Solved) return false;
    if (stamp_.ensure_size(static_cast<std::size_t>(g.size()))) base_ = 3;  // above the stamps 0 of the cells never walked
    const std::uint32_t walking = base_, is_zero = base_ + 1, not_zero = base_ + 2;
    if (stamp_[i] == is_zero || stamp_[i] == not_zero) return stamp_[i] == is_zero;
    // Breadth-first over the solved cells from i; solved cells are never on the grid border, so
    // the neighbours need no bounds test.
    const int w = g.width;
    cells_.assign(1, i);
    stamp_[i] = walking;
    bool positive = false;
    for (std::size_t h = 0; h < cells_.size() && !positive; ++h) {
        const int c = cells_[h];
        for (const int j : {c - w, c - 1, c + 1, c + w}) {
            if (kind[j] == FieldCellKind::Fixed) {
                if (fixed[j] > 0.0) positive = true;
            } else if (kind[j] == FieldCellKind::Solved && stamp_[j] != walking) {
                stamp_[j] = walking;
                cells_.push_back(j);
            }
        }
    }
    // Cut short at a positive value, the cells walked all belong to that component.
    for (const int c : cells_) stamp_[c] = positive ? not_zero : is_zero;
    return !positive;
}

}  // namespace coex
