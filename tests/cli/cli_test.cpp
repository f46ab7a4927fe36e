// The command-line tool as a user runs it: outputs, exit codes and error lines.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>

#include "../test_support.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/util/atomic_file.hpp"

namespace coex {

using Result = test::CliResult;
using test::run_cli;

TEST(Cli, WorldWritesMapThatInfoReadsBack) {
    test::TempDir dir;
    const Result w = run_cli("world --env fence --seed 4 --out " + dir.file("f") + " --png " + dir.file("f.png"));
    ASSERT_EQ(w.code, 0) << w.output;
    for (const char* ext : {".yaml", ".pgm", ".height.pgm", ".png"}) EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("f") + ext)));
    const Result info = run_cli("info --map " + dir.file("f.yaml"));
    ASSERT_EQ(info.code, 0) << info.output;
    const auto j = nlohmann::json::parse(info.output);
    EXPECT_EQ(j["width"], 200);
    EXPECT_EQ(j["height"], 200);
    EXPECT_EQ(j["free"].get<int>() + j["occupied"].get<int>(), 40000);
    EXPECT_EQ(j["unknown"], 0);
}

TEST(Cli, InfoOnMovingAiNeedsResolution) {
    const std::string map = test::data_path("maps/movingai/maze-32-32-2.map");
    const Result ok = run_cli("info --map " + map + " --map-resolution 0.5");
    ASSERT_EQ(ok.code, 0) << ok.output;
    EXPECT_EQ(nlohmann::json::parse(ok.output)["width"], 32);
    const Result bad = run_cli("info --map " + map);
    EXPECT_EQ(bad.code, 3);
    EXPECT_NE(bad.output.find("maze-32-32-2.map"), std::string::npos) << bad.output;
}

TEST(Cli, ObserveReportsFrontiersAndWritesPicture) {
    test::TempDir dir;
    const Result r = run_cli("observe --env maze --ugv 1,1 --uav 1,3 --json " + dir.file("o.json") + " --png " + dir.file("o.png"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(dir.file("o.json")));
    EXPECT_GT(j["ugv_observed_cells"].get<int>(), 100);
    EXPECT_GT(j["uav_observed_cells"].get<int>(), 400);
    EXPECT_GT(j["frontier_a_cells"].get<int>(), 0);
    EXPECT_GT(j["frontier_lines"].size(), 0u);
    EXPECT_TRUE(std::filesystem::exists(dir.file("o.png")));
}

TEST(Cli, BadInputGivesOneLineExitCodeAndNoOutputFile) {
    test::TempDir dir;
    const std::string out = dir.file("o.json");
    auto expect_bad = [&](const std::string& args, int code, const std::string& needle) {
        const Result r = run_cli(args);
        EXPECT_EQ(r.code, code) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        EXPECT_FALSE(std::filesystem::exists(out)) << args;
    };
    expect_bad("observe --env maze --ugv 50,50 --json " + out, 3, "outside the map");
    expect_bad("observe --env maze --ugv 1,x --json " + out, 3, "--ugv");
    expect_bad("observe --env moon --ugv 1,1 --json " + out, 3, "unknown environment");
    expect_bad("observe --map " + dir.file("none.yaml") + " --ugv 1,1 --json " + out, 3, "none.yaml: no such file");
    expect_bad("observe --env maze --ugv 1,1", 2, "usage error");
    expect_bad("frobnicate", 2, "usage error");
    write_file_atomically(dir.file("bad.yaml"), "image: x.pgm\nresolution: 0\n");
    expect_bad("info --map " + dir.file("bad.yaml"), 3, "bad.yaml");
}

TEST(Cli, ObstaclePoseIsRejected) {
    test::TempDir dir;
    // The centre of the first obstacle cell of the maze (seed 1) is no pose for the UGV.
    const World w = generate_world("maze", 1);
    int wall = 0;
    while (!w.is_obstacle(wall)) ++wall;
    const Vec2 p = w.geometry().center(wall);
    const Result r = run_cli("observe --env maze --seed 1 --ugv " + std::to_string(p.x) + "," + std::to_string(p.y) + " --json " + dir.file("o.json"));
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("o.json")));
}

}  // namespace coex

