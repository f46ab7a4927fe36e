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
    /// reclassifies those cells and their 4-neighbours, then regroups the lines those that
    /// changed type belong to or touch (the others are kept). Equal to recompute() on the same
    /// map, bit for bit.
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
    void group_lines();  // every line, from cells_ (line_of_ all -1)
    void regroup();      // the lines retyped_ affects (update)
    FrontierLine grow_line(int seed, int id);  // the line of seed over cells with line_of_ -1, marked id

    struct Retyped {
        int cell;
        FrontierType old;
    };

    GridGeometry geometry_;
    std::vector<FrontierType> type_;
    std::vector<int> line_of_;
    std::vector<int> cells_;
    std::vector<FrontierLine> lines_;
    int count_a_ = 0;
    int count_b_ = 0;
    std::vector<Retyped> retyped_;       // update: the cells whose type changed
    std::vector<std::uint8_t> affected_;  // regroup: per line, whether it is grouped again
    std::vector<int> seeds_;             // regroup: the cells grouped again, ascending
};

}  // namespace coex
