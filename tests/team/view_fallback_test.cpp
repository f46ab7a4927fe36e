// The UGV's next-best-view fallback (best_view) on hand-made belief maps.
#include "coexplore/team/view_fallback.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "coexplore/util/rng.hpp"
#include "coexplore/util/worker_thread.hpp"

namespace coex {
namespace {

constexpr float kNever = std::numeric_limits<float>::infinity();

// 60 x 40 cells at 0.1 m: a known free room x < 30 closed by a wall at x = 30 with gaps at
// y in [lo, hi] of each pair; unknown beyond. The UGV may stand on x in [5, 25), y in [5, 35).
struct Room {
    BeliefMap b{GridGeometry{60, 40, 0.1, 0.0, 0.0}};
    std::vector<std::uint8_t> passable;
    std::vector<float> missed;
    explicit Room(std::vector<std::pair<int, int>> gaps = {{18, 21}}) {
        const GridGeometry& g = b.geometry();
        for (int y = 0; y < g.height; ++y) {
            const bool gap = std::any_of(gaps.begin(), gaps.end(), [y](const std::pair<int, int>& r) { return y >= r.first && y <= r.second; });
            for (int x = 0; x <= 30; ++x) {
                const bool wall = x == 0 || y == 0 || y == g.height - 1 || (x == 30 && !gap);
                if (wall) b.set(g.index(x, y), CellState::Occupied, 1.0f);
                else if (x < 30) b.set(g.index(x, y), CellState::Free);
            }
        }
        passable.assign(static_cast<std::size_t>(g.size()), 0);
        missed.assign(passable.size(), kNever);
        for (int y = 5; y < 35; ++y)
            for (int x = 5; x < 25; ++x) passable[g.index(x, y)] = 1;
    }
    int at(int x, int y) const { return b.geometry().index(x, y); }
};

TEST(ViewFallback, LooksThroughTheGapItCannotDriveThrough) {
    Room r;
    const ViewChoice v = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{});
    ASSERT_FALSE(v.cells.empty());
    EXPECT_EQ(v.cells.front(), r.at(6, 6));
    EXPECT_GE(v.gain, ViewParams{}.min_gain);
    EXPECT_EQ(static_cast<int>(v.promised.size()), v.gain);
    // Every cell of the path is passable, and the view lies on it last.
    for (int i : v.cells) EXPECT_TRUE(r.passable[i]);
    // The promised cells lie beyond the wall, seen through the gap.
    for (int i : v.promised) {
        EXPECT_GE(r.b.geometry().cell_of_index(i).x, 30);  // the gap itself is unknown too
        EXPECT_EQ(r.b.state(i), CellState::Unknown);
    }
    // A view in line with the gap sees more than one at the bottom of the room would.
    const Cell end = r.b.geometry().cell_of_index(v.cells.back());
    EXPECT_GE(end.y, 10);
}

TEST(ViewFallback, NoViewWhenNothingUnknownIsInSight) {
    Room r(std::vector<std::pair<int, int>>{});  // no gap: the room is closed
    EXPECT_TRUE(best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}).cells.empty());
}

TEST(ViewFallback, CellsMissedFromUpCloseAreGivenUp) {
    Room r;
    const ViewChoice v = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{});
    ASSERT_FALSE(v.cells.empty());
    for (int i = 0; i < r.b.geometry().size(); ++i)
        if (r.b.state(i) == CellState::Unknown) r.missed[i] = 0.0f;
    EXPECT_TRUE(best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}).cells.empty());
}

TEST(ViewFallback, ViewsNearTheStartAreNotCandidates) {
    // Only the start and its neighbours are passable: no candidate 0.5 m away.
    Room r;
    std::fill(r.passable.begin(), r.passable.end(), 0);
    for (int y = 19; y <= 21; ++y)
        for (int x = 26; x <= 28; ++x) r.passable[r.at(x, y)] = 1;
    EXPECT_TRUE(best_view(r.b, r.at(27, 20), r.passable, r.missed, ViewParams{}).cells.empty());
}

TEST(ViewFallback, AShorterDriveWinsAtEqualGain) {
    // Two gaps in line with the room's two halves: the view near the start is chosen.
    const Room r({{8, 10}, {29, 31}});
    const GridGeometry& g = r.b.geometry();
    const ViewChoice v = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{});
    ASSERT_FALSE(v.cells.empty());
    EXPECT_LT(g.cell_of_index(v.cells.back()).y, 20);
}

