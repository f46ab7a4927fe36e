#pragma once
// Frontiers of the paper's Sec. 2.1: frontier A = free cells with an unknown 4-neighbour
// (Yamauchi 1997), frontier B = occupied cells with an unknown 4-neighbour (obstacle tops that
// only the UAV can finish). Each type is grouped into frontier lines: 8-connected components.
#include <cstdint>
#include <vector>

#include "coexplore/map/belief_map.hpp"

namespace coex {

enum class FrontierType : std::uint8_t { None = 0, A = 1, B = 2 };

struct FrontierLine {
    FrontierType type = FrontierType::A;
    std::vector<int> cells;  ///< ascending cell indices
    double length_m = 0.0;   ///< cell count x resolution
    Vec2 centroid{};
};

class FrontierMap {
public:
    FrontierMap() = default;
    /// Classifies every cell of the map and groups the lines.
    void recompute(const BeliefMap& map);
    /// Updates after the cells in `changed` changed (the list BeliefMap::integrate returns):
    /// reclassifies those cells and their 4-neighbours, then regroups the lines. Equal to
    /// recompute() on the same map.
    void update(const BeliefMap& map, const std::vector<int>& changed);

    FrontierType type(int i) const { return type_[i]; }
    /// Index into lines() of the line holding cell i, -1 when i is no frontier.
    int line_of(int i) const { return line_of_[i]; }
    const std::vector<FrontierLine>& lines() const { return lines_; }
    /// Frontier cells of both types, ascending.
    const std::vector<int>& cells() const { return cells_; }
    int count(FrontierType t) const { return t == FrontierType::A ? count_a_ : count_b_; }

private:
    FrontierType classify(const BeliefMap& map, int i) const;
    void group_lines();

    GridGeometry geometry_;
    std::vector<FrontierType> type_;
    std::vector<int> line_of_;
    std::vector<int> cells_;
    std::vector<FrontierLine> lines_;
    int count_a_ = 0;
    int count_b_ = 0;
};

}  // namespace coex
