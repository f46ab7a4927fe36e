#include "coexplore/map/belief_map.hpp"

#include "coexplore/map/world.hpp"

namespace coex {

BeliefMap::BeliefMap(GridGeometry geometry)
    : geometry_(geometry),
      state_(static_cast<std::size_t>(geometry.size()), CellState::Unknown),
      height_m_(static_cast<std::size_t>(geometry.size()), -1.0f),
      observer_(static_cast<std::size_t>(geometry.size()), Observer::None),
      stamp_(static_cast<std::size_t>(geometry.size()), 0) {
    require(geometry.width > 0 && geometry.height > 0, "BeliefMap: grid must have positive size");
}

BeliefMap BeliefMap::for_world(const World& world) {
    BeliefMap map(world.geometry());
    for (int i = 0; i < map.geometry_.size(); ++i)
        if (!world.explorable(i)) map.state_[i] = CellState::Outside;
    return map;
}

bool BeliefMap::set(int i, CellState s, float height_m) {
    checked(i);
    const bool changed = state_[i] != s || height_m_[i] != height_m;
    revision_ += changed;
    state_[i] = s;
    note_known(i, s);
    height_m_[i] = height_m;
    return changed;
}

std::vector<int> BeliefMap::integrate(const Observation& observation, Observer who) {
    std::vector<int> changed;
    if (++generation_ == 0) {  // wrapped: reset the stamps once every 2^32 calls
        std::fill(stamp_.begin(), stamp_.end(), 0);
        generation_ = 1;
    }
    for (const CellObservation& o : observation) {
        const int i = checked(o.index);
        require(o.state == CellState::Free || o.state == CellState::Occupied,
                "BeliefMap: an observation is Free or Occupied");
        if (state_[i] == CellState::Outside) continue;
        bool cell_changed = false;
        if (state_[i] != o.state) {
            state_[i] = o.state;
            note_known(i, o.state);
            cell_changed = true;
        }
        if (o.height_m >= 0.0f && height_m_[i] != o.height_m) {
            height_m_[i] = o.height_m;
            cell_changed = true;
        }
        if (observer_[i] == Observer::None) observer_[i] = who;
        revision_ += cell_changed;
        if (cell_changed && stamp_[i] != generation_) {
            stamp_[i] = generation_;
            changed.push_back(i);
        }
    }
    return changed;
}

int BeliefMap::count(CellState s) const {
    int n = 0;
    for (CellState c : state_) n += (c == s);
    return n;
}

}  // namespace coex
