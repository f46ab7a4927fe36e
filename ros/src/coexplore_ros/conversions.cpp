#include "coexplore_ros/conversions.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <limits>

#include <sensor_msgs/point_cloud2_iterator.h>

namespace coex::ros1 {

namespace {
constexpr float kNoHeight = -1.0f, kOutsideHeight = -2.0f;

bool finite(double v) { return std::isfinite(v); }
}  // namespace

std::string base_frame(const std::string& vehicle) { return vehicle + "/base_link"; }

ros::Time to_ros_time(double t_s) { return ros::Time(t_s); }

int step_of(const ros::Time& t, double dt) { return static_cast<int>(std::lround(t.toSec() / dt)); }

// --- the belief --------------------------------------------------------------------------

nav_msgs::OccupancyGrid to_occupancy_grid(const BeliefMap& b, const ros::Time& stamp) {
    const GridGeometry& g = b.geometry();
    nav_msgs::OccupancyGrid m;
    m.header.stamp = stamp;
    m.header.frame_id = kMapFrame;
    m.info.map_load_time = stamp;
    m.info.resolution = static_cast<float>(g.resolution_m);
    m.info.width = static_cast<std::uint32_t>(g.width);
    m.info.height = static_cast<std::uint32_t>(g.height);
    m.info.origin.position.x = g.origin_x_m;
    m.info.origin.position.y = g.origin_y_m;
    m.info.origin.orientation.w = 1.0;
    m.data.resize(static_cast<std::size_t>(g.size()));
    for (int i = 0; i < g.size(); ++i) {
        const CellState s = b.state(i);
        m.data[static_cast<std::size_t>(i)] = s == CellState::Free ? 0 : (s == CellState::Occupied ? 100 : -1);
    }
    return m;
}

sensor_msgs::Image to_height_image(const BeliefMap& b, const ros::Time& stamp) {
    const GridGeometry& g = b.geometry();
    sensor_msgs::Image m;
    m.header.stamp = stamp;
    m.header.frame_id = kMapFrame;
    m.width = static_cast<std::uint32_t>(g.width);
    m.height = static_cast<std::uint32_t>(g.height);
    m.encoding = "32FC1";
    m.is_bigendian = 0;
    m.step = m.width * 4;
    m.data.resize(static_cast<std::size_t>(g.size()) * 4);
    for (int i = 0; i < g.size(); ++i) {
        const float h = b.state(i) == CellState::Outside ? kOutsideHeight : (b.height_m(i) < 0 ? kNoHeight : b.height_m(i));
        std::memcpy(&m.data[static_cast<std::size_t>(i) * 4], &h, 4);
    }
    return m;
}

std::optional<GridGeometry> geometry_of(const nav_msgs::OccupancyGrid& grid, std::string& why) {
    const auto& o = grid.info.origin;
    if (grid.header.frame_id != kMapFrame) {
        why = "frame '" + grid.header.frame_id + "', expected '" + kMapFrame + "'";
        return std::nullopt;
    }
    if (!(grid.info.resolution > 0) || !finite(o.position.x) || !finite(o.position.y) || o.orientation.x != 0 || o.orientation.y != 0 ||
        o.orientation.z != 0 || std::abs(o.orientation.w) != 1) {
        why = "resolution not positive, or an origin that is not finite or rotated";
        return std::nullopt;
    }
    if (grid.info.width == 0 || grid.info.height == 0 || !grid_size_ok(grid.info.width, grid.info.height) ||
        grid.data.size() != static_cast<std::size_t>(grid.info.width) * grid.info.height) {
        why = "size " + std::to_string(grid.info.width) + " x " + std::to_string(grid.info.height) + " with " + std::to_string(grid.data.size()) + " cells";
        return std::nullopt;
    }
    // The resolution travels as a float: read back the decimal it was written from (up to 7
    // significant digits), so that 0.1 m is 0.1 again and the grid is the sender's.
    char text[32];
    std::snprintf(text, sizeof text, "%.7g", static_cast<double>(grid.info.resolution));
    return GridGeometry{static_cast<int>(grid.info.width), static_cast<int>(grid.info.height), std::strtod(text, nullptr), o.position.x, o.position.y};
}

std::optional<BeliefMap> belief_from_messages(const nav_msgs::OccupancyGrid& grid, const sensor_msgs::Image& heights, std::string& why) {
    const std::optional<GridGeometry> g = geometry_of(grid, why);
    if (!g) return std::nullopt;
    if (heights.header.frame_id != kMapFrame || heights.encoding != "32FC1" || heights.is_bigendian || heights.width != grid.info.width ||
        heights.height != grid.info.height || heights.step != heights.width * 4 || heights.data.size() != static_cast<std::size_t>(g->size()) * 4) {
        why = "the height image (" + heights.encoding + ", " + std::to_string(heights.width) + " x " + std::to_string(heights.height) +
              ") does not match the map";
        return std::nullopt;
    }
    if (heights.header.stamp != grid.header.stamp) {
        why = "the height image and the map have different stamps";
        return std::nullopt;
    }
    BeliefMap b(*g);
    for (int i = 0; i < g->size(); ++i) {
        float h;
        std::memcpy(&h, &heights.data[static_cast<std::size_t>(i) * 4], 4);
        const std::int8_t v = grid.data[static_cast<std::size_t>(i)];
        if (!std::isfinite(h) || (h < 0 && h != kNoHeight && h != kOutsideHeight) || (v != -1 && v != 0 && v != 100)) {
            why = "cell " + std::to_string(i) + ": occupancy " + std::to_string(v) + ", height " + std::to_string(h);
            return std::nullopt;
        }
        const CellState s = h == kOutsideHeight ? CellState::Outside : (v == 0 ? CellState::Free : (v == 100 ? CellState::Occupied : CellState::Unknown));
        b.set(i, s, h >= 0 ? h : -1.0f);
    }
    return b;
}

std::optional<std::vector<int>> merge_slam_map(BeliefMap& belief, const nav_msgs::OccupancyGrid& slam, int free_threshold, int occupied_threshold,
                                               std::string& why) {
    const std::optional<GridGeometry> sg = geometry_of(slam, why);
    if (!sg) return std::nullopt;
    const GridGeometry& g = belief.geometry();
    std::vector<int> changed;
    for (int i = 0; i < g.size(); ++i) {
        const CellState s = belief.state(i);
        if (s == CellState::Outside || belief.first_observer(i) == Observer::Uav) continue;
        const Cell c = sg->cell_at(g.center(i));
        if (!sg->contains(c)) continue;
        const int v = slam.data[static_cast<std::size_t>(sg->index(c))];
        const CellState want = v < 0 ? s : (v >= occupied_threshold ? CellState::Occupied : (v <= free_threshold ? CellState::Free : s));
        if (want != s && belief.set(i, want, belief.height_m(i))) changed.push_back(i);
    }
    return changed;
}

// --- sensors ------------------------------------------------------------------------------

sensor_msgs::LaserScan to_laser_scan(const LaserRanges& r, const LaserParams& p, const std::string& vehicle, const ros::Time& stamp) {
    sensor_msgs::LaserScan m;
    m.header.stamp = stamp;
    m.header.frame_id = base_frame(vehicle);
    const int rays = static_cast<int>(r.range_m.size());
    m.angle_min = 0.0f;
    m.angle_increment = static_cast<float>(2.0 * M_PI / rays);
    m.angle_max = static_cast<float>(2.0 * M_PI * (rays - 1) / rays);
    m.range_min = 0.0f;
    m.range_max = static_cast<float>(p.range_m);
    m.ranges = r.range_m;
    m.intensities.resize(r.obstacle.size());
    for (std::size_t k = 0; k < r.obstacle.size(); ++k) m.intensities[k] = r.obstacle[k] ? 1.0f : 0.0f;
    return m;
}

std::optional<LaserRanges> ranges_from_scan(const sensor_msgs::LaserScan& scan, int rays, std::string& why) {
    if (static_cast<int>(scan.ranges.size()) != rays || scan.intensities.size() != scan.ranges.size()) {
        why = std::to_string(scan.ranges.size()) + " ranges and " + std::to_string(scan.intensities.size()) + " intensities, expected " +
              std::to_string(rays) + " of each";
        return std::nullopt;
    }
    if (scan.angle_min != 0.0f || std::abs(static_cast<double>(scan.angle_increment) * rays - 2.0 * M_PI) > 1e-4) {
        why = "not a full turn from angle 0";
        return std::nullopt;
    }
    LaserRanges r;
    r.range_m = scan.ranges;
    r.obstacle.resize(scan.intensities.size());
    for (std::size_t k = 0; k < scan.intensities.size(); ++k) {
        if (scan.ranges[k] < 0) {
            why = "a negative range";
            return std::nullopt;
        }
        r.obstacle[k] = scan.intensities[k] > 0.5f ? 1 : 0;
    }
    return r;
}

sensor_msgs::PointCloud2 to_point_cloud(const Observation& obs, const GridGeometry& g, const ros::Time& stamp) {
    sensor_msgs::PointCloud2 m;
    m.header.stamp = stamp;
    m.header.frame_id = kMapFrame;
    sensor_msgs::PointCloud2Modifier mod(m);
    mod.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z", 1,
                             sensor_msgs::PointField::FLOAT32, "intensity", 1, sensor_msgs::PointField::FLOAT32);
    mod.resize(obs.size());
    sensor_msgs::PointCloud2Iterator<float> x(m, "x"), y(m, "y"), z(m, "z"), in(m, "intensity");
    for (const CellObservation& o : obs) {
        const Vec2 c = g.center(o.index);
        *x = static_cast<float>(c.x);
        *y = static_cast<float>(c.y);
        *z = o.state == CellState::Occupied ? o.height_m : 0.0f;
        *in = o.state == CellState::Occupied ? 1.0f : 0.0f;
        ++x, ++y, ++z, ++in;
    }
    return m;
}

