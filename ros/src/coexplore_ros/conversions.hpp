#pragma once
// Conversions between coexplore's types and ROS 1 messages; no node, no master. The ROS nodes
// (ros/nodes) and `coexplore run --bag` use them. Conventions (README, "Run it on ROS"):
// - frames: the map frame is `map`; vehicle `name` has `name/base_link`. z is 0 for a UGV and
//   its flight altitude for a UAV.
// - time: the simulator's frame at step n is at n * dt seconds (run_exploration's clock); it
//   travels as a ros::Time and is read back as the nearest step (step_of).
// - the belief: a nav_msgs/OccupancyGrid (-1 unknown, 0 free, 100 occupied; row-major from the
//   lower-left cell, as the grid) plus a sensor_msgs/Image `32FC1` of the same size and row
//   order: the observed obstacle height [m], -1 where none was seen, -2 for cells outside the
//   explorable area (those are -1 in the OccupancyGrid).
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/belief_map.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sim/moving_vehicle.hpp"
#include "coexplore/team/coordinator.hpp"
#include "coexplore/traj/piecewise_polynomial.hpp"

namespace coex::ros1 {

inline const std::string kMapFrame = "map";
std::string base_frame(const std::string& vehicle);  ///< "ugv/base_link"

ros::Time to_ros_time(double t_s);
/// The nearest simulator step of a stamp.
int step_of(const ros::Time& t, double dt);

// --- the belief --------------------------------------------------------------------------
nav_msgs::OccupancyGrid to_occupancy_grid(const BeliefMap& b, const ros::Time& stamp);
sensor_msgs::Image to_height_image(const BeliefMap& b, const ros::Time& stamp);
/// The belief of the two messages; nullopt with `why` when they are not in the map frame,
/// disagree on their size or stamp, or hold values out of range.
std::optional<BeliefMap> belief_from_messages(const nav_msgs::OccupancyGrid& grid, const sensor_msgs::Image& heights, std::string& why);
/// The geometry an OccupancyGrid describes (its origin's orientation must be the identity).
std::optional<GridGeometry> geometry_of(const nav_msgs::OccupancyGrid& grid, std::string& why);

/// Takes the ground vehicles' 2D map from an external SLAM node (gmapping, cartographer: an
/// OccupancyGrid of any resolution and origin, in the map frame) into the belief: each cell
/// takes the SLAM cell under its centre when that one is known (>= occupied_threshold:
/// occupied, <= free_threshold: free, as map_server's thresholds in percent), except cells the
/// UAV observed first (it sees obstacle tops a 2D map cannot) and cells outside the explorable
/// area. Returns the cells that changed; nullopt with `why` when the grid is unusable.
std::optional<std::vector<int>> merge_slam_map(BeliefMap& belief, const nav_msgs::OccupancyGrid& slam, int free_threshold, int occupied_threshold,
                                               std::string& why);

// --- sensors ------------------------------------------------------------------------------
/// The scan of a UGV: ray k at angle_min + k * angle_increment from +x of the map frame (the
/// base frame is not rotated: the vehicles are points with no heading), ranges as LaserRanges
/// define them, intensities 1 for a return and 0 for none.
sensor_msgs::LaserScan to_laser_scan(const LaserRanges& r, const LaserParams& p, const std::string& vehicle, const ros::Time& stamp);
/// The ranges of a scan with `rays` rays; nullopt with `why` otherwise.
std::optional<LaserRanges> ranges_from_scan(const sensor_msgs::LaserScan& scan, int rays, std::string& why);
/// A UAV's camera frame as points in the map frame: x, y the centre of each cell seen, z its
/// surface (the obstacle's height, 0 for the ground), intensity 1 for an obstacle top.
sensor_msgs::PointCloud2 to_point_cloud(const Observation& obs, const GridGeometry& g, const ros::Time& stamp);
/// The cells of such a cloud; nullopt with `why` when it is not in the map frame, lacks a field
/// or has a point off the grid or not finite.
std::optional<Observation> observation_from_cloud(const sensor_msgs::PointCloud2& cloud, const GridGeometry& g, std::string& why);

// --- vehicles --------------------------------------------------------------------------------
nav_msgs::Odometry to_odometry(const std::string& vehicle, Vec2 p, Vec2 v, double z, const ros::Time& stamp);
geometry_msgs::TransformStamped to_transform(const std::string& vehicle, Vec2 p, double z, const ros::Time& stamp);
/// Position and velocity of an odometry message; nullopt with `why` when not in the map frame or
/// not finite.
struct PlanarState {
    Vec2 p, v;
};
std::optional<PlanarState> state_from_odometry(const nav_msgs::Odometry& odom, std::string& why);

// --- trajectories ----------------------------------------------------------------------------
/// The samples of a trajectory at the simulator's steps (sample_at_steps): point k at
/// time_from_start k * dt with position, velocity and acceleration, then one last point at rest
/// at its end (time_from_start = its duration). The stamp is the start step's time.
trajectory_msgs::MultiDOFJointTrajectory to_trajectory_msg(const SampledTrajectory& s, double duration_s, double z, const std::string& vehicle);
/// An emergency stop: one point, at rest where the vehicle is.
trajectory_msgs::MultiDOFJointTrajectory stop_msg(Vec2 p, double z, int step, double dt, const std::string& vehicle);
/// What a trajectory message asks: follow samples, or stop (one point).
struct TrajectoryCommand {
    bool stop = false;
    SampledTrajectory samples;
};
std::optional<TrajectoryCommand> command_from_msg(const trajectory_msgs::MultiDOFJointTrajectory& msg, double dt, std::string& why);
nav_msgs::Path to_path(const trajectory_msgs::MultiDOFJointTrajectory& msg);

// --- display -----------------------------------------------------------------------------------
/// What a plan looked at (PlanDetail) in the map frame at height z: "path" (a line strip: the
/// UGV's descent path or the UAV's route), "corridor" (box outlines), "primitives" (the UAV's
/// tree, one segment per primitive), "target" (a sphere at the plan's target).
visualization_msgs::MarkerArray plan_markers(const PlanDetail& d, Vec2 target, double z, const std::string& vehicle, const ros::Time& stamp);
/// The UGV's harmonic field of its last plan as an OccupancyGrid: 100 at the largest potential
/// (next to the frontiers) down to 0 at the smallest positive one, on a log scale (the field
/// spans many orders of magnitude); -1 where it is zero (obstacles, the UGV, unreachable).
nav_msgs::OccupancyGrid field_grid(const UgvPlanner& planner, const GridGeometry& g, const ros::Time& stamp);
/// Frontier A (green) and B (orange) cells as two cube lists.
visualization_msgs::MarkerArray frontier_markers(const FrontierMap& f, const GridGeometry& g, const ros::Time& stamp);

}  // namespace coex::ros1
