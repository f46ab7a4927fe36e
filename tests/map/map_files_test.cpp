// Map loaders against independent counts of every public map in tests/data/maps.
#include <png.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "../test_support.hpp"
#include "coexplore/map/grey_image.hpp"
#include "coexplore/map/movingai_map.hpp"
#include "coexplore/map/ros_map.hpp"
#include "coexplore/map/source_grid.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/util/atomic_file.hpp"

namespace coex {

namespace {

struct Counts {
    int free = 0, occupied = 0, unknown = 0;
};

// Independent reading of a P5 PGM with map_server's rule, straight from the bytes.
Counts count_ros(const std::string& pgm, double occ, double fre) {
    std::ifstream in(pgm, std::ios::binary);
    std::string magic;
    in >> magic;
    auto token = [&] {
        std::string t;
        while (in >> t) {
            if (t[0] == '#') {
                std::string rest;
                std::getline(in, rest);
                continue;
            }
            return std::stoi(t);
        }
        return -1;
    };
    const int w = token(), h = token();
    token();
    in.get();
    Counts c;
    for (int k = 0; k < w * h; ++k) {
        const int v = static_cast<unsigned char>(in.get());
        const double p = (255 - v) / 255.0;
        if (p > occ) ++c.occupied;
        else if (p < fre) ++c.free;
        else ++c.unknown;
    }
    return c;
}

Counts count_movingai(const std::string& path) {
    const std::string text = read_file(path);
    std::istringstream in(text);
    std::string line;
    for (int k = 0; k < 4; ++k) std::getline(in, line);
    Counts c;
    while (std::getline(in, line))
        for (char ch : line) {
            if (ch == '.' || ch == 'G' || ch == 'S') ++c.free;
            else if (ch == '@' || ch == 'O' || ch == 'T' || ch == 'W') ++c.occupied;
        }
    return c;
}

}  // namespace

struct RosCase {
    std::string yaml, pgm;
    double occ, fre;
};

class RosMaps : public ::testing::TestWithParam<RosCase> {};

TEST_P(RosMaps, CountsAgreeWithIndependentCount) {
    const RosCase& c = GetParam();
    const SourceGrid g = load_ros_map(test::data_path(c.yaml));
    const Counts expected = count_ros(test::data_path(c.pgm), c.occ, c.fre);
    EXPECT_EQ(g.count(SourceCell::Free), expected.free);
    EXPECT_EQ(g.count(SourceCell::Occupied), expected.occupied);
    EXPECT_EQ(g.count(SourceCell::Unknown), expected.unknown);
    EXPECT_GT(expected.free, 0);
    EXPECT_GT(expected.occupied, 0);
}

INSTANTIATE_TEST_SUITE_P(AllRosMaps, RosMaps,
                         ::testing::Values(RosCase{"maps/ros/depot/depot.yaml", "maps/ros/depot/depot.pgm", 0.65, 0.25},
                                           RosCase{"maps/ros/turtlebot3_world/map.yaml", "maps/ros/turtlebot3_world/map.pgm", 0.65, 0.196},
                                           RosCase{"maps/ros/smoothers_world/smoothers_world.yaml",
                                                   "maps/ros/smoothers_world/smoothers_world.pgm", 0.65, 0.196}),
                         [](const ::testing::TestParamInfo<RosCase>& p) {
                             std::string name = std::filesystem::path(p.param.pgm).stem().string();
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(RosMap, ThresholdEdgeCaseOfGrey205) {
    // p(205) = 50/255 = 0.19608: free under depot's free_thresh 0.25, unknown under 0.196.
    EXPECT_EQ(classify_grey(205, false, 0.65, 0.25), SourceCell::Free);
    EXPECT_EQ(classify_grey(205, false, 0.65, 0.196), SourceCell::Unknown);
    EXPECT_EQ(classify_grey(0, false, 0.65, 0.196), SourceCell::Occupied);
    EXPECT_EQ(classify_grey(0, true, 0.65, 0.196), SourceCell::Free);
    const SourceGrid depot = load_ros_map(test::data_path("maps/ros/depot/depot.yaml"));
    EXPECT_EQ(depot.count(SourceCell::Unknown), 0) << "depot's 205 cells are free under free_thresh 0.25";
    const SourceGrid tb3 = load_ros_map(test::data_path("maps/ros/turtlebot3_world/map.yaml"));
    EXPECT_GT(tb3.count(SourceCell::Unknown), 0);
}

TEST(RosMap, ImageRowZeroIsTheLargestY) {
    test::TempDir dir;
    GreyImage img{2, 2, {0, 254, 254, 254}};  // top-left pixel occupied
    write_pgm(dir.file("m.pgm"), img);
    write_file_atomically(dir.file("m.yaml"),
                          "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const SourceGrid g = load_ros_map(dir.file("m.yaml"));
    EXPECT_EQ(g.cells[g.geometry.index(0, 1)], SourceCell::Occupied);
    EXPECT_EQ(g.cells[g.geometry.index(0, 0)], SourceCell::Free);
    EXPECT_DOUBLE_EQ(g.geometry.origin_x_m, 1.0);
    EXPECT_DOUBLE_EQ(g.geometry.origin_y_m, 2.0);
}

TEST(RosMap, ReadsAsciiPgmWithCommentsAndPng) {
    test::TempDir dir;
    write_file_atomically(dir.file("a.pgm"), "P2\n# a comment\n3 2\n# another\n255\n0 254 205\n254 0 254\n");
    write_file_atomically(dir.file("a.yaml"),
                          "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const SourceGrid a = load_ros_map(dir.file("a.yaml"));
    EXPECT_EQ(a.count(SourceCell::Occupied), 2);
    EXPECT_EQ(a.count(SourceCell::Free), 3);
    EXPECT_EQ(a.count(SourceCell::Unknown), 1);
    // The same picture as an 8-bit grey PNG.
    const std::uint8_t pixels[6] = {0, 254, 205, 254, 0, 254};
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = 3;
    png.height = 2;
    png.format = PNG_FORMAT_GRAY;
    ASSERT_TRUE(png_image_write_to_file(&png, dir.file("b.png").c_str(), 0, pixels, 0, nullptr));
    write_file_atomically(dir.file("b.yaml"),
                          "image: b.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const SourceGrid b = load_ros_map(dir.file("b.yaml"));
    EXPECT_EQ(b.cells, a.cells);
}

// Files from Windows tools: a UTF-8 byte order mark and CRLF line ends are read as the plain
// file; a 16-bit PGM (maxval 65535) is scaled to 8 bits before the thresholds.
TEST(RosMap, ReadsYamlWithBomAndCrlfAndSixteenBitPgm) {
    test::TempDir dir;
    const std::string wide = std::string("P5\n2 1\n65535\n") + std::string("\x00\x00\xff\xff", 4);
    write_file_atomically(dir.file("w.pgm"), wide);
    write_file_atomically(dir.file("w.yaml"), "\xEF\xBB\xBFimage: w.pgm\r\nresolution: 0.1\r\norigin: [0, 0, 0]\r\nnegate: 0\r\n"
                                              "occupied_thresh: 0.65\r\nfree_thresh: 0.196\r\n");
    const SourceGrid g = load_ros_map(dir.file("w.yaml"));
    ASSERT_EQ(g.cells.size(), 2u);
    EXPECT_EQ(g.cells[0], SourceCell::Occupied);  // 0 of 65535: black
    EXPECT_EQ(g.cells[1], SourceCell::Free);      // 65535 of 65535: white
    EXPECT_DOUBLE_EQ(g.geometry.resolution_m, 0.1);
}

// A header that claims more pixels than kMaxGridCells is refused before anything is allocated,
// and so is a map whose planning grid would be that large.
TEST(RosMap, RefusesHugeGridsBeforeAllocating) {
    test::TempDir dir;
    write_file_atomically(dir.file("huge.pgm"), "P5\n6000 6000\n255\n");
    write_file_atomically(dir.file("ok.pgm"), "P5\n2 2\n255\nabcd");
    const std::string tail = "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    write_file_atomically(dir.file("a.yaml"), "image: huge.pgm\nresolution: 0.1\n" + tail);
    EXPECT_THROW((void)load_ros_map(dir.file("a.yaml")), InputError);
    write_file_atomically(dir.file("b.yaml"), "image: ok.pgm\nresolution: 3000\n" + tail);
    MapOptions options;  // 0.1 m planning cells: 60000 x 60000
    EXPECT_NO_THROW((void)load_ros_map(dir.file("b.yaml")));
    EXPECT_THROW((void)load_source_grid(dir.file("b.yaml"), options), InputError);
    options.planning_resolution_m = 1000.0;  // 6 x 6
    EXPECT_EQ(load_source_grid(dir.file("b.yaml"), options).geometry.width, 2);
}

TEST(RosMap, BadInputNamesFileAndLine) {
    test::TempDir dir;
    write_file_atomically(dir.file("ok.pgm"), "P5\n2 2\n255\nabcd");
    auto expect_error = [&](const std::string& yaml, const std::string& needle) {
        write_file_atomically(dir.file("m.yaml"), yaml);
        try {
            (void)load_ros_map(dir.file("m.yaml"));
            ADD_FAILURE() << "no error for: " << yaml;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    const std::string tail = "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    expect_error("image: ok.pgm\n" + tail, "missing YAML key 'resolution'");
    expect_error("image: ok.pgm\nresolution: -0.1\n" + tail, "m.yaml:2: key 'resolution': must be positive");
    expect_error("image: ok.pgm\nresolution: 0\n" + tail, "must be positive");
    expect_error("image: missing.pgm\nresolution: 0.1\n" + tail, "missing.pgm: no such file");
    write_file_atomically(dir.file("short.pgm"), "P5\n4 4\n255\nabc");
    expect_error("image: short.pgm\nresolution: 0.1\n" + tail, "truncated image");
    write_file_atomically(dir.file("hdr.pgm"), "P5\n# c\nx 4\n255\n");
    expect_error("image: hdr.pgm\nresolution: 0.1\n" + tail, "hdr.pgm:3: bad PGM header");
    expect_error("image: [unclosed\n", "m.yaml");
}

TEST(MovingAi, AllMapsAgreeWithIndependentCount) {
    const char* maps[] = {"Berlin_1_256", "maze-128-128-10", "maze-128-128-2", "maze-32-32-2", "maze-32-32-4",
                          "random-32-32-20", "random-64-64-10", "room-32-32-4", "room-64-64-8", "warehouse-20-40-10-2-2"};
    for (const char* name : maps) {
        const std::string path = test::data_path(std::string("maps/movingai/") + name + ".map");
        const SourceGrid g = load_movingai_map(path, 0.1);
        const Counts c = count_movingai(path);
        EXPECT_EQ(g.count(SourceCell::Free), c.free) << name;
        EXPECT_EQ(g.count(SourceCell::Occupied), c.occupied) << name;
        EXPECT_EQ(g.count(SourceCell::Unknown), 0) << name;
        EXPECT_EQ(g.geometry.size(), c.free + c.occupied) << name;
    }
}

TEST(MovingAi, CrlfAndTreesAreHandled) {
    const std::string berlin = read_file(test::data_path("maps/movingai/Berlin_1_256.map"));
    ASSERT_NE(berlin.find("\r\n"), std::string::npos) << "the copy must keep its CRLF endings";
    const SourceGrid g = load_movingai_map(test::data_path("maps/movingai/Berlin_1_256.map"), 0.1);
    EXPECT_EQ(g.geometry.width, 256);
    const SourceGrid w = load_movingai_map(test::data_path("maps/movingai/warehouse-20-40-10-2-2.map"), 0.1);
    EXPECT_EQ(w.geometry.width, 340);
    EXPECT_EQ(w.geometry.height, 164);
    EXPECT_GT(w.count(SourceCell::Occupied), 0) << "T is an obstacle";
}

TEST(MovingAi, BadInputNamesFileAndLine) {
    test::TempDir dir;
    write_file_atomically(dir.file("a.map"), "type octile\nheight 2\nwidth 3\nmap\n...\n.X.\n");
    try {
        (void)load_movingai_map(dir.file("a.map"), 0.1);
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a.map:6"), std::string::npos) << e.what();
    }
    write_file_atomically(dir.file("b.map"), "type octile\nheight two\nwidth 3\nmap\n");
    EXPECT_THROW((void)load_movingai_map(dir.file("b.map"), 0.1), InputError);
    write_file_atomically(dir.file("c.map"), "type octile\nheight 3\nwidth 3\nmap\n...\n...\n");
    EXPECT_THROW((void)load_movingai_map(dir.file("c.map"), 0.1), InputError);
    EXPECT_THROW((void)load_movingai_map(dir.file("a.map"), 0.0), InputError);
}

TEST(MapImport, ResamplesToPlanningResolution) {
    MapOptions opt;
    const SourceGrid src = load_ros_map(test::data_path("maps/ros/turtlebot3_world/map.yaml"));
    const World w = world_from_source(src, opt);
    EXPECT_EQ(w.geometry().width, 192);
    EXPECT_DOUBLE_EQ(w.geometry().resolution_m, 0.1);
    EXPECT_DOUBLE_EQ(w.geometry().origin_x_m, -10.0);
    // Unknown source cells are outside the explorable area; obstacles get the default height.
    EXPECT_LT(w.explorable_count(), w.geometry().size());
    for (int i = 0; i < w.geometry().size(); ++i)
        if (w.is_obstacle(i)) {
            ASSERT_DOUBLE_EQ(w.height_m(i), 1.0);
        }
    // Any occupied source cell makes its planning cell occupied.
    const GridGeometry& sg = src.geometry;
    for (int j = 0; j < sg.size(); ++j)
        if (src.cells[j] == SourceCell::Occupied) {
            ASSERT_TRUE(w.is_obstacle(w.geometry().index(w.geometry().cell_at(sg.center(j)))));
        }
}

TEST(MapImport, GeneratedWorldRoundTripsThroughFiles) {
    test::TempDir dir;
    for (const std::string& env : environment_names()) {
        const World w = generate_world(env, 7);
        save_ros_map(w, dir.file(env));
        World back = world_from_source(load_source_grid(dir.file(env) + ".yaml", MapOptions{}), MapOptions{});
        back.set_name(w.name());
        back.set_start(w.start());
        EXPECT_TRUE(back == w) << env;
    }
}

}  // namespace coex