std::optional<Observation> observation_from_cloud(const sensor_msgs::PointCloud2& cloud, const GridGeometry& g, std::string& why) {
    if (cloud.header.frame_id != kMapFrame) {
        why = "frame '" + cloud.header.frame_id + "', expected '" + kMapFrame + "'";
        return std::nullopt;
    }
    int found = 0;
    for (const auto& f : cloud.fields)
        if ((f.name == "x" || f.name == "y" || f.name == "z" || f.name == "intensity") && f.datatype == sensor_msgs::PointField::FLOAT32) ++found;
    if (found != 4 || cloud.point_step < 16 || cloud.data.size() != static_cast<std::size_t>(cloud.point_step) * cloud.width * cloud.height) {
        why = "expected float32 fields x, y, z and intensity, and data of width x height points";
        return std::nullopt;
    }
    Observation out;
    sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), in(cloud, "intensity");
    for (; x != x.end(); ++x, ++y, ++z, ++in) {
        const Cell c = g.cell_at({*x, *y});
        if (!std::isfinite(*x) || !std::isfinite(*y) || !std::isfinite(*z) || !g.contains(c)) {
            why = "a point off the map or not finite";
            return std::nullopt;
        }
        const bool obstacle = *in > 0.5f;
        out.push_back({g.index(c), obstacle ? CellState::Occupied : CellState::Free, *z});
    }
    return out;
}