TEST(ViewFallback, FindsAViewBeyondTheNearestCandidates) {
    // A hall 30 m long, known free, whose only opening is a gap in its far end wall: the nearest
    // candidates by driving distance lie in known space far from any unknown cell. Candidates
    // out of the laser's range of every unknown cell are not counted against max_candidates.
    BeliefMap b(GridGeometry{320, 20, 0.1, 0.0, 0.0});
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x <= 300; ++x) {
            const bool wall = x == 0 || y == 0 || y == g.height - 1 || (x == 300 && (y < 9 || y > 11));
            if (wall) b.set(g.index(x, y), CellState::Occupied, 1.0f);
            else if (x < 300) b.set(g.index(x, y), CellState::Free);
        }
    std::vector<std::uint8_t> passable(static_cast<std::size_t>(g.size()), 0);
    std::vector<float> missed(passable.size(), kNever);
    for (int y = 5; y < 15; ++y)
        for (int x = 5; x < 295; ++x) passable[g.index(x, y)] = 1;
    ViewParams params;
    params.max_candidates = 20;
    const ViewChoice v = best_view(b, g.index(6, 6), passable, missed, params);
    ASSERT_FALSE(v.cells.empty());
    // The view is within the laser's range of the gap, at the hall's far end.
    EXPECT_GE(g.cell_of_index(v.cells.back()).x, 300 - static_cast<int>(params.laser_range_m / g.resolution_m));
    EXPECT_GE(v.gain, params.min_gain);
}

TEST(ViewFallback, ACellMissedFromAfarIsPromisedOnlyByANearerView) {
    // Every unknown cell was missed from 2 m: views count a cell only when nearer than 1 m.
    Room r;
    const ViewChoice first = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{});
    ASSERT_FALSE(first.cells.empty());
    for (int i = 0; i < r.b.geometry().size(); ++i)
        if (r.b.state(i) == CellState::Unknown) r.missed[i] = 2.0f;
    const ViewChoice v = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{});
    ASSERT_FALSE(v.cells.empty());
    const GridGeometry& g = r.b.geometry();
    const Vec2 at = g.center(v.cells.back());
    for (int i : v.promised) {
        const Vec2 c = g.center(i);
        EXPECT_LT(std::hypot(c.x - at.x, c.y - at.y), 1.0);
    }
    EXPECT_LT(v.gain, first.gain);
    // The view moves up to the gap (x = 30): the passable room ends at x = 24, 0.6 m short.
    EXPECT_GE(g.cell_of_index(v.cells.back()).x, 21);
}

void expect_same(const ViewChoice& a, const ViewChoice& b) {
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.promised, b.promised);
    EXPECT_EQ(a.gain, b.gain);
    EXPECT_EQ(a.distance_m, b.distance_m);
}

TEST(ViewFallback, TheGainCacheGivesTheSameViewsAsAFreshSearch) {
    Room r;
    const GridGeometry& g = r.b.geometry();
    ViewGainCache cache;
    expect_same(best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &cache), best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}));
    // The wall's gap closes and a new one opens lower down, noted: the view moves with it.
    std::vector<int> changed;
    for (int y = 5; y <= 21; ++y) {
        const bool gap = y <= 8;
        r.b.set(r.at(30, y), gap ? CellState::Free : CellState::Occupied, gap ? 0.0f : 1.0f);
        changed.push_back(r.at(30, y));
    }
    cache.note_changes(r.b, changed);
    const ViewChoice cached = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &cache);
    expect_same(cached, best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}));
    ASSERT_FALSE(cached.cells.empty());
    EXPECT_LE(g.cell_of_index(cached.cells.back()).y, 14);
    // A change that is not noted: the belief's revision differs, and the cache starts anew.
    for (int y = 5; y <= 8; ++y) r.b.set(r.at(30, y), CellState::Occupied, 1.0f);
    expect_same(best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &cache), best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}));
    // Missed cells, noted: the same as a fresh search.
    for (int y = 9; y <= 30; ++y) r.b.set(r.at(30, y), CellState::Free);
    ViewGainCache warm;
    (void)best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &warm);
    changed.clear();
    for (int i = 0; i < g.size(); ++i)
        if (r.b.state(i) == CellState::Unknown && g.cell_of_index(i).y < 20) {
            r.missed[i] = 1.0f;
            changed.push_back(i);
        }
    warm.note_changes(r.b, changed);
    expect_same(best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &warm), best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}));
}

