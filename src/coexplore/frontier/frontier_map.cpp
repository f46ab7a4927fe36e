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
    // Reclassify the changed cells and their 4-neighbours (the only cells whose unknown
    // 4-neighbour can have changed), noting each cell whose type changed with its old type.
    retyped_.clear();
    const std::size_t listed = cells_.size();
    auto reclassify = [&](int i) {
        const FrontierType t = classify(map, i);
        if (t == type_[i]) return;
        if (type_[i] == FrontierType::None) cells_.push_back(i);  // removals are swept below
        retyped_.push_back({i, type_[i]});
        type_[i] = t;
    };
    for (int i : changed) {
        reclassify(i);
        const Cell c = geometry_.cell_of_index(i);
        for (int k = 0; k < 4; ++k)
            if (geometry_.contains(c.x + kDx4[k], c.y + kDy4[k])) reclassify(geometry_.index(c.x + kDx4[k], c.y + kDy4[k]));
    }
    if (retyped_.empty()) return;
    // cells_: the ascending list before, and the new cells after it (each once: a cell is
    // reclassified against the final map, so its type changes once).
    std::sort(cells_.begin() + static_cast<std::ptrdiff_t>(listed), cells_.end());
    std::inplace_merge(cells_.begin(), cells_.begin() + static_cast<std::ptrdiff_t>(listed), cells_.end());
    cells_.erase(std::remove_if(cells_.begin(), cells_.end(), [&](int i) { return type_[i] == FrontierType::None; }), cells_.end());
    for (const auto& [i, old] : retyped_) {
        if (old != FrontierType::None) --(old == FrontierType::A ? count_a_ : count_b_);
        if (type_[i] != FrontierType::None) ++(type_[i] == FrontierType::A ? count_a_ : count_b_);
    }
    regroup();
}

void FrontierMap::regroup() {
    // Lines are the 8-connected components of each type. Only those that hold a retyped cell
    // (it left them, or changed their type) or touch one of their type (it joins them) can
    // differ; every other line keeps its cells, length and centroid. The affected lines are
    // grouped again from their cells and the retyped ones. Lines are numbered by their smallest
    // cell, as group_lines numbers them, so the result is recompute()'s.
    affected_.assign(lines_.size(), 0);
    for (const auto& [i, old] : retyped_) {
        if (line_of_[i] >= 0) affected_[line_of_[i]] = 1;
        const FrontierType t = type_[i];
        if (t == FrontierType::None) continue;
        const Cell c = geometry_.cell_of_index(i);
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (!geometry_.contains(nx, ny)) continue;
            const int j = geometry_.index(nx, ny);
            if (type_[j] == t && line_of_[j] >= 0) affected_[line_of_[j]] = 1;
        }
    }
    // The cells to group again: those of the affected lines that are still frontiers, and the
    // retyped ones that are; ascending, so that each new line starts at its smallest cell.
    seeds_.clear();
    for (std::size_t l = 0; l < lines_.size(); ++l)
        if (affected_[l])
            for (int i : lines_[l].cells) {
                line_of_[i] = -1;
                if (type_[i] != FrontierType::None) seeds_.push_back(i);
            }
    for (const auto& [i, old] : retyped_) {
        line_of_[i] = -1;
        if (type_[i] != FrontierType::None && old == FrontierType::None) seeds_.push_back(i);
    }
    std::sort(seeds_.begin(), seeds_.end());
    seeds_.erase(std::unique(seeds_.begin(), seeds_.end()), seeds_.end());
    // New lines, marked -2 - k while grown (their cells are free of any kept line: a kept line
    // of the same type next to them would have been affected).
    std::vector<FrontierLine> fresh;
    for (int seed : seeds_) {
        if (line_of_[seed] != -1) continue;
        fresh.push_back(grow_line(seed, -2 - static_cast<int>(fresh.size())));
    }
    // Kept and new lines merged by their smallest cell; the cells of lines whose number changed
    // are told their new one.
    std::vector<FrontierLine> merged;
    merged.reserve(lines_.size() + fresh.size());
    std::size_t kept = 0, k = 0;
    auto next_kept = [&] {
        while (kept < lines_.size() && affected_[kept]) ++kept;
    };
    next_kept();
    while (kept < lines_.size() || k < fresh.size()) {
        const bool take_kept = k == fresh.size() || (kept < lines_.size() && lines_[kept].cells.front() < fresh[k].cells.front());
        const int id = static_cast<int>(merged.size());
        if (take_kept) {
            if (static_cast<std::size_t>(id) != kept)
                for (int i : lines_[kept].cells) line_of_[i] = id;
            merged.push_back(std::move(lines_[kept]));
            ++kept;
            next_kept();
        } else {
            for (int i : fresh[k].cells) line_of_[i] = id;
            merged.push_back(std::move(fresh[k]));
            ++k;
        }
    }
    lines_ = std::move(merged);
}

FrontierLine FrontierMap::grow_line(int seed, int id) {
    // Breadth-first over the 8-neighbours of the seed's type that no line holds yet.
    FrontierLine line;
    line.type = type_[seed];
    std::vector<int>& queue = line.cells;
    queue.assign(1, seed);
    line_of_[seed] = id;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const Cell c = geometry_.cell_of_index(queue[head]);
        for (int k = 0; k < 8; ++k) {
            const int nx = c.x + kDx8[k], ny = c.y + kDy8[k];
            if (!geometry_.contains(nx, ny)) continue;
            const int j = geometry_.index(nx, ny);
            if (type_[j] == line.type && line_of_[j] == -1) {
                line_of_[j] = id;
                queue.push_back(j);
            }
        }
    }
    std::sort(queue.begin(), queue.end());
    line.length_m = static_cast<double>(queue.size()) * geometry_.resolution_m;
    double sx = 0.0, sy = 0.0;
    for (int i : queue) {
        const Vec2 p = geometry_.center(i);
        sx += p.x;
        sy += p.y;
    }
    const double n = static_cast<double>(queue.size());
    line.centroid = {sx / n, sy / n};
    return line;
}

void FrontierMap::group_lines() {
    lines_.clear();
    count_a_ = count_b_ = 0;
    for (int seed : cells_) {
        if (type_[seed] == FrontierType::A) ++count_a_;
        else ++count_b_;
        if (line_of_[seed] >= 0) continue;
        lines_.push_back(grow_line(seed, static_cast<int>(lines_.size())));
    }
}

}  // namespace coex
