#include "coexplore/frontier/frontier_map.hpp"

#include <algorithm>

namespace coex {

FrontierType FrontierMap::classify(const BeliefMap& map, int i) const {
    const CellState s = map.state(i);
    if (s != CellState::Free && s != CellState::Occupied) return FrontierType::None;
    const Cell c = geometry_.cell_of_index(i);
    for (int k = 0; k < 4; ++k) {
        const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
        if (geometry_.contains(nx, ny) && map.state(geometry_.index(nx, ny)) == CellState::Unknown)
            return s == CellState::Free ? FrontierType::A : FrontierType::B;
    }
    return FrontierType::None;
}

void FrontierMap::recompute(const BeliefMap& map) {
    geometry_ = map.geometry();
    const int n = geometry_.size();
    type_.assign(static_cast<std::size_t>(n), FrontierType::None);
    line_of_.assign(static_cast<std::size_t>(n), -1);
    cells_.clear();
    const auto& states = map.states();
    const int w = geometry_.width, h = geometry_.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int i = y * w + x;
            const CellState s = states[i];
            if (s != CellState::Free && s != CellState::Occupied) continue;
            const bool unknown_nb = (x + 1 < w && states[i + 1] == CellState::Unknown) ||
                                    (x > 0 && states[i - 1] == CellState::Unknown) ||
                                    (y + 1 < h && states[i + w] == CellState::Unknown) ||
                                    (y > 0 && states[i - w] == CellState::Unknown);
            if (!unknown_nb) continue;
            type_[i] = s == CellState::Free ? FrontierType::A : FrontierType::B;
            cells_.push_back(i);
        }
    group_lines();
}

void FrontierMap::update(const BeliefMap& map, const std::vector<int>& changed) {
    if (type_.size() != static_cast<std::size_t>(map.geometry().size()) || !(geometry_ == map.geometry())) {
        recompute(map);
        return;
    }
    bool any = false;
    auto reclassify = [&](int i) {
        const FrontierType t = classify(map, i);
        if (t == type_[i]) return;
        if (type_[i] == FrontierType::None) cells_.push_back(i);  // removals are swept below
        type_[i] = t;
        any = true;
    };
    for (int i : changed) {
        reclassify(i);
        const Cell c = geometry_.cell_of_index(i);
        for (int k = 0; k < 4; ++k)
            if (geometry_.contains(c.x + kDx4[k], c.y + kDy4[k])) reclassify(geometry_.index(c.x + kDx4[k], c.y + kDy4[k]));
    }
    if (!any) return;
    std::sort(cells_.begin(), cells_.end());
    cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
    cells_.erase(std::remove_if(cells_.begin(), cells_.end(), [&](int i) { return type_[i] == FrontierType::None; }), cells_.end());
    for (const FrontierLine& line : lines_)
        for (int i : line.cells) line_of_[i] = -1;
    group_lines();
}

void FrontierMap::group_lines() {
    lines_.clear();
    count_a_ = count_b_ = 0;
    std::vector<int> queue;
    for (int seed : cells_) {
        if (type_[seed] == FrontierType::A) ++count_a_;
        else ++count_b_;
        if (line_of_[seed] >= 0) continue;
        const int id = static_cast<int>(lines_.size());
        FrontierLine line;
        line.type = type_[seed];
        queue.assign(1, seed);
        line_of_[seed] = id;
        for (std::size_t head = 0; head < queue.size(); ++head) {
            const Cell c = geometry_.cell_of_index(queue[head]);
            for (int k = 0; k < 8; ++k) {
                const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
                if (!geometry_.contains(nx, ny)) continue;
                const int j = geometry_.index(nx, ny);
                if (type_[j] == line.type && line_of_[j] < 0) {
                    line_of_[j] = id;
                    queue.push_back(j);
                }
            }
        }
        std::sort(queue.begin(), queue.end());
        line.cells = queue;
        line.length_m = static_cast<double>(queue.size()) * geometry_.resolution_m;
        double sx = 0.0, sy = 0.0;
        for (int i : queue) {
            const Vec2 p = geometry_.center(i);
            sx += p.x;
            sy += p.y;
        }
        const double n = static_cast<double>(queue.size());
        line.centroid = {sx / n, sy / n};
        lines_.push_back(std::move(line));
    }
}

}  // namespace coex
