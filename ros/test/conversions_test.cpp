#include "coexplore_ros/conversions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/sensing/depth_camera.hpp"

namespace coex::ros1 {

namespace {
bool same(const Observation& a, const Observation& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].index != b[k].index || a[k].state != b[k].state || a[k].height_m != b[k].height_m) return false;
    return true;
}

PiecewisePolynomial curve() {
    Eigen::VectorXd x(3), y(3);
    x << 1.0, 0.4, 0.05;
    y << 2.0, -0.2, 0.03;
    return PiecewisePolynomial({PolynomialPiece{1.37, x, y}});
}
}  // namespace

TEST(Conversions, BeliefRoundTripsThroughTheGridAndTheHeightImage) {
    BeliefMap b(GridGeometry{7, 5, 0.2, -1.5, 3.25});
    b.set(0, CellState::Free);
    b.set(3, CellState::Occupied, 1.75f);
    b.set(4, CellState::Occupied);
    b.set(9, CellState::Outside);
    const ros::Time stamp = to_ros_time(12.3);
    const nav_msgs::OccupancyGrid grid = to_occupancy_grid(b, stamp);
    const sensor_msgs::Image heights = to_height_image(b, stamp);
    EXPECT_EQ(grid.header.frame_id, "map");
    EXPECT_EQ(grid.header.stamp, stamp);
    EXPECT_EQ(grid.data[3], 100);
    EXPECT_EQ(grid.data[9], -1);
    std::string why;
    const std::optional<BeliefMap> back = belief_from_messages(grid, heights, why);
    ASSERT_TRUE(back) << why;
    EXPECT_EQ(back->geometry(), b.geometry());
    for (int i = 0; i < b.geometry().size(); ++i) {
        EXPECT_EQ(back->state(i), b.state(i)) << i;
        EXPECT_EQ(back->height_m(i), b.height_m(i)) << i;
    }
}

TEST(Conversions, BeliefMessagesThatDisagreeAreRejectedWithAReason) {
    BeliefMap b(GridGeometry{4, 4, 0.1, 0, 0});
    nav_msgs::OccupancyGrid grid = to_occupancy_grid(b, to_ros_time(1.0));
    sensor_msgs::Image heights = to_height_image(b, to_ros_time(1.0));
    std::string why;
    heights.width = 5;
    EXPECT_FALSE(belief_from_messages(grid, heights, why));
    EXPECT_NE(why.find("does not match"), std::string::npos);
    heights = to_height_image(b, to_ros_time(1.0));
    grid.header.frame_id = "odom";
    EXPECT_FALSE(belief_from_messages(grid, heights, why));
    EXPECT_NE(why.find("odom"), std::string::npos);
    grid = to_occupancy_grid(b, to_ros_time(1.0));
    grid.data[2] = 50;  // neither free, occupied nor unknown
    EXPECT_FALSE(belief_from_messages(grid, heights, why));
    grid = to_occupancy_grid(b, to_ros_time(1.0));
    grid.data.pop_back();
    EXPECT_FALSE(belief_from_messages(grid, heights, why));
    grid = to_occupancy_grid(b, to_ros_time(1.0));
    heights = to_height_image(b, to_ros_time(1.1));
    EXPECT_FALSE(belief_from_messages(grid, heights, why));
}

TEST(Conversions, AnExternalSlamMapFillsTheGroundCellsButNotWhatTheUavSaw) {
    // The belief at 0.1 m, a SLAM map at 0.05 m over the same area: free left half, a wall
    // column, unknown right part. The UAV saw one cell of the left half as an obstacle top.
    BeliefMap b(GridGeometry{10, 4, 0.1, 0, 0});
    b.integrate({{b.geometry().index(1, 1), CellState::Occupied, 0.8f}}, Observer::Uav);
    b.set(b.geometry().index(0, 3), CellState::Outside);
    BeliefMap slam_belief(GridGeometry{20, 8, 0.05, 0, 0});
    nav_msgs::OccupancyGrid slam = to_occupancy_grid(slam_belief, to_ros_time(1.0));
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 20; ++x) slam.data[static_cast<std::size_t>(y * 20 + x)] = x < 10 ? 0 : (x < 12 ? 100 : -1);
    std::string why;
    const std::optional<std::vector<int>> changed = merge_slam_map(b, slam, 25, 65, why);
    ASSERT_TRUE(changed) << why;
    const GridGeometry& g = b.geometry();
    EXPECT_EQ(b.state(g.index(0, 0)), CellState::Free);
    EXPECT_EQ(b.state(g.index(5, 2)), CellState::Occupied);  // the wall, x 0.5 to 0.6 m
    EXPECT_EQ(b.state(g.index(7, 2)), CellState::Unknown);   // unknown in the SLAM map
    EXPECT_EQ(b.state(g.index(1, 1)), CellState::Occupied);  // the UAV's obstacle top stays
    EXPECT_EQ(b.height_m(g.index(1, 1)), 0.8f);
    EXPECT_EQ(b.state(g.index(0, 3)), CellState::Outside);
    EXPECT_EQ(changed->size(), static_cast<std::size_t>(4 * 6 - 2));  // 4 rows of x 0..5, minus the UAV's and the outside cell
    slam.header.frame_id = "odom";
    EXPECT_FALSE(merge_slam_map(b, slam, 25, 65, why));
}

