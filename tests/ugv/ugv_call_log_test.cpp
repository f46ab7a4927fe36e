#include "coexplore/ugv/ugv_call_log.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "coexplore/util/error.hpp"

namespace coex {

namespace {

std::string temp_path(const char* name) { return testing::TempDir() + name; }

}  // namespace

TEST(UgvCallLog, ReplaysBeliefsFlagsAndClaimsAsRecorded) {
    const GridGeometry g{7, 5, 0.1, -1.0, 2.0};
    UgvCallWriter writer(g, UgvCallParams{0.45, 1.0, 1.0, 0.9, 1.0});
    BeliefMap belief(g);
    std::vector<std::uint8_t> ignored(static_cast<std::size_t>(g.size()), 0);
    belief.set(3, CellState::Free);
    belief.set(34, CellState::Occupied);
    writer.add(0.5, {1, 2}, {0.1, -0.2}, {0, 0.3}, belief, ignored, nullptr);
    belief.set(3, CellState::Occupied);
    belief.set(0, CellState::Outside);
    ignored[10] = 1;
    std::vector<std::uint8_t> claimed = ignored;
    claimed[20] = claimed[21] = 1;
    writer.add(1.5, {3, 4}, {0, 0}, {0, 0}, belief, ignored, &claimed);
    ignored[10] = 0;
    ignored[11] = 1;
    writer.add(2.5, {5, 6}, {0, 0}, {0, 0}, belief, ignored, nullptr);
    const std::string path = temp_path("calls.bin");
    writer.save(path);

    UgvCallReader reader(path);
    EXPECT_EQ(reader.geometry(), g);
    EXPECT_DOUBLE_EQ(reader.params().planning_radius_m, 0.45);
    UgvCall call;
    ASSERT_TRUE(reader.next(call));
    EXPECT_EQ(call.t_s, 0.5);
    EXPECT_EQ(call.v, (Vec2{0.1, -0.2}));
    EXPECT_EQ(call.a, (Vec2{0, 0.3}));
    EXPECT_EQ(call.belief.state(3), CellState::Free);
    EXPECT_EQ(call.belief.state(34), CellState::Occupied);
    EXPECT_EQ(call.belief.state(0), CellState::Unknown);
    EXPECT_FALSE(call.claimed);
    ASSERT_TRUE(reader.next(call));
    EXPECT_EQ(call.belief.state(3), CellState::Occupied);
    EXPECT_EQ(call.belief.state(0), CellState::Outside);
    EXPECT_EQ(call.ignored[10], 1);
    ASSERT_TRUE(call.claimed);
    EXPECT_EQ(*call.claimed, claimed);
    ASSERT_TRUE(reader.next(call));
    EXPECT_EQ(call.p, (Vec2{5, 6}));
    EXPECT_EQ(call.ignored, ignored);
    EXPECT_FALSE(call.claimed);
    EXPECT_FALSE(reader.next(call));
    std::remove(path.c_str());
}

TEST(UgvCallLog, TruncatedOrForeignFilesAreErrorsNamingTheFile) {
    const GridGeometry g{4, 4, 0.1, 0, 0};
    UgvCallWriter writer(g, UgvCallParams{});
    BeliefMap belief(g);
    belief.set(5, CellState::Free);
    writer.add(0, {0.2, 0.2}, {}, {}, belief, std::vector<std::uint8_t>(16, 0), nullptr);
    const std::string path = temp_path("calls_cut.bin");
    writer.save(path);
    std::string bytes;
    {
        std::ifstream in(path, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 3));
    }
    UgvCallReader reader(path);
    UgvCall call;
    try {
        reader.next(call);
        FAIL() << "a truncated record was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << "P5 4 4 255\n";
    }
    EXPECT_THROW(UgvCallReader{path}, InputError);
    std::remove(path.c_str());
}

}  // namespace coex
