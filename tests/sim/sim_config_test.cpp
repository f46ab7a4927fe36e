#include "coexplore/sim/sim_config.hpp"

#include <gtest/gtest.h>

#include <set>

#include "../test_support.hpp"
#include "coexplore/map/world_generators.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

// The generated worlds are connected at the clearance the UGV plans with; a change of the
// default radius or margin must change the generators too (else gaps close for the planner).
TEST(SimConfig, GeneratedWorldsKeepTheDefaultPlanningClearance) {
    EXPECT_DOUBLE_EQ(SimConfig{}.ugv.planning_radius_m(), kGeneratedWorldClearance);
}

TEST(SimConfig, TrueFalseKeysAreRead) {
    test::TempDir dir;
    write_file_atomically(dir.file("c.yaml"), "team:\n  ground_frontiers_to_ugv: false\n");
    EXPECT_FALSE(load_sim_config(dir.file("c.yaml")).team.ground_frontiers_to_ugv);
    EXPECT_TRUE(SimConfig{}.team.ground_frontiers_to_ugv);
    write_file_atomically(dir.file("c.yaml"), "team:\n  region_rate_targets: false\n");
    EXPECT_FALSE(load_sim_config(dir.file("c.yaml")).team.region_rate_targets);
    EXPECT_TRUE(SimConfig{}.team.region_rate_targets);
}

TEST(SimConfig, ShippedFileHoldsTheDefaults) {
    const SimConfig c = load_sim_config(std::string(COEX_TEST_DATA_DIR) + "/../../configs/paper.yaml");
    const SimConfig d;
    // Every key, through the reference: the shipped file's value is the default.
    const std::vector<ConfigKey> shipped = config_reference(c), defaults = config_reference(d);
    ASSERT_EQ(shipped.size(), defaults.size());
    for (std::size_t k = 0; k < shipped.size(); ++k) EXPECT_EQ(shipped[k].default_value, defaults[k].default_value) << shipped[k].key;
    EXPECT_EQ(c.ugv.max_speed_mps, d.ugv.max_speed_mps);
    EXPECT_EQ(c.uav.max_speed_mps, d.uav.max_speed_mps);
    EXPECT_EQ(c.sim.time_step_s, d.sim.time_step_s);
    EXPECT_EQ(c.uav.accel_weight, d.uav.accel_weight);
    EXPECT_EQ(c.outdoor.ugv_max_speed_mps, 0.5);
    EXPECT_EQ(c.ugv.allocation_fraction, d.ugv.allocation_fraction);
    EXPECT_EQ(c.uav.allocation_fraction, d.uav.allocation_fraction);
    EXPECT_EQ(c.ugv.uav_claim_radius_m, d.ugv.uav_claim_radius_m);
    EXPECT_EQ(c.team.ground_frontiers_to_ugv, d.team.ground_frontiers_to_ugv);
    EXPECT_EQ(c.team.region_rate_targets, d.team.region_rate_targets);
    EXPECT_EQ(c.team.laser_preview_m, d.team.laser_preview_m);
    EXPECT_EQ(c.team.laser_preview_unknown_m, d.team.laser_preview_unknown_m);
    EXPECT_EQ(c.team.far_from_ugv_gain, d.team.far_from_ugv_gain);
    EXPECT_EQ(c.team.far_from_ugv_distance_m, d.team.far_from_ugv_distance_m);
    EXPECT_EQ(c.ugv.field_solver, d.ugv.field_solver);
    EXPECT_EQ(c.uav.weight_frontier_a, d.uav.weight_frontier_a);
    EXPECT_EQ(c.uav.weight_frontier_b, d.uav.weight_frontier_b);
    EXPECT_EQ(c.uav.weight_unknown, d.uav.weight_unknown);
    EXPECT_EQ(c.uav.height_aware_prediction, d.uav.height_aware_prediction);
    EXPECT_EQ(c.uav.unseen_obstacle_height_m, d.uav.unseen_obstacle_height_m);
    EXPECT_NEAR(d.for_world("outdoor").uav.fov_x_deg, 53.13, 0.01);  // 2 m x 2 m footprint at 2 m
}

