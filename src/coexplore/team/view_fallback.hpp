#pragma once
// The UGV's fallback when its harmonic field reaches no frontier (issue 18: never give up while
// something can be explored). Among cluttered obstacles the laser sees through gaps the UGV
// cannot drive through: the frontier-A cells it revealed lie beyond the inflated obstacles, out
// of its domain, yet other poses inside its domain would see more through those gaps. This is
// a next-best-view choice (Yamauchi's frontiers give no target; Gonzalez-Banos & Latombe 2002
// rank candidate poses by the unknown area they would see over the distance to reach them):
//   - candidates: the cells the UGV can drive to (Dijkstra over its configuration space), on a
//     lattice, the nearest first;
//   - gain: the unknown cells the laser would reach from a candidate on the belief (rays as
//     LaserScanner casts them, stopped by known obstacles and after max_unknown_m of unknown),
//     leaving out cells a view missed before unless this one is much nearer (`missed_from_m`);
//   - choice: the largest gain / (1 m + driving distance), among gains of at least min_gain.
// The caller notes, for the promised cells that stay unknown once the UGV stands at the view,
// the distance from which they were missed (missed_from_m, the least so far): only a view
// nearer by retry_distance_factor counts them again, so a view that cannot deliver is not
// chosen again, and each miss halves the distance from which a cell is still worth a view (a
// cell missed from 6 m is given up after about six views).
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/util/worker_thread.hpp"

namespace coex {

struct ViewParams {
    double laser_range_m = 6.0;
    int rays = 120;                 ///< per candidate, evenly spread over 360 degrees
    double max_unknown_m = 3.0;     ///< a ray stops after this much unknown space [m]
    int lattice_cells = 3;          ///< candidates every this many cells on both axes
    /// best_view_coarse_then_dense: every cell a candidate when the lattice has no view. The
    /// team leaves it off with UAVs: their cameras see such slivers from above, and the search
    /// (on every plan of a UGV stuck among clutter) made the team's UGV plans 2-6 times dearer.
    bool every_cell_last = true;
    int max_candidates = 2000;      ///< the nearest ones by driving distance
    int min_gain = 10;              ///< unknown cells a view must promise
    double min_distance_m = 0.5;    ///< views nearer than this are where the UGV already looks from
    /// A cell a view missed from d is counted only by views nearer than this x d (range (0, 1)).
    double retry_distance_factor = 0.5;
    /// Cast only the rays that can reach an unknown cell, those towards the unknown cells with a
    /// free 4-neighbour (where every ray enters unknown space), when the map has few of them:
    /// the same gains with fewer rays. false casts every ray (for tests).
    bool only_rays_into_unknown = true;
};

struct ViewChoice {
    std::vector<int> cells;     ///< the driving path, start first; empty when no view qualifies
    std::vector<int> promised;  ///< the unknown cells the view is expected to see
    int gain = 0;
    double distance_m = 0;
};

/// The gains of candidate views kept between calls of best_view for one map: a view's gain
/// depends only on the belief within the laser's range of it and on missed_from_m there, so it
/// stays valid until a cell within that range changes. The changes are noted by blocks of
/// kBlock x kBlock cells: each changed cell invalidates the gains of the blocks that may lie
/// within the range of it. With the cache, best_view returns what it returns without one, bit
/// for bit; a belief whose revision() differs from the one noted last clears it.
class ViewGainCache {
public:
    static constexpr int kBlock = 16;
    /// Cells whose belief state, missed_from_m or left_out changed; `belief` is the map after the change.
    void note_changes(const BeliefMap& belief, const std::vector<int>& cells);
    /// Before the lookups of a call: clears what was kept for another map, revision or params.
    void prepare(const BeliefMap& belief, const ViewParams& params) {
        if (!matches(belief, params)) reset(belief, params);
    }
    /// Whether the gain of the view from cell i is kept, and then which.
    bool lookup(int i, int& gain) const {
        if (computed_[static_cast<std::size_t>(i)] != epoch_[static_cast<std::size_t>(block_of(i))]) return false;
        gain = gain_[static_cast<std::size_t>(i)];
        return true;
    }
    void store(int i, int gain) {
        gain_[static_cast<std::size_t>(i)] = gain;
        computed_[static_cast<std::size_t>(i)] = epoch_[static_cast<std::size_t>(block_of(i))];
    }

private:
    bool matches(const BeliefMap& belief, const ViewParams& params) const;
    void reset(const BeliefMap& belief, const ViewParams& params);
    int block_of(int i) const;
    GridGeometry g_{};
    ViewParams params_{};
    std::uint64_t revision_ = 0;
    int blocks_x_ = 0, blocks_y_ = 0, reach_blocks_ = 0;
    std::vector<std::uint32_t> epoch_;     // per block: bumped by each change within reach
    std::vector<std::uint32_t> computed_;  // per cell: the epoch of its block when its gain was computed (0: never)
    std::vector<int> gain_;                // per cell
    std::vector<std::uint8_t> dirty_;      // per block, scratch of note_changes
};

/// The best view from cell `start` over cells where passable[i] (8-connected, no corner cut).
/// missed_from_m[i]: the least distance [m] from which a view missed unknown cell i, +infinity
/// where none has.
/// cache: when given, the gains of the candidates whose surroundings have not changed since they
/// were computed are taken from it (the result is the same).
/// left_out: when given, the unknown cells flagged there are promised by no view (left to
/// another vehicle, a UAV that flies to them).
/// worker: when given, the gains of many candidates are cast on it too (the same result). It
/// must run nothing else meanwhile.
ViewChoice best_view(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable, const std::vector<float>& missed_from_m,
                     const ViewParams& params, ViewGainCache* cache = nullptr, const std::vector<std::uint8_t>* left_out = nullptr,
                     WorkerThread* worker = nullptr);

/// best_view with params.rays, and when that finds no view, with dense_rays (the laser's own
/// fan, when denser): the unknown cells left after the views so far are often slivers between
/// the coarse fan's rays, which the laser itself would reach. When that finds none either, the
/// dense fan from every cell (lattice_cells 1), if every_cell_last: the last unknown cells seen through
/// gaps between obstacles are each in view from a few poses only, and on a map of 0.3 m cells
/// the lattice of 3 cells put its candidates 0.9 m apart. The caches keep the gains of the two
/// fans (both may be null; a candidate's gain does not depend on the lattice).
ViewChoice best_view_coarse_then_dense(const BeliefMap& belief, int start, const std::vector<std::uint8_t>& passable,
                                       const std::vector<float>& missed_from_m, ViewParams params, int dense_rays,
                                       ViewGainCache* coarse_cache = nullptr, ViewGainCache* dense_cache = nullptr,
                                       const std::vector<std::uint8_t>* left_out = nullptr, WorkerThread* worker = nullptr);

}  // namespace coex