// --- vehicles --------------------------------------------------------------------------------

nav_msgs::Odometry to_odometry(const std::string& vehicle, Vec2 p, Vec2 v, double z, const ros::Time& stamp) {
    nav_msgs::Odometry m;
    m.header.stamp = stamp;
    m.header.frame_id = kMapFrame;
    m.child_frame_id = base_frame(vehicle);
    m.pose.pose.position.x = p.x;
    m.pose.pose.position.y = p.y;
    m.pose.pose.position.z = z;
    m.pose.pose.orientation.w = 1.0;
    m.twist.twist.linear.x = v.x;  // the base frame is not rotated against the map frame
    m.twist.twist.linear.y = v.y;
    return m;
}

geometry_msgs::TransformStamped to_transform(const std::string& vehicle, Vec2 p, double z, const ros::Time& stamp) {
    geometry_msgs::TransformStamped m;
    m.header.stamp = stamp;
    m.header.frame_id = kMapFrame;
    m.child_frame_id = base_frame(vehicle);
    m.transform.translation.x = p.x;
    m.transform.translation.y = p.y;
    m.transform.translation.z = z;
    m.transform.rotation.w = 1.0;
    return m;
}

std::optional<PlanarState> state_from_odometry(const nav_msgs::Odometry& odom, std::string& why) {
    if (odom.header.frame_id != kMapFrame) {
        why = "frame '" + odom.header.frame_id + "', expected '" + kMapFrame + "'";
        return std::nullopt;
    }
    const auto& p = odom.pose.pose.position;
    const auto& v = odom.twist.twist.linear;
    if (!finite(p.x) || !finite(p.y) || !finite(v.x) || !finite(v.y)) {
        why = "a position or velocity that is not finite";
        return std::nullopt;
    }
    return PlanarState{{p.x, p.y}, {v.x, v.y}};
}

// --- trajectories ----------------------------------------------------------------------------