TEST(Conversions, ALaserScanMessageCarriesTheScanCellForCell) {
    const World w = generate_world("maze", 3);
    LaserScanner sim, mapper;
    for (const Vec2 p : {w.start(), Vec2{3.37, 2.91}, Vec2{10.02, 9.97}}) {
        if (!w.is_free(w.geometry().index(w.geometry().cell_at(p)))) continue;
        const sensor_msgs::LaserScan scan = to_laser_scan(sim.ranges(w, p), sim.params(), "ugv", to_ros_time(4.0));
        EXPECT_EQ(scan.header.frame_id, "ugv/base_link");
        std::string why;
        const std::optional<LaserRanges> r = ranges_from_scan(scan, mapper.rays(), why);
        ASSERT_TRUE(r) << why;
        EXPECT_TRUE(same(mapper.observe_ranges(w.geometry(), p, *r), sim.scan(w, p)));
    }
    sensor_msgs::LaserScan short_scan = to_laser_scan(sim.ranges(w, w.start()), sim.params(), "ugv", to_ros_time(0.0));
    short_scan.ranges.pop_back();
    std::string why;
    EXPECT_FALSE(ranges_from_scan(short_scan, mapper.rays(), why));
}

TEST(Conversions, APointCloudCarriesTheCameraFrameCellForCell) {
    const World w = generate_world("outdoor", 2);
    const DepthCamera camera(CameraParams{2.0, 60, 60});
    const Observation obs = camera.capture(w, {6.3, 7.1});
    ASSERT_GT(obs.size(), 100u);
    const sensor_msgs::PointCloud2 cloud = to_point_cloud(obs, w.geometry(), to_ros_time(2.5));
    EXPECT_EQ(cloud.width * cloud.height, obs.size());
    std::string why;
    const std::optional<Observation> back = observation_from_cloud(cloud, w.geometry(), why);
    ASSERT_TRUE(back) << why;
    EXPECT_TRUE(same(*back, obs));
    sensor_msgs::PointCloud2 bad = cloud;
    bad.header.frame_id = "uav/base_link";
    EXPECT_FALSE(observation_from_cloud(bad, w.geometry(), why));
    bad = cloud;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&bad.data[0], &nan, 4);
    EXPECT_FALSE(observation_from_cloud(bad, w.geometry(), why));
}

TEST(Conversions, ATrajectoryMessageHoldsTheSamplesAtTheStepsAndItsEnd) {
    const double dt = 0.05;
    const PiecewisePolynomial t = curve();
    const SampledTrajectory s = sample_at_steps(t, 240, dt);
    const trajectory_msgs::MultiDOFJointTrajectory m = to_trajectory_msg(s, t.duration(), 2.0, "uav");
    EXPECT_EQ(step_of(m.header.stamp, dt), 240);
    EXPECT_EQ(m.header.frame_id, "map");
    ASSERT_EQ(m.points.size(), s.p.size() + 1);
    EXPECT_NEAR(m.points[3].time_from_start.toSec(), 0.15, 1e-9);
    EXPECT_NEAR(m.points.back().time_from_start.toSec(), 1.37, 1e-9);
    EXPECT_EQ(m.points.back().transforms[0].translation.z, 2.0);
    std::string why;
    const std::optional<TrajectoryCommand> c = command_from_msg(m, dt, why);
    ASSERT_TRUE(c) << why;
    EXPECT_FALSE(c->stop);
    EXPECT_EQ(c->samples.start_step, 240);
    EXPECT_EQ(c->samples.p, s.p);
    EXPECT_EQ(c->samples.v, s.v);
    EXPECT_EQ(c->samples.a, s.a);
    EXPECT_EQ(c->samples.end, s.end);
    EXPECT_EQ(to_path(m).poses.size(), m.points.size());

    const std::optional<TrajectoryCommand> stop = command_from_msg(stop_msg({1, 2}, 0.0, 7, dt, "ugv"), dt, why);
    ASSERT_TRUE(stop);
    EXPECT_TRUE(stop->stop);

    trajectory_msgs::MultiDOFJointTrajectory bad = m;
    bad.points[2].transforms[0].translation.x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(command_from_msg(bad, dt, why));
    bad = m;
    bad.points[2].time_from_start = ros::Duration(0.3);
    EXPECT_FALSE(command_from_msg(bad, dt, why));
    bad = m;
    bad.header.frame_id = "world";
    EXPECT_FALSE(command_from_msg(bad, dt, why));
}

