#pragma once
// 4-connected fill of a grid component by horizontal spans (the scanline seed fill; Heckbert,
// "A Seed Fill Algorithm", Graphics Gems I, 1990): each pop fills a whole run of a row and
// pushes one seed per run of open cells in the rows above and below, so the work per cell is a
// few predicate calls and no division, where a cell-by-cell queue costs a division and four
// neighbour tests per cell. The filled set is the 4-connected component of start, as with any
// order of visit.
#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

/// Calls fill(i) once for every cell of the 4-connected component of start among the cells with
/// open(i, x, y) true, i being g.index(x, y) (nothing when start is not open). fill(i) must make
/// open false for i; open is called on cells of the component and their 4-neighbours only.
/// stack is working memory.
template <typename Open, typename Fill>
void span_fill(const GridGeometry& g, int start, Open&& open, Fill&& fill, std::vector<int>& stack) {
    const int w = g.width, h = g.height;
    if (start < 0 || start >= g.size() || !open(start, start % w, start / w)) return;
    stack.clear();
    stack.push_back(start);
    while (!stack.empty()) {
        const int seed = stack.back();
        stack.pop_back();
        const int y = seed / w, row = y * w;
        int x0 = seed - row, x1 = x0;
        if (!open(seed, x0, y)) continue;  // filled by another span since it was pushed
        while (x0 > 0 && open(row + x0 - 1, x0 - 1, y)) --x0;
        while (x1 + 1 < w && open(row + x1 + 1, x1 + 1, y)) ++x1;
        for (int x = x0; x <= x1; ++x) fill(row + x);
        for (const int ny : {y - 1, y + 1}) {
            if (ny < 0 || ny >= h) continue;
            const int next = ny * w;
            bool in_run = false;
            for (int x = x0; x <= x1; ++x) {
                const bool o = open(next + x, x, ny);
                if (o && !in_run) stack.push_back(next + x);
                in_run = o;
            }
        }
    }
}

}  // namespace coex
