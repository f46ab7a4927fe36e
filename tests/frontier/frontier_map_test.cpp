#include "coexplore/frontier/frontier_map.hpp"

#include <gtest/gtest.h>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {
void expect_same(const FrontierMap& a, const FrontierMap& b, int n) {
    for (int i = 0; i < n; ++i) {
        ASSERT_EQ(a.type(i), b.type(i)) << "cell " << i;
        ASSERT_EQ(a.line_of(i), b.line_of(i)) << "cell " << i;
    }
    ASSERT_EQ(a.cells(), b.cells());
    ASSERT_EQ(a.count(FrontierType::A), b.count(FrontierType::A));
    ASSERT_EQ(a.count(FrontierType::B), b.count(FrontierType::B));
    ASSERT_EQ(a.lines().size(), b.lines().size());
    for (std::size_t k = 0; k < a.lines().size(); ++k) {
        EXPECT_EQ(a.lines()[k].type, b.lines()[k].type);
        EXPECT_EQ(a.lines()[k].cells, b.lines()[k].cells);
        EXPECT_EQ(a.lines()[k].length_m, b.lines()[k].length_m);  // bit for bit
        EXPECT_EQ(a.lines()[k].centroid, b.lines()[k].centroid);
    }
}
}  // namespace

TEST(Frontiers, HandMadeMapHasKnownCountsAndLines) {
    // 6 x 4 map: a free 3 x 2 block at the lower left, an occupied column at x = 3, rest unknown.
    BeliefMap m(GridGeometry{6, 4, 0.5, 0, 0});
    const GridGeometry& g = m.geometry();
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) m.set(g.index(x, y), CellState::Free);
    for (int y = 0; y < 4; ++y) m.set(g.index(3, y), CellState::Occupied, 1.0f);
    FrontierMap f;
    f.recompute(m);
    // Free cells with an unknown 4-neighbour: (0,1), (1,1), (2,1). (0,0)-(2,0) have none.
    EXPECT_EQ(f.count(FrontierType::A), 3);
    // Occupied cells with an unknown 4-neighbour: all four of the column (x = 4 is unknown).
    EXPECT_EQ(f.count(FrontierType::B), 4);
    ASSERT_EQ(f.lines().size(), 2u);
    const FrontierLine& a = f.lines()[0].type == FrontierType::A ? f.lines()[0] : f.lines()[1];
    EXPECT_EQ(a.cells.size(), 3u);
    EXPECT_DOUBLE_EQ(a.length_m, 1.5);
    EXPECT_DOUBLE_EQ(a.centroid.x, 0.75);
    EXPECT_DOUBLE_EQ(a.centroid.y, 0.75);
    EXPECT_EQ(f.line_of(g.index(0, 0)), -1);
}

TEST(Frontiers, IncrementalUpdateEqualsFullRecompute) {
    for (const std::string env : {"maze", "random", "fence"}) {
        const World w = generate_world(env, 3);
        BeliefMap m = BeliefMap::for_world(w);
        FrontierMap incremental, full;
        incremental.recompute(m);
        LaserScanner laser;
        DepthCamera camera;
        Rng rng(9);
        for (int step = 0; step < 25; ++step) {
            Vec2 p;
            do p = {rng.uniform(0.5, 19.5), rng.uniform(0.5, 19.5)};
            while (w.is_obstacle(w.geometry().index(w.geometry().cell_at(p))));
            const Observation obs = step % 3 == 2 ? camera.capture(w, p) : laser.scan(w, p);
            const auto changed = m.integrate(obs, step % 3 == 2 ? Observer::Uav : Observer::Ugv);
            incremental.update(m, changed);
            full.recompute(m);
            expect_same(incremental, full, w.geometry().size());
        }
        EXPECT_GT(full.count(FrontierType::A) + full.count(FrontierType::B), 0);
    }
}

TEST(Frontiers, IncrementalUpdateEqualsFullRecomputeAsSingleCellsSplitMergeAndRetypeLines) {
    // A 24 x 18 map, random cells set one to four at a time to a random state: lines split
    // (a cell of a line becomes known inside), merge (a cell joins two lines), change type
    // (free <-> occupied next to unknown) and vanish; after each step the incremental map must
    // equal a full recompute, line numbers and centroids included.
    const GridGeometry g{24, 18, 0.1, -1.0, 2.0};
    BeliefMap m(g);
    Rng rng(11);
    for (int i = 0; i < g.size(); ++i)
        if (rng.uniform() < 0.6) m.set(i, rng.uniform() < 0.7 ? CellState::Free : CellState::Occupied);
    FrontierMap incremental, full;
    incremental.recompute(m);
    const CellState states[3] = {CellState::Free, CellState::Occupied, CellState::Unknown};
    for (int step = 0; step < 3000; ++step) {
        std::vector<int> changed;
        const int k = 1 + static_cast<int>(rng.uniform() * 4);
        for (int c = 0; c < k; ++c) {
            const int i = std::min(g.size() - 1, static_cast<int>(rng.uniform() * g.size()));
            if (m.set(i, states[std::min(2, static_cast<int>(rng.uniform() * 3))])) changed.push_back(i);
        }
        incremental.update(m, changed);
        full.recompute(m);
        expect_same(incremental, full, g.size());
        if (::testing::Test::HasFatalFailure()) FAIL() << "step " << step;
    }
}

}  // namespace coex
