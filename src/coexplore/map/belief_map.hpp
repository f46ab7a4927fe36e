#pragma once
// The team's shared 2.5D belief map: per cell unknown / free / occupied (or outside the
// explorable area), the obstacle height observed from above, and which vehicle observed it first.
#include <cstdint>
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

class World;

enum class CellState : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2, Outside = 3 };
enum class Observer : std::uint8_t { None = 0, Ugv = 1, Uav = 2 };

/// One cell as a sensor saw it.
struct CellObservation {
    int index = 0;
    CellState state = CellState::Free;  ///< Free or Occupied
    float height_m = -1.0f;             ///< obstacle height seen from above; < 0 when not seen
};

using Observation = std::vector<CellObservation>;

class BeliefMap {
public:
    BeliefMap() = default;
    /// Everything unknown.
    explicit BeliefMap(GridGeometry geometry);
    /// Everything unknown, cells outside the world's explorable area marked Outside.
    static BeliefMap for_world(const World& world);

    const GridGeometry& geometry() const { return geometry_; }
    CellState state(int i) const { return state_[checked(i)]; }
    CellState state(Cell c) const {
        require(geometry_.contains(c), "BeliefMap: cell out of bounds");
        return state_[geometry_.index(c)];
    }
    /// Observed obstacle height [m]; negative where no height has been seen.
    float height_m(int i) const { return height_m_[checked(i)]; }
    Observer first_observer(int i) const { return observer_[checked(i)]; }
    bool is_known(int i) const { return state(i) == CellState::Free || state(i) == CellState::Occupied; }

    /// Sets a cell directly (used by map loaders and tests); returns whether it changed.
    bool set(int i, CellState s, float height_m = -1.0f);

    /// Integrates one observation. Returns the cells whose state or height changed, in the
    /// order first seen, without repeats (the input of incremental frontier and field updates).
    std::vector<int> integrate(const Observation& observation, Observer who);

    int count(CellState s) const;
    const std::vector<CellState>& states() const { return state_; }
    /// Every cell's height_m(i).
    const std::vector<float>& heights_m() const { return height_m_; }
    /// A box holding every cell that has been Free or Occupied (it only grows): outside it all
    /// is Unknown or Outside, so the planners' passes over the map can stop at it.
    const GridBox& known_box() const { return known_box_; }
    /// A count of the changes so far: it grows with every set() or integrate() that changes a
    /// cell, so a planner that keeps something derived from the map can tell whether it missed one.
    std::uint64_t revision() const { return revision_; }

private:
    int checked(int i) const {
        require(i >= 0 && i < geometry_.size(), "BeliefMap: cell index out of bounds");
        return i;
    }
    GridGeometry geometry_;
    std::vector<CellState> state_;
    std::vector<float> height_m_;
    std::vector<Observer> observer_;
    std::vector<std::uint32_t> stamp_;  // de-duplication of changed cells per integrate()
    std::uint32_t generation_ = 0;
    GridBox known_box_;
    std::uint64_t revision_ = 0;
    void note_known(int i, CellState s) {
        if (s == CellState::Free || s == CellState::Occupied) {
            const Cell c = geometry_.cell_of_index(i);
            if (!known_box_.contains(c.x, c.y)) known_box_ = known_box_.with(c.x, c.y);
        }
    }
};

}  // namespace coex
