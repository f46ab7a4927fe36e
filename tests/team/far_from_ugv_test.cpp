#include "coexplore/team/far_from_ugv.hpp"

#include <gtest/gtest.h>

namespace coex {

TEST(FarFromUgv, WeightsGrowWithTheDrivingDistanceAndSpareObstacleTops) {
    // 10 m x 4 m, UGV at (0.5, 0.5); a wall at x = 2.0..2.1 m from y = 0 to 3 m, so that a cell
    // just behind it is 0.7 m away in a straight line but about 5.6 m by road (round its end).
    const GridGeometry g{100, 40, 0.1, 0, 0};
    std::vector<std::uint8_t> drivable(g.size(), 1);
    BeliefMap belief(g);
    for (int i = 0; i < g.size(); ++i) belief.set(i, CellState::Free);
    for (int y = 0; y < 30; ++y) {
        drivable[g.index(20, y)] = 0;
        belief.set(g.index(20, y), CellState::Occupied);
    }
    // An unknown cell next to the wall's top makes that wall cell an obstacle top (frontier B).
    belief.set(g.index(21, 29), CellState::Unknown);
    FrontierMap frontiers;
    frontiers.recompute(belief);
    ASSERT_EQ(frontiers.type(g.index(20, 29)), FrontierType::B);
    std::vector<float> w;
    const auto is_drivable = [&](int i) { return drivable[i] != 0; };
    const FarFromUgvParams p{2.0, 8.0};
    far_from_ugv_weights(g, g.index(5, 5), is_drivable, frontiers, p, w);
    ASSERT_EQ(w.size(), static_cast<std::size_t>(g.size()));
    EXPECT_FLOAT_EQ(w[g.index(5, 5)], 1.0f);                      // under the UGV
    EXPECT_NEAR(w[g.index(15, 5)], 1.0 + 2.0 * 1.0 / 8.0, 1e-6);  // 1 m straight ahead
    // Behind the wall: weighed by the road round it, not by the straight line.
    const float behind = w[g.index(25, 5)];
    EXPECT_GT(behind, 1.0f + 2.0f * 5.0f / 8.0f);
    EXPECT_LT(behind, 1.0f + 2.0f * 6.5f / 8.0f);
    EXPECT_FLOAT_EQ(w[g.index(95, 35)], 3.0f);   // beyond 8 m: saturated
    EXPECT_FLOAT_EQ(w[g.index(20, 29)], 1.0f);   // the obstacle top
    EXPECT_FLOAT_EQ(w[g.index(20, 10)], 3.0f);   // a wall cell the UGV cannot reach
    // Gain 0: every weight is 1.
    far_from_ugv_weights(g, g.index(5, 5), is_drivable, frontiers, FarFromUgvParams{0.0, 8.0}, w);
    for (float x : w) ASSERT_FLOAT_EQ(x, 1.0f);
}

// The sparse form reused from call to call (as the coordinator does, one per UGV) gives the
// weights of a fresh call wherever the UGV moves: the cells the last call set are reset.
TEST(FarFromUgv, ReusedSparseWeightsEqualFreshOnes) {
    const GridGeometry g{120, 90, 0.1, 0, 0};
    BeliefMap belief(g);
    for (int i = 0; i < g.size(); ++i) belief.set(i, CellState::Free);
    for (int y = 10; y < 80; ++y) belief.set(g.index(60, y), CellState::Occupied);
    belief.set(g.index(61, 40), CellState::Unknown);
    FrontierMap frontiers;
    frontiers.recompute(belief);
    const auto drivable = [&](int i) { return belief.state(i) != CellState::Occupied; };
    const FarFromUgvParams p{1.0, 3.0};
    SparseWeights reused;
    for (const Cell c : {Cell{5, 5}, Cell{100, 80}, Cell{58, 40}, Cell{5, 5}}) {
        far_from_ugv_weights(g, g.index(c.x, c.y), drivable, frontiers, p, reused);
        std::vector<float> fresh;
        far_from_ugv_weights(g, g.index(c.x, c.y), drivable, frontiers, p, fresh);
        ASSERT_EQ(reused.values.size(), fresh.size());
        for (int i = 0; i < g.size(); ++i) ASSERT_EQ(reused.values[i], fresh[i]) << "UGV at " << c.x << "," << c.y << " cell " << i;
        EXPECT_LT(reused.changed.size(), static_cast<std::size_t>(g.size()) / 2);  // a 3 m disk and the tops, not the map
    }
}

}  // namespace coex
