// `coexplore run --bag`: the bag holds the expected topics with the expected message counts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

namespace {

int run(const std::string& args) { return std::system((std::string(COEX_CLI_PATH) + " " + args + " > /dev/null 2>&1").c_str()); }

// Followed plans of a vehicle in plans.csv.
int followed(const std::string& csv, const std::string& vehicle) {
    std::ifstream in(csv);
    std::string line;
    int n = 0;
    while (std::getline(in, line))
        if (line.find("," + vehicle + ",") != std::string::npos && line.find(",followed,") != std::string::npos) ++n;
    return n;
}

}  // namespace

TEST(RunBag, HoldsTheBeliefTfOdometryAndEveryTrajectory) {
    const std::string dir = std::filesystem::temp_directory_path() / "coexplore_run_bag_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    ASSERT_EQ(run("run --env maze --seed 2 --time-limit 10 --out " + dir + " --bag " + dir + "/run.bag"), 0);
    ASSERT_TRUE(std::filesystem::exists(dir + "/run.bag"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/run.bag.part"));
    rosbag::Bag bag(dir + "/run.bag", rosbag::bagmode::Read);
    rosbag::View view(bag);
    std::map<std::string, int> count;
    for (const rosbag::MessageInstance& m : view) ++count[m.getTopic()];
    // Frames at 0, 0.1, ..., 10 s.
    EXPECT_EQ(count["/clock"], 101);
    EXPECT_EQ(count["/tf"], 101);
    EXPECT_EQ(count["/ugv/odom"], 101);
    EXPECT_EQ(count["/uav/odom"], 101);
    EXPECT_GT(count["/map"], 10);
    EXPECT_EQ(count["/map"], count["/map_heights"]);
    EXPECT_EQ(count["/map"], count["/coexplore/frontiers"]);
    EXPECT_EQ(count["/ugv/trajectory"], followed(dir + "/plans.csv", "ugv"));
    EXPECT_EQ(count["/uav/trajectory"], followed(dir + "/plans.csv", "uav"));
    EXPECT_GT(count["/uav/trajectory"], 0);
    EXPECT_EQ(count["/ugv/path"], count["/ugv/trajectory"]);
    // The odometry is that of the run: the UGV starts at the world's start, in the map frame.
    rosbag::View odom(bag, rosbag::TopicQuery("/ugv/odom"));
    const nav_msgs::Odometry::ConstPtr first = odom.begin()->instantiate<nav_msgs::Odometry>();
    ASSERT_TRUE(first);
    EXPECT_EQ(first->header.frame_id, "map");
    EXPECT_EQ(first->child_frame_id, "ugv/base_link");
}

TEST(RunBag, AFolderThatDoesNotExistIsRefusedBeforeTheRun) {
    EXPECT_EQ(run("run --env maze --time-limit 1 --out /tmp/coexplore_run_bag_x --bag /nonexistent/dir/run.bag") >> 8, 3);
}