TEST(ViewFallback, TheDenseFanFindsTheSliverTheCoarseOneMisses) {
    // A wall at x = 60 with a gap of one cell at y = 20, the room known free, and the UGV able to
    // stand only on a strip about 4 m from the gap: the gap subtends about 1.4 degrees there,
    // less than the coarse fan's 3 degrees, and no ray of it from any candidate passes.
    BeliefMap b(GridGeometry{100, 40, 0.1, 0.0, 0.0});
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x <= 60; ++x) {
            const bool wall = x == 0 || y == 0 || y == g.height - 1 || (x == 60 && y != 20);
            if (wall) b.set(g.index(x, y), CellState::Occupied, 1.0f);
            else if (x < 60) b.set(g.index(x, y), CellState::Free);
        }
    std::vector<std::uint8_t> passable(static_cast<std::size_t>(g.size()), 0);
    std::vector<float> missed(passable.size(), kNever);
    for (int x = 10; x <= 22; ++x) passable[g.index(x, 21)] = 1;
    const int start = g.index(10, 21);
    ViewParams params;
    ASSERT_EQ(params.rays, 120);
    EXPECT_TRUE(best_view(b, start, passable, missed, params).cells.empty());
    const ViewChoice v = best_view_coarse_then_dense(b, start, passable, missed, params, 720);
    ASSERT_FALSE(v.cells.empty());
    EXPECT_GE(v.gain, params.min_gain);
    for (int i : v.promised) EXPECT_GE(g.cell_of_index(i).x, 60);
    // With no denser fan to try, the coarse answer stands.
    EXPECT_TRUE(best_view_coarse_then_dense(b, start, passable, missed, params, 120).cells.empty());
}

TEST(ViewFallback, EveryCellIsACandidateWhenTheLatticeHasNoView) {
    // The UGV may stand only on a strip of cells off the lattice (y = 22; the lattice takes
    // every third row and column), looking through the gap of the room: neither fan finds a
    // view among the lattice's candidates, for there are none; every cell as a candidate does.
    Room r;
    std::fill(r.passable.begin(), r.passable.end(), 0);
    for (int x = 10; x <= 24; ++x) r.passable[r.at(x, 22)] = 1;
    const ViewParams params;
    ASSERT_EQ(params.lattice_cells, 3);
    EXPECT_TRUE(best_view(r.b, r.at(10, 22), r.passable, r.missed, params).cells.empty());
    ViewParams dense = params;
    dense.rays = 720;
    EXPECT_TRUE(best_view(r.b, r.at(10, 22), r.passable, r.missed, dense).cells.empty());
    const ViewChoice v = best_view_coarse_then_dense(r.b, r.at(10, 22), r.passable, r.missed, params, 720);
    ASSERT_FALSE(v.cells.empty());
    EXPECT_GE(v.gain, params.min_gain);
    EXPECT_EQ(r.b.geometry().cell_of_index(v.cells.back()).y, 22);
    for (int i : v.promised) EXPECT_GE(r.b.geometry().cell_of_index(i).x, 30);
    // The same with a single fan (no denser one to try).
    EXPECT_FALSE(best_view_coarse_then_dense(r.b, r.at(10, 22), r.passable, r.missed, params, 120).cells.empty());
}

TEST(ViewFallback, CellsLeftOutArePromisedByNoView) {
    // Two gaps in line with the room's halves (AShorterDriveWinsAtEqualGain): the near one's
    // side beyond the wall is left out (a UAV flies there), so the view turns to the far gap.
    const Room r({{8, 10}, {29, 31}});
    const GridGeometry& g = r.b.geometry();
    std::vector<std::uint8_t> left_out(r.passable.size(), 0);
    for (int y = 0; y < 20; ++y)
        for (int x = 30; x < g.width; ++x) left_out[g.index(x, y)] = 1;
    const ViewChoice v = best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, nullptr, &left_out);
    ASSERT_FALSE(v.cells.empty());
    EXPECT_GE(g.cell_of_index(v.cells.back()).y, 20);
    for (int i : v.promised) EXPECT_FALSE(left_out[i]);
    // The same with a cache that saw the search without the left-out cells, told of them.
    ViewGainCache cache;
    (void)best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &cache);
    std::vector<int> changed;
    for (int i = 0; i < g.size(); ++i)
        if (left_out[i]) changed.push_back(i);
    cache.note_changes(r.b, changed);
    expect_same(best_view(r.b, r.at(6, 6), r.passable, r.missed, ViewParams{}, &cache, &left_out), v);
}

// A random room, 6 m x 6 m at 0.1 m: free space with obstacle blocks, a few unknown specks and
// slivers inside, unknown beyond the right wall's gaps, some cells missed before; the UGV may
// stand where a 7 x 7 square around it is free, and starts at the first such cell.
struct RandomRoom {
    BeliefMap b{GridGeometry{60, 60, 0.1, 0.0, 0.0}};
    std::vector<std::uint8_t> passable;
    std::vector<float> missed;
    int start = -1;
};

