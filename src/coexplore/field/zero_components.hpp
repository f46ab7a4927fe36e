#pragma once
// Which cells of a Dirichlet problem's domain are exactly 0: the harmonic field of a domain
// component (4-connected solved cells, the 5-point stencil's couplings) whose boundary values
// are all 0 is 0 on all of it (maximum principle), however the system is solved. The UGV
// planner asks it before solving (a UGV in such a component has no reachable frontier), the
// direct solve before checking the whole field for an underflow.
#include <cstdint>
#include <vector>

#include "coexplore/field/harmonic_field.hpp"
#include "coexplore/map/grid.hpp"
#include "coexplore/util/zeroed_array.hpp"

namespace coex {

class ZeroComponents {
public:
    /// Forgets every answer: call it whenever the kinds or the boundary values change.
    void reset();
    /// Whether cell i is solved and its component touches no fixed cell with a positive value
    /// (kind and fixed as HarmonicField::set_boundary takes them: no solved cell on the grid
    /// border). Costs the component's size the first time one of its cells is asked after a
    /// reset, nothing after.
    /// Kinds and values: a std::vector or a ZeroedArray of one per grid cell.
    template <class Kinds, class Values>
    bool zero(const GridGeometry& g, const Kinds& kind, const Values& fixed, int i) {
        return zero(g, kind.data(), fixed.data(), i);
    }
    bool zero(const GridGeometry& g, const FieldCellKind* kind, const double* fixed, int i);

private:
    // Per cell, base_ + 1 (its component is zero) or base_ + 2 (it is not) when answered since
    // the last reset, base_ while it is being walked; the cells of the component being walked.
    ZeroedArray<std::uint32_t> stamp_;  // zero pages until walked (util/zeroed_array.hpp)
    std::uint32_t base_ = 3;
    std::vector<int> cells_;
};

}  // namespace coex