TEST(Conversions, OdometryInTheMapFrameGivesTheStateAndElseAReason) {
    const nav_msgs::Odometry o = to_odometry("ugv2", {1.5, -2.25}, {0.3, 0.1}, 0.0, to_ros_time(3.0));
    EXPECT_EQ(o.child_frame_id, "ugv2/base_link");
    std::string why;
    const std::optional<PlanarState> s = state_from_odometry(o, why);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->p, (Vec2{1.5, -2.25}));
    EXPECT_EQ(s->v, (Vec2{0.3, 0.1}));
    nav_msgs::Odometry bad = o;
    bad.pose.pose.position.y = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(state_from_odometry(bad, why));
    bad = o;
    bad.header.frame_id = "odom";
    EXPECT_FALSE(state_from_odometry(bad, why));
    EXPECT_NE(why.find("odom"), std::string::npos);
}

TEST(Conversions, PlanMarkersDrawThePathTheCorridorAndThePrimitives) {
    PlanDetail d;
    d.path = {{0, 0}, {1, 0}, {1, 1}};
    d.corridor = {Box{0, 0, 1, 1}, Box{0.5, 0.5, 2, 2}};
    d.primitives = {{{0, 0}, {0.5, 0.2}}};
    const visualization_msgs::MarkerArray m = plan_markers(d, {1, 1}, 2.0, "uav", to_ros_time(1.0));
    ASSERT_EQ(m.markers.size(), 4u);
    EXPECT_EQ(m.markers[0].points.size(), 3u);   // the path
    EXPECT_EQ(m.markers[1].points.size(), 16u);  // two boxes, four edges each
    EXPECT_EQ(m.markers[2].points.size(), 2u);   // one primitive
    EXPECT_EQ(m.markers[3].pose.position.z, 2.0);
    for (const auto& k : m.markers) EXPECT_EQ(k.header.frame_id, "map");
}

TEST(Conversions, TheFieldGridRunsFromTheFrontierDownToZeroAtTheUgv) {
    // A 3 m x 1 m strip, known free but for its last column: the field falls from the frontier
    // (100) towards the UGV (-1, its boundary value is 0).
    const GridGeometry g{30, 10, 0.1, 0, 0};
    BeliefMap b(g);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 29; ++x) b.set(g.index(x, y), y == 0 || y == 9 ? CellState::Occupied : CellState::Free);
    FrontierMap f;
    f.recompute(b);
    UgvPlanner planner(UgvPlannerParams{0.15, {}, UpdateOrder::Spreading, FieldSolver::Direct, {}});
    const UgvPlan plan = planner.plan(b, f, {0.55, 0.55});
    ASSERT_TRUE(plan.reached_frontier);
    const nav_msgs::OccupancyGrid m = field_grid(planner, g, to_ros_time(0.0));
    EXPECT_EQ(m.data[static_cast<std::size_t>(g.index(5, 5))], -1);     // the UGV
    EXPECT_EQ(m.data[static_cast<std::size_t>(g.index(10, 0))], -1);    // a wall
    EXPECT_EQ(*std::max_element(m.data.begin(), m.data.end()), 100);
    const int middle = m.data[static_cast<std::size_t>(g.index(15, 5))];
    EXPECT_GT(middle, 0);
    EXPECT_LT(middle, 100);
    EXPECT_LT(m.data[static_cast<std::size_t>(g.index(8, 5))], middle);  // smaller nearer the UGV
}

}  // namespace coex::ros1
