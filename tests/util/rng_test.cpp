#include "coexplore/util/rng.hpp"

#include <gtest/gtest.h>

#include <set>

namespace coex {

// Neighbouring seeds must give unrelated streams. With the state started at an affine function
// of the seed, seed s + 1 replayed seed s's stream one draw later.
TEST(Rng, NeighbouringSeedsShareNoDraws) {
    std::set<std::uint64_t> seen;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Rng rng(seed);
        for (int k = 0; k < 1000; ++k) EXPECT_TRUE(seen.insert(rng.next_u64()).second) << "seed " << seed << " draw " << k;
    }
}

TEST(Rng, SameSeedSameStreamAndRangesHold) {
    Rng a(5), b(5);
    for (int k = 0; k < 100; ++k) {
        const int i = a.uniform_int(3, 10);
        EXPECT_EQ(i, b.uniform_int(3, 10));
        EXPECT_GE(i, 3);
        EXPECT_LE(i, 10);
        const double u = a.uniform(-1.0, 2.0);
        EXPECT_EQ(u, b.uniform(-1.0, 2.0));
        EXPECT_GE(u, -1.0);
        EXPECT_LT(u, 2.0);
    }
}

}  // namespace coex