TEST(SimConfig, BadValuesNameTheKeyAndLine) {
    test::TempDir dir;
    auto expect_error = [&](const std::string& yaml, const std::string& needle) {
        write_file_atomically(dir.file("c.yaml"), yaml);
        try {
            (void)load_sim_config(dir.file("c.yaml"));
            ADD_FAILURE() << yaml;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    expect_error("ugv:\n  max_speed_mps: -1\n", "c.yaml:2: key 'ugv.max_speed_mps'");
    expect_error("sim:\n  time_step_s: 0\n", "key 'sim.time_step_s': must be > 0");
    expect_error("uav:\n  wings: 2\n", "c.yaml:2: unknown key 'uav.wings'");
    expect_error("robot:\n  x: 1\n", "unknown key 'robot'");
    expect_error("ugv:\n  radius_m: fast\n", "expected a number");
    expect_error("ugv:\n  allocation_fraction: 1.5\n", "key 'ugv.allocation_fraction': must be > 0");
    expect_error("team:\n  ground_frontiers_to_ugv: maybe\n", "c.yaml:2: key 'team.ground_frontiers_to_ugv': expected true or false");
    expect_error("uav:\n  height_aware_prediction: true\n  unseen_obstacle_height_m: -0.5\n", "c.yaml:3: key 'uav.unseen_obstacle_height_m'");
    expect_error("team:\n  laser_preview_m: -3\n", "c.yaml:2: key 'team.laser_preview_m': must be >= 0");
    expect_error("team:\n  laser_preview_unknown_m: many\n", "c.yaml:2: key 'team.laser_preview_unknown_m': expected a number");
    expect_error("team:\n  far_from_ugv_distance_m: 0\n", "c.yaml:2: key 'team.far_from_ugv_distance_m': must be > 0");
    expect_error("uav:\n  commit_s: 0.95\n", "c.yaml:2: key 'uav.commit_s': must be at most uav.primitive_duration_s - 0.1");
    expect_error("uav:\n  primitive_duration_s: 0.5\n", "c.yaml:2: key 'uav.commit_s'");
    SimConfig bad;
    bad.uav.max_accel_mps2 = 0;
    EXPECT_THROW(validate(bad, "test"), InputError);
}

TEST(SimConfig, ReferenceListsEveryKeyOnceWithUnitRangeAndMeaning) {
    const std::vector<ConfigKey> keys = config_reference();
    std::set<std::string> seen;
    for (const ConfigKey& k : keys) {
        EXPECT_TRUE(seen.insert(k.key).second) << k.key;
        EXPECT_FALSE(k.doc.empty()) << k.key;
        EXPECT_FALSE(k.range.empty()) << k.key;
        EXPECT_FALSE(k.default_value.empty()) << k.key;
    }
    // A few keys as the table gives them.
    auto find = [&](const std::string& key) {
        for (const ConfigKey& k : keys)
            if (k.key == key) return k;
        ADD_FAILURE() << key;
        return ConfigKey{};
    };
    EXPECT_EQ(find("ugv.max_accel_mps2").unit, "m/s^2");
    EXPECT_EQ(find("ugv.max_speed_mps").unit, "m/s");
    EXPECT_EQ(find("uav.fov_x_deg").unit, "deg");
    EXPECT_EQ(find("sim.sensor_rate_hz").unit, "Hz");
    EXPECT_EQ(find("sim.time_step_s").range, "> 0 and <= 10");
    EXPECT_EQ(find("uav.weight_unknown").default_value, "0.15");
    EXPECT_EQ(find("ugv.field_solver").range, "auto, direct, multigrid, sor");
    EXPECT_EQ(find("team.region_rate_targets").default_value, "true");
    // Every key the loader reads is in it: a YAML with each key at its default loads back equal.
    std::string yaml, section;
    for (const ConfigKey& k : keys) {
        const std::string s = k.key.substr(0, k.key.find('.')), name = k.key.substr(k.key.find('.') + 1);
        if (s != section) yaml += s + ":\n";
        section = s;
        yaml += "  " + name + ": " + k.default_value + "\n";
    }
    test::TempDir dir;
    write_file_atomically(dir.file("all.yaml"), yaml);
    const std::vector<ConfigKey> back = config_reference(load_sim_config(dir.file("all.yaml")));
    for (std::size_t k = 0; k < keys.size(); ++k) EXPECT_EQ(back[k].default_value, keys[k].default_value) << keys[k].key;
}

TEST(SimConfig, ReadmeHoldsTheReferenceTable) {
    const std::string readme = read_file(std::string(COEX_TEST_DATA_DIR) + "/../../README.md");
    EXPECT_NE(readme.find(config_reference_markdown()), std::string::npos)
        << "README's configuration reference differs from `coexplore params`; paste its output";
}

}  // namespace coex