RandomRoom random_room(std::uint64_t seed) {
    RandomRoom room;
    BeliefMap& b = room.b;
    Rng rng(seed);
    const GridGeometry& g = b.geometry();
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const bool wall = x == 0 || y == 0 || y == g.height - 1 || x == 45;
            if (x > 45) continue;  // unknown
            b.set(g.index(x, y), wall ? CellState::Occupied : CellState::Free, wall ? 1.0f : -1.0f);
        }
    for (int k = 0; k < 3; ++k) {  // gaps in the right wall
        const int y0 = rng.uniform_int(2, 55);
        for (int y = y0; y < y0 + rng.uniform_int(1, 3); ++y) b.set(g.index(45, y), CellState::Free);
    }
    for (int k = 0; k < 6; ++k) {  // obstacle blocks with an unknown inside
        const int x0 = rng.uniform_int(3, 38), y0 = rng.uniform_int(3, 52), w = rng.uniform_int(2, 5), h = rng.uniform_int(2, 5);
        for (int y = y0; y < y0 + h; ++y)
            for (int x = x0; x < x0 + w; ++x) {
                const bool inside = x > x0 && x < x0 + w - 1 && y > y0 && y < y0 + h - 1;
                b.set(g.index(x, y), inside ? CellState::Unknown : CellState::Occupied, inside ? -1.0f : 1.0f);
            }
    }
    for (int k = 0; k < 8; ++k) {  // specks and slivers
        const int x0 = rng.uniform_int(2, 42), y0 = rng.uniform_int(2, 56), len = rng.uniform_int(1, 4);
        const bool across = rng.uniform() < 0.5;
        for (int j = 0; j < len; ++j) b.set(across ? g.index(x0 + j, y0) : g.index(x0, y0 + j), CellState::Unknown);
    }
    std::vector<std::uint8_t>& passable = room.passable;
    std::vector<float>& missed = room.missed;
    passable.assign(static_cast<std::size_t>(g.size()), 0);
    missed.assign(passable.size(), kNever);
    for (int y = 4; y < 56; ++y)
        for (int x = 4; x < 42; ++x) {
            bool clear = true;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx) clear = clear && b.state(g.index(x + dx, y + dy)) == CellState::Free;
            passable[g.index(x, y)] = clear ? 1 : 0;
        }
    for (int i = 0; i < g.size(); ++i)
        if (b.state(i) == CellState::Unknown && rng.uniform() < 0.1) missed[i] = static_cast<float>(rng.uniform(0.5, 4.0));
    int& start = room.start;
    for (int i = 0; i < g.size() && start < 0; ++i)
        if (passable[i]) start = i;
    return room;
}

TEST(ViewFallback, CastingOnlyTheRaysTowardsUnknownEntriesGivesTheGainsOfEveryRay) {
    // The rays cast only towards the unknown cells with a free 4-neighbour give the views of all
    // rays, with the coarse and with the laser's fan.
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const RandomRoom r = random_room(seed);
        ASSERT_GE(r.start, 0) << seed;
        for (const int rays : {120, 720}) {
            ViewParams some, all;
            some.rays = all.rays = rays;
            some.min_gain = all.min_gain = 1;  // every candidate's gain decides
            all.only_rays_into_unknown = false;
            SCOPED_TRACE("seed " + std::to_string(seed) + ", rays " + std::to_string(rays));
            const ViewChoice with = best_view(r.b, r.start, r.passable, r.missed, some), without = best_view(r.b, r.start, r.passable, r.missed, all);
            expect_same(with, without);
        }
    }
}

TEST(ViewFallback, AWorkerCastsTheGainsOfOneThread) {
    // The candidates' gains cast on two threads give the view of one, with and without caches
    // (filled on two threads, then read after a change), on the lattice and on every cell.
    WorkerThread worker;
    int with_view = 0;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        RandomRoom r = random_room(seed);
        ASSERT_GE(r.start, 0) << seed;
        for (const int lattice : {1, 3}) {
            ViewParams params;
            params.lattice_cells = lattice;
            params.min_gain = 1;
            SCOPED_TRACE("seed " + std::to_string(seed) + ", lattice " + std::to_string(lattice));
            ViewGainCache one_cache, two_cache;
            const ViewChoice one = best_view(r.b, r.start, r.passable, r.missed, params, &one_cache);
            expect_same(best_view(r.b, r.start, r.passable, r.missed, params, &two_cache, nullptr, &worker), one);
            expect_same(best_view(r.b, r.start, r.passable, r.missed, params, nullptr, nullptr, &worker), one);
            if (one.cells.empty()) continue;
            ++with_view;
            // The view is seen: its promised cells become free, noted in both caches.
            RandomRoom seen = r;
            for (const int i : one.promised) seen.b.set(i, CellState::Free);
            one_cache.note_changes(seen.b, one.promised);
            two_cache.note_changes(seen.b, one.promised);
            const ViewChoice next = best_view(seen.b, seen.start, seen.passable, seen.missed, params, &one_cache);
            expect_same(best_view(seen.b, seen.start, seen.passable, seen.missed, params, &two_cache, nullptr, &worker), next);
            expect_same(best_view(seen.b, seen.start, seen.passable, seen.missed, params), next);
        }
    }
    EXPECT_GE(with_view, 18);
}

}  // namespace
}  // namespace coex
