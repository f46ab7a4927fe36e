#include "coexplore/frontier/frontier_map.hpp"

#include <gtest/gtest.h>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {
void expect_same(const FrontierMap& a, const FrontierMap& b, int n) {
    for (int i = 0; i < n; ++i) ASSERT_EQ(a.type(i), b.type(i)) << "cell " << i;
    ASSERT_EQ(a.cells(), b.cells());
    ASSERT_EQ(a.lines().size(), b.lines().size());
    for (std::size_t k = 0; k < a.lines().size(); ++k) {
        EXPECT_EQ(a.lines()[k].type, b.lines()[k].type);
        EXPECT_EQ(a.lines()[k].cells, b.lines()[k].cells);
        EXPECT_DOUBLE_EQ(a.lines()[k].length_m, b.lines()[k].length_m);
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

}  // namespace coex