namespace coex {

TEST(Cli, FieldAndUavPlanWriteTheirJson) {
    test::TempDir dir;
    const Result f = run_cli("field --env maze --ugv 1,1 --solver multigrid --json " + dir.file("f.json") + " --png " + dir.file("f.png"));
    ASSERT_EQ(f.code, 0) << f.output;
    const auto fj = nlohmann::json::parse(read_file(dir.file("f.json")));
    EXPECT_TRUE(fj["reached_frontier"].get<bool>());
    EXPECT_GT(fj["iterations"].get<int>(), 0);
    // The default (the configuration's ugv.field_solver: direct) factorises and reaches the same target.
    const Result d = run_cli("field --env maze --ugv 1,1 --json " + dir.file("d.json"));
    ASSERT_EQ(d.code, 0) << d.output;
    const auto dj = nlohmann::json::parse(read_file(dir.file("d.json")));
    EXPECT_EQ(dj["iterations"].get<int>(), 0);
    EXPECT_GT(dj["factor_nonzeros"].get<int>(), 0);
    EXPECT_EQ(dj["target"], fj["target"]);
    EXPECT_GT(fj["corridor"].size(), 0u);
    EXPECT_TRUE(std::filesystem::exists(dir.file("f.png")));
    const Result u = run_cli("uav-plan --env fence --uav 3,3 --vel 0.5,0.1 --json " + dir.file("u.json") + " --png " + dir.file("u.png"));
    ASSERT_EQ(u.code, 0) << u.output;
    const auto uj = nlohmann::json::parse(read_file(dir.file("u.json")));
    // 5 x 5 acceleration levels, depth 2: 25 primitives and 25 children of each one that survives
    // trimming (run's limits: 1 s primitives at 2 m/s^2 trim most of the first level at 1.4 m/s).
    EXPECT_GT(uj["primitives"].get<int>(), 25);
    EXPECT_LE(uj["primitives"].get<int>(), 650);
    EXPECT_EQ((uj["primitives"].get<int>() - 25) % 25, 0);
    EXPECT_TRUE(uj["selector"] == "primitive" || uj["selector"] == "global");
    EXPECT_GT(uj["path"].size(), 1u);
    const Result bad = run_cli("field --env maze --ugv 1,1 --order diagonal --json " + dir.file("g.json"));
    EXPECT_EQ(bad.code, 3) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("g.json")));
    // --solver sor: the same target without the multigrid correction; a bad solver is refused.
    const Result sor = run_cli("field --env maze --ugv 1,1 --solver sor --json " + dir.file("s.json"));
    ASSERT_EQ(sor.code, 0) << sor.output;
    const auto sj = nlohmann::json::parse(read_file(dir.file("s.json")));
    EXPECT_EQ(sj["multigrid_iterations"].get<int>(), 0);
    EXPECT_GT(fj["multigrid_iterations"].get<int>(), 0);
    EXPECT_EQ(sj["target"], fj["target"]);
    const Result bad_solver = run_cli("field --env maze --ugv 1,1 --solver fast --json " + dir.file("h.json"));
    EXPECT_EQ(bad_solver.code, 3) << bad_solver.output;
    EXPECT_NE(bad_solver.output.find("--solver"), std::string::npos) << bad_solver.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("h.json")));
    // --radius: the simulator's inflation by default; a negative one is refused.
    const Result bad_radius = run_cli("field --env maze --ugv 1,1 --radius -0.1 --json " + dir.file("r.json"));
    EXPECT_EQ(bad_radius.code, 3) << bad_radius.output;
    EXPECT_NE(bad_radius.output.find("--radius"), std::string::npos) << bad_radius.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("r.json")));
    const Result bench_radius = run_cli("field-bench --env maze --radius -1 --json " + dir.file("fb.json"));
    EXPECT_EQ(bench_radius.code, 3) << bench_radius.output;
    EXPECT_NE(bench_radius.output.find("--radius"), std::string::npos) << bench_radius.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("fb.json")));
    // --belief: a partly explored ROS map is a belief map.
    const Result b = run_cli("field --belief " + test::data_path("maps/ros/turtlebot3_world/map.yaml") + " --ugv -2,-0.5 --json " + dir.file("b.json"));
    EXPECT_EQ(b.code, 0) << b.output;
}

}  // namespace coex