namespace {
trajectory_msgs::MultiDOFJointTrajectoryPoint point(Vec2 p, Vec2 v, Vec2 a, double z, double t) {
    trajectory_msgs::MultiDOFJointTrajectoryPoint q;
    q.transforms.resize(1);
    q.velocities.resize(1);
    q.accelerations.resize(1);
    q.transforms[0].translation.x = p.x;
    q.transforms[0].translation.y = p.y;
    q.transforms[0].translation.z = z;
    q.transforms[0].rotation.w = 1.0;
    q.velocities[0].linear.x = v.x;
    q.velocities[0].linear.y = v.y;
    q.accelerations[0].linear.x = a.x;
    q.accelerations[0].linear.y = a.y;
    q.time_from_start = ros::Duration(t);
    return q;
}
}  // namespace

trajectory_msgs::MultiDOFJointTrajectory to_trajectory_msg(const SampledTrajectory& s, double duration_s, double z, const std::string& vehicle) {
    trajectory_msgs::MultiDOFJointTrajectory m;
    m.header.stamp = to_ros_time(s.start_step * s.dt);
    m.header.frame_id = kMapFrame;
    m.joint_names = {vehicle};
    for (std::size_t k = 0; k < s.p.size(); ++k) m.points.push_back(point(s.p[k], s.v[k], s.a[k], z, static_cast<double>(k) * s.dt));
    m.points.push_back(point(s.end, {}, {}, z, duration_s));
    return m;
}

trajectory_msgs::MultiDOFJointTrajectory stop_msg(Vec2 p, double z, int step, double dt, const std::string& vehicle) {
    trajectory_msgs::MultiDOFJointTrajectory m;
    m.header.stamp = to_ros_time(step * dt);
    m.header.frame_id = kMapFrame;
    m.joint_names = {vehicle};
    m.points.push_back(point(p, {}, {}, z, 0.0));
    return m;
}

std::optional<TrajectoryCommand> command_from_msg(const trajectory_msgs::MultiDOFJointTrajectory& msg, double dt, std::string& why) {
    if (msg.header.frame_id != kMapFrame) {
        why = "frame '" + msg.header.frame_id + "', expected '" + kMapFrame + "'";
        return std::nullopt;
    }
    if (msg.points.empty()) {
        why = "no points";
        return std::nullopt;
    }
    TrajectoryCommand c;
    c.samples.start_step = step_of(msg.header.stamp, dt);
    c.samples.dt = dt;
    for (std::size_t k = 0; k < msg.points.size(); ++k) {
        const auto& q = msg.points[k];
        if (q.transforms.empty() || q.velocities.empty() || q.accelerations.empty()) {
            why = "point " + std::to_string(k) + " without a transform, velocity and acceleration";
            return std::nullopt;
        }
        const Vec2 p{q.transforms[0].translation.x, q.transforms[0].translation.y};
        const Vec2 v{q.velocities[0].linear.x, q.velocities[0].linear.y}, a{q.accelerations[0].linear.x, q.accelerations[0].linear.y};
        if (!finite(p.x) || !finite(p.y) || !finite(v.x) || !finite(v.y) || !finite(a.x) || !finite(a.y)) {
            why = "point " + std::to_string(k) + " is not finite";
            return std::nullopt;
        }
        if (k + 1 == msg.points.size()) {
            c.samples.end = p;
            break;
        }
        if (std::lround(q.time_from_start.toSec() / dt) != static_cast<long>(k)) {
            why = "point " + std::to_string(k) + " is not at step " + std::to_string(k) + " of " + std::to_string(dt) + " s";
            return std::nullopt;
        }
        c.samples.p.push_back(p);
        c.samples.v.push_back(v);
        c.samples.a.push_back(a);
    }
    c.stop = msg.points.size() == 1;
    return c;
}

nav_msgs::Path to_path(const trajectory_msgs::MultiDOFJointTrajectory& msg) {
    nav_msgs::Path path;
    path.header = msg.header;
    for (const auto& q : msg.points) {
        geometry_msgs::PoseStamped p;
        p.header.frame_id = msg.header.frame_id;
        p.header.stamp = msg.header.stamp + q.time_from_start;
        p.pose.position.x = q.transforms[0].translation.x;
        p.pose.position.y = q.transforms[0].translation.y;
        p.pose.position.z = q.transforms[0].translation.z;
        p.pose.orientation.w = 1.0;
        path.poses.push_back(p);
    }
    return path;
}

// --- display -----------------------------------------------------------------------------------

