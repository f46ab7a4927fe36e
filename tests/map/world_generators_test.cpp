#include "coexplore/map/world_generators.hpp"

#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "coexplore/map/inflation.hpp"
#include "coexplore/map/ros_map.hpp"
#include "coexplore/util/atomic_file.hpp"

namespace coex {

class Generators : public ::testing::TestWithParam<std::string> {};

TEST_P(Generators, MeetTheEnvironmentContract) {
    const std::string env = GetParam();
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const World w = generate_world(env, seed);
        const GridGeometry& g = w.geometry();
        EXPECT_DOUBLE_EQ(g.resolution_m, 0.1);
        if (env == "outdoor") {
            EXPECT_DOUBLE_EQ(g.width_m(), 17.0);
            EXPECT_DOUBLE_EQ(g.height_m(), 8.0);
        } else {
            EXPECT_DOUBLE_EQ(g.width_m(), 20.0);
            EXPECT_DOUBLE_EQ(g.height_m(), 20.0);
        }
        EXPECT_TRUE(w.airspace_free());
        // Start region free, heights within 0.3..1.8 m, hidden cells under 4 %.
        for (int y = 0; y < 15; ++y)
            for (int x = 0; x < 15; ++x) ASSERT_FALSE(w.is_obstacle(Cell{x, y})) << env << " seed " << seed;
        for (int i = 0; i < g.size(); ++i)
            if (w.is_obstacle(i)) {
                ASSERT_GE(w.height_m(i), 0.3 - 1e-6);
                ASSERT_LE(w.height_m(i), 1.8 + 1e-6);
            }
        EXPECT_LT(w.hidden_obstacle_count(), 0.04 * g.size()) << env << " seed " << seed;
        EXPECT_GT(w.obstacle_count(), 0.01 * g.size()) << env;
        // Every free cell is swept by the body of a UGV reachable from the start that keeps the
        // simulator's planning clearance (radius 0.3 m + safety margin 0.15 m).
        World copy = w;
        EXPECT_EQ(fill_unreachable_free_space(copy, kGeneratedWorldClearance), 0) << env << " seed " << seed;
    }
}

TEST_P(Generators, SameSeedSameBytesDifferentSeedDifferentWorld) {
    const std::string env = GetParam();
    test::TempDir dir;
    save_ros_map(generate_world(env, 11), dir.file("a"));
    save_ros_map(generate_world(env, 11), dir.file("b"));
    save_ros_map(generate_world(env, 12), dir.file("c"));
    EXPECT_EQ(read_file(dir.file("a.pgm")), read_file(dir.file("b.pgm")));
    EXPECT_EQ(read_file(dir.file("a.height.pgm")), read_file(dir.file("b.height.pgm")));
    EXPECT_NE(read_file(dir.file("a.pgm")), read_file(dir.file("c.pgm")));
}

// Seeds 1-12 are twelve different worlds, not near copies: two worlds share few obstacle cells
// of the same height (each box or wall segment draws its own height). Before the generator was
// seeded with a hash, the random world of seed s + 5 was that of seed s without its first box.
TEST_P(Generators, SeedsOneToTwelveAreUnrelatedWorlds) {
    const std::string env = GetParam();
    std::vector<World> worlds;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) worlds.push_back(generate_world(env, seed));
    for (std::size_t a = 0; a < worlds.size(); ++a)
        for (std::size_t b = a + 1; b < worlds.size(); ++b) {
            int same = 0, either = 0;
            for (int i = 0; i < worlds[a].geometry().size(); ++i) {
                const bool oa = worlds[a].is_obstacle(i), ob = worlds[b].is_obstacle(i);
                if (oa || ob) ++either;
                if (oa && ob && worlds[a].height_m(i) == worlds[b].height_m(i)) ++same;
            }
            EXPECT_LT(same, 0.2 * either) << env << " seeds " << a + 1 << " and " << b + 1;
        }
}

// --size: another size keeps the density of obstacles and the clearance; the paper's size given
// explicitly is the default world, bit for bit.
TEST_P(Generators, OtherSizesKeepTheDensityAndTheClearance) {
    const std::string env = GetParam();
    const WorldSize paper = paper_size(env);
    double density_paper = 0;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const World w = generate_world(env, seed), same = generate_world(env, seed, paper);
        ASSERT_EQ(w.geometry().size(), same.geometry().size());
        for (int i = 0; i < w.geometry().size(); ++i) ASSERT_EQ(w.height_m(i), same.height_m(i)) << env << " seed " << seed;
        density_paper += static_cast<double>(w.obstacle_count()) / w.geometry().size() / 3;
    }
    const World big = generate_world(env, 1, {2 * paper.width_m, 2 * paper.height_m});
    EXPECT_DOUBLE_EQ(big.geometry().width_m(), 2 * paper.width_m);
    EXPECT_DOUBLE_EQ(big.geometry().height_m(), 2 * paper.height_m);
    World copy = big;
    EXPECT_EQ(fill_unreachable_free_space(copy, kGeneratedWorldClearance), 0) << env;
    EXPECT_NEAR(static_cast<double>(big.obstacle_count()) / big.geometry().size() / density_paper, 1.0, 0.25) << env;
    EXPECT_THROW((void)generate_world(env, 1, {2.0, 20.0}), InputError);
    EXPECT_THROW((void)generate_world(env, 1, {20.0, 1e9}), InputError);
}

INSTANTIATE_TEST_SUITE_P(AllEnvironments, Generators, ::testing::Values("maze", "fence", "random", "outdoor"));

TEST(Generators, UnknownNameIsAnInputError) { EXPECT_THROW((void)generate_world("moon", 1), InputError); }

TEST(Generators, MazeIsConnectedForTheUgv) {
    const World w = generate_maze(5);
    const GridGeometry& g = w.geometry();
    std::vector<std::uint8_t> blocked(g.size());
    for (int i = 0; i < g.size(); ++i) blocked[i] = w.is_obstacle(i);
    const auto inflated = inflate(g, blocked, 0.3);
    std::vector<std::uint8_t> passable(g.size());
    int cfree = 0;
    for (int i = 0; i < g.size(); ++i) cfree += passable[i] = !inflated[i];
    const auto reached = flood_fill(g, passable, g.index(g.cell_at(w.start())));
    int n = 0;
    for (auto r : reached) n += r;
    EXPECT_EQ(n, cfree);
}

}  // namespace coex