namespace coex {

TEST(Cli, RunTakesATeamAndItsStarts) {
    test::TempDir dir;
    const Result r = run_cli("run --env maze --ugvs 2 --uavs 1 --ugv-start 1,1 --ugv-start 2.15,1.05 --time-limit 5 --out " + dir.file("t"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(dir.file("t/summary.json")));
    EXPECT_EQ(j["team"]["ugvs"], 2);
    EXPECT_EQ(j["team"]["uavs"], 1);
    EXPECT_DOUBLE_EQ(j["start"]["ugv2"][0].get<double>(), 2.15);
    EXPECT_DOUBLE_EQ(j["start"]["uav"][0].get<double>(), 1.0);  // the UAV starts with the first UGV
    EXPECT_TRUE(j["planning_ms"].contains("ugv1"));
    EXPECT_NE(read_file(dir.file("t/plans.csv")).find(",ugv2,"), std::string::npos);
    const Result bad = run_cli("run --env maze --ugvs -1 --out " + dir.file("x"));
    EXPECT_EQ(bad.code, 3);
    EXPECT_NE(bad.output.find("--ugvs"), std::string::npos) << bad.output;
    const Result none = run_cli("run --env maze --ugvs 0 --uavs 0 --out " + dir.file("x"));
    EXPECT_EQ(none.code, 3) << none.output;
    const Result inside = run_cli("run --env maze --ugvs 2 --ugv-start 1,1 --ugv-start 1.2,1 --out " + dir.file("x"));
    EXPECT_EQ(inside.code, 3) << inside.output;  // the bodies overlap
    EXPECT_FALSE(std::filesystem::exists(dir.file("x")));
}

TEST(Cli, PlanningCommandsPlanWithTheConfigurationOfRun) {
    test::TempDir dir;
    write_file_atomically(dir.file("c.json"),
                          R"({"boxes": [[0, 0, 2, 0.8], [1.2, 0, 2, 2], [1.2, 1.2, 3.2, 2]], "start": [0.4, 0.4], "goal": [2.8, 1.6]})");
    auto pieces = [&](const std::string& config) {
        const Result r = run_cli("traj --corridor " + dir.file("c.json") + config + " --json " + dir.file("t.json"));
        EXPECT_EQ(r.code, 0) << r.output;
        return nlohmann::json::parse(read_file(dir.file("t.json")))["pieces"].get<int>();
    };
    // ugv.max_piece_duration_s: 1 s by default (pieces split as `run` plans), 0: one per box.
    write_file_atomically(dir.file("one_per_box.yaml"), "ugv:\n  max_piece_duration_s: 0\n");
    EXPECT_GT(pieces(""), 3);
    EXPECT_EQ(pieces(" --config " + dir.file("one_per_box.yaml")), 3);
    // The field's inflation and the UAV's limits come from the configuration too.
    write_file_atomically(dir.file("other.yaml"), "ugv:\n  safety_margin_m: 0.3\nuav:\n  max_accel_mps2: 0.5\n");
    for (const std::string& command : {std::string("field --env maze --ugv 1,1"), std::string("uav-plan --env fence --uav 3,3 --vel 0.5,0.1")}) {
        const Result a = run_cli(command + " --json " + dir.file("a.json"));
        const Result b = run_cli(command + " --config " + dir.file("other.yaml") + " --json " + dir.file("b.json"));
        ASSERT_EQ(a.code, 0) << a.output;
        ASSERT_EQ(b.code, 0) << b.output;
        EXPECT_NE(read_file(dir.file("a.json")), read_file(dir.file("b.json"))) << command;
    }
    // A bad configuration names the file and the key.
    write_file_atomically(dir.file("bad.yaml"), "uav:\n  max_accel_mps2: -1\n");
    const Result bad = run_cli("uav-plan --env fence --uav 3,3 --config " + dir.file("bad.yaml") + " --json " + dir.file("x.json"));
    EXPECT_EQ(bad.code, 3);
    EXPECT_NE(bad.output.find("bad.yaml:2"), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

TEST(Cli, TrajForCorridorAndWaypoints) {
    test::TempDir dir;
    write_file_atomically(dir.file("c.json"),
                          R"({"boxes": [[0, 0, 2, 0.8], [1.2, 0, 2, 2], [1.2, 1.2, 3.2, 2]], "start": [0.4, 0.4], "goal": [2.8, 1.6]})");
    const Result c = run_cli("traj --corridor " + dir.file("c.json") + " --json " + dir.file("t.json") + " --png " + dir.file("t.png"));
    ASSERT_EQ(c.code, 0) << c.output;
    const auto cj = nlohmann::json::parse(read_file(dir.file("t.json")));
    EXPECT_TRUE(cj["inside_corridor"].get<bool>());
    EXPECT_GE(cj["pieces"].get<int>(), 3);  // pieces of at most ugv.max_piece_duration_s, as `run` plans
    EXPECT_LE(cj["max_speed_mps"].get<double>(), 1.0 + 1e-6);
    EXPECT_GT(cj["samples"].size(), 10u);
    write_file_atomically(dir.file("w.json"), R"({"waypoints": [[0, 0], [1, 0.5], [2, 0], [3, 1]]})");
    const Result w = run_cli("traj --waypoints " + dir.file("w.json") + " --max-speed 1.0 --json " + dir.file("u.json"));
    ASSERT_EQ(w.code, 0) << w.output;
    EXPECT_LE(nlohmann::json::parse(read_file(dir.file("u.json")))["max_speed_mps"].get<double>(), 1.0 + 1e-6);
    // Bad input: syntax error with its line, a missing key, a negative limit; no output file.
    write_file_atomically(dir.file("bad.json"), "{\"boxes\": [\n[0, 0, 1, 1],\n oops]}");
    const Result bad = run_cli("traj --corridor " + dir.file("bad.json") + " --json " + dir.file("x.json"));
    EXPECT_EQ(bad.code, 3);
    EXPECT_NE(bad.output.find("bad.json:3"), std::string::npos) << bad.output;
    write_file_atomically(dir.file("nokey.json"), R"({"boxes": [[0, 0, 1, 1]]})");
    EXPECT_EQ(run_cli("traj --corridor " + dir.file("nokey.json") + " --json " + dir.file("x.json")).code, 3);
    EXPECT_EQ(run_cli("traj --waypoints " + dir.file("w.json") + " --max-speed -1 --json " + dir.file("x.json")).code, 3);
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

}  // namespace coex

namespace coex {

TEST(Cli, RunWritesSummaryProgressAndPictures) {
    test::TempDir dir;
    const Result r = run_cli("run --env outdoor --mode collab --time-limit 20 --out " + dir.file("out"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
    for (const char* key : {"mode", "world", "seed", "t95_s", "final_progress", "sim_time_s", "collisions", "planning_ms", "path_length_m",
                            "field_iterations_mean"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["mode"], "collab");
    EXPECT_EQ(j["collisions"], 0);
    EXPECT_TRUE(j["planning_ms"]["ugv"].contains("median"));
    for (const char* f : {"progress.csv", "plans.csv", "trajectories.png", "final_map.png"})
        EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("out/") + f)));
    // plans.csv: a header and one row per planning call of either vehicle.
    const std::string plans = read_file(dir.file("out/plans.csv"));
    EXPECT_EQ(plans.rfind("time_s,vehicle,x,y,selector,outcome,target_x,target_y,duration_s,ms,failure\n", 0), 0u);
    const long rows = std::count(plans.begin(), plans.end(), '\n') - 1;
    EXPECT_EQ(rows, j["planning_ms"]["ugv"]["count"].get<long>() + j["planning_ms"]["uav"]["count"].get<long>());
    EXPECT_NE(plans.find(",ugv,"), std::string::npos);
    EXPECT_NE(plans.find(",uav,"), std::string::npos);
    write_file_atomically(dir.file("bad.yaml"), "ugv:\n  max_speed_mps: -2\n");
    const Result bad = run_cli("run --env maze --config " + dir.file("bad.yaml") + " --out " + dir.file("bad"));
    EXPECT_EQ(bad.code, 3);
    EXPECT_NE(bad.output.find("ugv.max_speed_mps"), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("bad")));
    EXPECT_EQ(run_cli("run --env maze --mode solo --out " + dir.file("x")).code, 3);
}

}  // namespace coex

namespace coex {

// `paper` on one environment and seed: every mode and planner runs, and Table 1's eta_col is
// (1 / T_team) / (1 / T_UGV + 1 / T_UAV) of the runs in results.json, printed to 3 decimals
// (at 2, 0.8975 showed as 0.90 against a criterion of at least 0.9).
TEST(Cli, PaperTableOneEtaComesFromTheRunsItRecords) {
    test::TempDir dir;
    const Result r = run_cli("paper --seeds 1 --envs outdoor --out " + dir.file("p"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto runs = nlohmann::json::parse(read_file(dir.file("p/results.json")));
    ASSERT_EQ(runs.size(), 4u);  // team, UGV, UAV with the paper's planner; team with nearest frontier
    double team = 0, ugv = 0, uav = 0;
    for (const auto& j : runs)
        if (j["planner"] == "paper") (j["mode"] == "collab" ? team : j["mode"] == "ugv" ? ugv : uav) = j["t95_s"].get<double>();
    ASSERT_GT(team * ugv * uav, 0.0);
    char expect[32];
    std::snprintf(expect, sizeof expect, "%.3f", (1 / team) / (1 / ugv + 1 / uav));
    const std::string table = read_file(dir.file("p/table1.md"));
    EXPECT_NE(table.find(std::string("| ") + expect + " ± 0.000 (1.07) |"), std::string::npos) << table;
    EXPECT_NE(table.find(std::string("- outdoor: ") + expect + "\n"), std::string::npos) << table;
    for (const char* f : {"table1.csv", "table2.md", "progress_outdoor.png", "traj_outdoor.png"})
        EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("p/") + f))) << f;
}

TEST(Cli, RunOnARosMapStartsWithRoomForTheUgv) {
    test::TempDir dir;
    const Result r = run_cli("run --map " + test::data_path("maps/ros/turtlebot3_world/map.yaml") + " --mode collab --time-limit 15 --out " +
                             dir.file("out"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
    EXPECT_EQ(j["collisions"], 0);
    EXPECT_GT(j["final_progress"].get<double>(), 0.1);
}

// A map file without a start: run chooses one with room for the UGV in the largest region it
// can drive in and says where; --ugv-start and the YAML's start: override it, and a start
// without room for the UGV's body is refused naming the option.
TEST(Cli, RunChoosesTheStartOrTakesTheGivenOne) {
    test::TempDir dir;
    const std::string map = test::data_path("maps/ros/turtlebot3_world/map.yaml");
    const Result chosen = run_cli("run --map " + map + " --time-limit 2 --out " + dir.file("a"));
    ASSERT_EQ(chosen.code, 0) << chosen.output;
    EXPECT_NE(chosen.output.find("coexplore: start -0.75,-2.05: the free cell with 0.45 m of room"), std::string::npos) << chosen.output;
    const auto a = nlohmann::json::parse(read_file(dir.file("a/summary.json")));
    EXPECT_NEAR(a["start"]["ugv"][0].get<double>(), -0.75, 1e-9);
    EXPECT_NEAR(a["start"]["ugv"][1].get<double>(), -2.05, 1e-9);
    EXPECT_EQ(a["start"]["uav"], a["start"]["ugv"]);

    const Result given = run_cli("run --map " + map + " --ugv-start -0.75,-2.05 --uav-start 0.5,0.5 --time-limit 2 --out " + dir.file("b"));
    ASSERT_EQ(given.code, 0) << given.output;
    EXPECT_EQ(given.output.find("coexplore: start"), std::string::npos) << given.output;
    const auto b = nlohmann::json::parse(read_file(dir.file("b/summary.json")));
    EXPECT_NEAR(b["start"]["uav"][0].get<double>(), 0.5, 1e-9);

    const Result wall = run_cli("run --map " + map + " --ugv-start 0,0 --time-limit 2 --out " + dir.file("c"));
    EXPECT_EQ(wall.code, 3) << wall.output;
    EXPECT_NE(wall.output.find("--ugv-start: the UGV's start"), std::string::npos) << wall.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("c")));

    std::string yaml = read_file(map);
    yaml.replace(yaml.find("image: map.pgm"), 14, "image: " + test::data_path("maps/ros/turtlebot3_world/map.pgm"));
    write_file_atomically(dir.file("s.yaml"), yaml + "start: [-0.65, -2.05]\n");
    const Result from_file = run_cli("run --map " + dir.file("s.yaml") + " --time-limit 2 --out " + dir.file("d"));
    ASSERT_EQ(from_file.code, 0) << from_file.output;
    const auto d = nlohmann::json::parse(read_file(dir.file("d/summary.json")));
    EXPECT_NEAR(d["start"]["ugv"][0].get<double>(), -0.65, 1e-9);
}

TEST(Cli, HeightAwarePredictionLetsTheUavFinishTheTurtlebotWorld) {
    // The UGV (0.45 m inflation) drives in a region of 99 cells between the pillars, so the UAV
    // explores most of the map. Predicting the camera's view with the expected surface heights
    // it finishes.
    test::TempDir dir;
    write_file_atomically(dir.file("c.yaml"), "uav:\n  height_aware_prediction: true\n");
    const Result r = run_cli("run --map " + test::data_path("maps/ros/turtlebot3_world/map.yaml") + " --config " + dir.file("c.yaml") +
                             " --out " + dir.file("out"));
    ASSERT_EQ(r.code, 0) << r.output;
    const auto j = nlohmann::json::parse(read_file(dir.file("out/summary.json")));
    EXPECT_FALSE(j["t95_s"].is_null());
    EXPECT_GT(j["final_progress"].get<double>(), 0.95);
    EXPECT_EQ(j["collisions"], 0);
}

TEST(Cli, AirspaceFreeLetsTheUavFlyOverTheUnknownRoomsOfA2dMap) {
    // MovingAI rooms at 0.2 m per character: 0.2 m doors stop the UGV, and unknown airspace is
    // no-fly unless declared free. Without the flag the UAV gets from room to room only by
    // hopping onto the (1 m) walls it has seen from above: on 2026-12-18 95 % at 270.7 s against
    // 138.5 s with it, and both finish (0.99 observed, the stop) at 426.5 s against 220.6 s
    // (before the rules of issue 18 it never got there: 0.93).
    test::TempDir dir;
    const std::string base = "run --map " + test::data_path("maps/movingai/room-64-64-8.map") + " --map-resolution 0.2 --mode collab --out ";
    const Result closed = run_cli(base + dir.file("closed"));
    const Result open = run_cli(base + dir.file("open") + " --airspace-free");
    ASSERT_EQ(closed.code, 0) << closed.output;
    ASSERT_EQ(open.code, 0) << open.output;
    const auto c = nlohmann::json::parse(read_file(dir.file("closed/summary.json")));
    const auto o = nlohmann::json::parse(read_file(dir.file("open/summary.json")));
    ASSERT_FALSE(o["t95_s"].is_null());
    EXPECT_TRUE(c["t95_s"].is_null() || c["t95_s"].get<double>() > o["t95_s"].get<double>());
    EXPECT_GT(o["final_progress"].get<double>(), 0.95);
    EXPECT_LT(o["sim_time_s"].get<double>(), c["sim_time_s"].get<double>());
    EXPECT_EQ(c["collisions"], 0);
    EXPECT_EQ(o["collisions"], 0);
}

}  // namespace coex