namespace {
visualization_msgs::Marker marker(const std::string& ns, int id, int type, const ros::Time& stamp, float r, float g, float b) {
    visualization_msgs::Marker m;
    m.header.stamp = stamp;
    m.header.frame_id = kMapFrame;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = 0.04;
    m.color.a = 1.0f;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    return m;
}
geometry_msgs::Point point3(double x, double y, double z) {
    geometry_msgs::Point p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}
}  // namespace

visualization_msgs::MarkerArray plan_markers(const PlanDetail& d, Vec2 target, double z, const std::string& vehicle, const ros::Time& stamp) {
    visualization_msgs::MarkerArray out;
    visualization_msgs::Marker path = marker(vehicle + "/path", 0, visualization_msgs::Marker::LINE_STRIP, stamp, 0.2f, 0.4f, 1.0f);
    for (const Vec2& p : d.path) path.points.push_back(point3(p.x, p.y, z));
    out.markers.push_back(path);
    visualization_msgs::Marker boxes = marker(vehicle + "/corridor", 1, visualization_msgs::Marker::LINE_LIST, stamp, 0.1f, 0.7f, 0.9f);
    boxes.scale.x = 0.02;
    for (const Box& b : d.corridor) {
        const Vec2 c[4] = {{b.xmin, b.ymin}, {b.xmax, b.ymin}, {b.xmax, b.ymax}, {b.xmin, b.ymax}};
        for (int k = 0; k < 4; ++k) {
            boxes.points.push_back(point3(c[k].x, c[k].y, z));
            boxes.points.push_back(point3(c[(k + 1) % 4].x, c[(k + 1) % 4].y, z));
        }
    }
    out.markers.push_back(boxes);
    visualization_msgs::Marker tree = marker(vehicle + "/primitives", 2, visualization_msgs::Marker::LINE_LIST, stamp, 0.9f, 0.5f, 0.2f);
    tree.scale.x = 0.01;
    for (const auto& [a, b] : d.primitives) {
        tree.points.push_back(point3(a.x, a.y, z));
        tree.points.push_back(point3(b.x, b.y, z));
    }
    out.markers.push_back(tree);
    visualization_msgs::Marker goal = marker(vehicle + "/target", 3, visualization_msgs::Marker::SPHERE, stamp, 1.0f, 0.1f, 0.6f);
    goal.pose.position = point3(target.x, target.y, z);
    goal.scale.x = goal.scale.y = goal.scale.z = 0.3;
    out.markers.push_back(goal);
    return out;
}

nav_msgs::OccupancyGrid field_grid(const UgvPlanner& planner, const GridGeometry& g, const ros::Time& stamp) {
    nav_msgs::OccupancyGrid m = to_occupancy_grid(BeliefMap(g), stamp);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int i = 0; i < g.size(); ++i) {
        const double v = planner.field_log_psi(i);
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    for (int i = 0; i < g.size(); ++i) {
        const double v = planner.field_log_psi(i);
        m.data[static_cast<std::size_t>(i)] =
            std::isfinite(v) ? static_cast<std::int8_t>(std::lround(hi > lo ? 100.0 * (v - lo) / (hi - lo) : 100.0)) : static_cast<std::int8_t>(-1);
    }
    return m;
}

visualization_msgs::MarkerArray frontier_markers(const FrontierMap& f, const GridGeometry& g, const ros::Time& stamp) {
    visualization_msgs::MarkerArray out;
    for (int type = 0; type < 2; ++type) {
        visualization_msgs::Marker m;
        m.header.stamp = stamp;
        m.header.frame_id = kMapFrame;
        m.ns = type == 0 ? "frontier_a" : "frontier_b";
        m.id = type;
        m.type = visualization_msgs::Marker::CUBE_LIST;
        m.action = visualization_msgs::Marker::ADD;
        m.pose.orientation.w = 1.0;
        m.scale.x = m.scale.y = g.resolution_m;
        m.scale.z = 0.02;
        m.color.a = 1.0f;
        m.color.r = type == 0 ? 0.1f : 1.0f;
        m.color.g = type == 0 ? 0.8f : 0.55f;
        m.color.b = 0.1f;
        const FrontierType want = type == 0 ? FrontierType::A : FrontierType::B;
        for (int i : f.cells()) {
            if (f.type(i) != want) continue;
            const Vec2 c = g.center(i);
            geometry_msgs::Point p;
            p.x = c.x;
            p.y = c.y;
            m.points.push_back(p);
        }
        out.markers.push_back(m);
    }
    return out;
}

}  // namespace coex::ros1
