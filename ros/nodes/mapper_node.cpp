// coexplore_mapper: fuses each UGV's sensor_msgs/LaserScan (placed through tf2) and each UAV's
// camera points (sensor_msgs/PointCloud2 in the map frame) into the 2.5D belief, and publishes
// it (latched) as /map (nav_msgs/OccupancyGrid) and /map_heights (sensor_msgs/Image 32FC1). In
// lockstep it integrates a frame once every vehicle's data of that stamp is there, UGVs first,
// in the team's order, as `coexplore run` does; otherwise each message as it comes, publishing
// at the sensor rate. The grid: the world of ~env / ~map (the simulation), or ~width, ~height,
// ~resolution, ~origin_x, ~origin_y (a robot). With ~slam_map TOPIC the UGVs' 2D map comes from an
// external SLAM node (gmapping, cartographer) instead of their scans (merge_slam_map).
#include <map>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "coexplore_ros/conversions.hpp"
#include "coexplore_ros/node_params.hpp"

using namespace coex;
using namespace coex::ros1;

namespace {

class MapperNode {
public:
    MapperNode(ros::NodeHandle& nh, const ros::NodeHandle& pnh, const NodeParams& p, BeliefMap initial, const SimConfig& c)
        : p_(p), belief_(std::move(initial)), team_(team_of(p, c)), laser_(LaserParams{c.ugv.laser_range_m, c.ugv.laser_resolution_deg}), listener_(tf_) {
        map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("/map", 1, true);
        heights_pub_ = nh.advertise<sensor_msgs::Image>("/map_heights", 1, true);
        pnh.param("slam_map", slam_topic_, slam_topic_);
        pnh.param("free_threshold", free_threshold_, free_threshold_);
        pnh.param("occupied_threshold", occupied_threshold_, occupied_threshold_);
        if (!slam_topic_.empty()) {
            if (p_.lockstep) throw InputError("~slam_map", 0, "an external SLAM map cannot be used in lockstep");
            slam_sub_ = nh.subscribe(slam_topic_, 2, &MapperNode::on_slam_map, this);
        }
        for (std::size_t k = 0; k < team_.size(); ++k) {
            const std::string& n = team_[k].name;
            if (team_[k].kind == VehicleKind::Ground && !slam_topic_.empty()) {
                subs_.emplace_back();  // the SLAM node fuses the scans
                continue;
            }
            if (team_[k].kind == VehicleKind::Ground)
                subs_.push_back(nh.subscribe<sensor_msgs::LaserScan>("/" + n + "/scan", 50, [this, k](const sensor_msgs::LaserScan::ConstPtr& m) { on_scan(k, m); }));
            else
                subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>("/" + n + "/camera/points", 50,
                                                                       [this, k](const sensor_msgs::PointCloud2::ConstPtr& m) { on_cloud(k, *m); }));
        }
        dt_ = c.sim.time_step_s;
        if (!p_.lockstep) timer_ = nh.createWallTimer(ros::WallDuration(1.0 / c.sim.sensor_rate_hz), [this](const ros::WallTimerEvent&) { publish(last_stamp_); });
        if (!p_.lockstep) publish(ros::Time(0));
    }

    // Scans wait here until tf has the vehicle's pose at their stamp.
    void retry_scans() {
        for (auto it = waiting_.begin(); it != waiting_.end();) {
            if (place_scan(it->first, it->second)) it = waiting_.erase(it);
            else if ((ros::Time::now() - it->second->header.stamp).toSec() > 5.0 && !p_.lockstep) it = waiting_.erase(it);
            else ++it;
        }
    }

private:
    void on_scan(std::size_t k, const sensor_msgs::LaserScan::ConstPtr& m) {
        if (!place_scan(k, m)) waiting_.emplace_back(k, m);
    }

    bool place_scan(std::size_t k, const sensor_msgs::LaserScan::ConstPtr& m) {
        std::string why;
        geometry_msgs::TransformStamped tf;
        try {
            tf = tf_.lookupTransform(kMapFrame, m->header.frame_id, m->header.stamp);
        } catch (const tf2::TransformException& e) {
            ROS_WARN_THROTTLE(5, "coexplore_mapper: /%s/scan waits for tf %s -> %s: %s", team_[k].name.c_str(), kMapFrame.c_str(), m->header.frame_id.c_str(), e.what());
            return false;
        }
        const std::optional<LaserRanges> r = ranges_from_scan(*m, laser_.rays(), why);
        if (!r) {
            ROS_WARN_THROTTLE(1, "coexplore_mapper: /%s/scan rejected: %s", team_[k].name.c_str(), why.c_str());
            return true;
        }
        const Vec2 p{tf.transform.translation.x, tf.transform.translation.y};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !belief_.geometry().contains_point(p)) {
            ROS_WARN_THROTTLE(1, "coexplore_mapper: /%s/scan rejected: the vehicle is off the map", team_[k].name.c_str());
            return true;
        }
        add(k, m->header.stamp, laser_.observe_ranges(belief_.geometry(), p, *r), Observer::Ugv);
        return true;
    }

    void on_slam_map(const nav_msgs::OccupancyGrid& m) {
        std::string why;
        if (!merge_slam_map(belief_, m, free_threshold_, occupied_threshold_, why))
            ROS_WARN_THROTTLE(5, "coexplore_mapper: %s rejected: %s", slam_topic_.c_str(), why.c_str());
        else if (m.header.stamp > last_stamp_)
            last_stamp_ = m.header.stamp;
    }

    void on_cloud(std::size_t k, const sensor_msgs::PointCloud2& m) {
        std::string why;
        std::optional<Observation> obs = observation_from_cloud(m, belief_.geometry(), why);
        if (!obs) {
            ROS_WARN_THROTTLE(1, "coexplore_mapper: /%s/camera/points rejected: %s", team_[k].name.c_str(), why.c_str());
            return;
        }
        add(k, m.header.stamp, std::move(*obs), Observer::Uav);
    }

    void add(std::size_t k, const ros::Time& stamp, Observation obs, Observer who) {
        if (!p_.lockstep) {
            belief_.integrate(obs, who);
            if (stamp > last_stamp_) last_stamp_ = stamp;
            return;
        }
        const int step = step_of(stamp, dt_);
        if (step <= last_step_) {
            if (step == last_step_) publish(last_stamp_);  // the frame again: its map again
            return;
        }
        auto& frame = frames_[step];
        frame.resize(team_.size());
        frame[k] = std::move(obs);
        for (const auto& o : frame)
            if (!o) return;
        for (std::size_t j = 0; j < team_.size(); ++j) belief_.integrate(*frame[j], team_[j].kind == VehicleKind::Ground ? Observer::Ugv : Observer::Uav);
        frames_.erase(frames_.begin(), frames_.upper_bound(step));
        last_step_ = step;
        last_stamp_ = stamp;
        publish(stamp);
    }

    void publish(const ros::Time& stamp) {
        map_pub_.publish(to_occupancy_grid(belief_, stamp));
        heights_pub_.publish(to_height_image(belief_, stamp));
    }

    NodeParams p_;
    BeliefMap belief_;
    std::vector<TeamMember> team_;
    LaserScanner laser_;
    tf2_ros::Buffer tf_;
    tf2_ros::TransformListener listener_;
    ros::Publisher map_pub_, heights_pub_;
    std::vector<ros::Subscriber> subs_;
    ros::WallTimer timer_;
    ros::Subscriber slam_sub_;
    std::string slam_topic_;                            // ~slam_map: an external SLAM node's map topic (empty: fuse the scans)
    int free_threshold_ = 25, occupied_threshold_ = 65;  // ~free_threshold, ~occupied_threshold [%], as map_server's
    std::vector<std::pair<std::size_t, sensor_msgs::LaserScan::ConstPtr>> waiting_;
    std::map<int, std::vector<std::optional<Observation>>> frames_;
    int last_step_ = -1;
    ros::Time last_stamp_;
    double dt_ = 0.05;
};

BeliefMap initial_belief(const ros::NodeHandle& pnh, const NodeParams& p, SimConfig& c) {
    if (!p.env.empty() || !p.map.empty()) {
        const LoadedWorld w = load_world(p);
        c = load_config(p, w.world);
        return BeliefMap::for_world(w.world);
    }
    GridGeometry g;
    pnh.param("width", g.width, 0);
    pnh.param("height", g.height, 0);
    pnh.param("resolution", g.resolution_m, 0.1);
    pnh.param("origin_x", g.origin_x_m, 0.0);
    pnh.param("origin_y", g.origin_y_m, 0.0);
    if (!(g.resolution_m > 0) || !grid_size_ok(g.width, g.height)) throw InputError("~width/~height/~resolution", 0, "no valid grid");
    c = load_config(p, World(g));
    return BeliefMap(g);
}

}  // namespace

int main(int argc, char** argv) {
    ros::init(argc, argv, "coexplore_mapper");
    ros::NodeHandle nh, pnh("~");
    try {
        const NodeParams p = read_params(pnh);
        SimConfig c;
        BeliefMap initial = initial_belief(pnh, p, c);
        MapperNode node(nh, pnh, p, std::move(initial), c);
        while (ros::ok()) {
            ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
            node.retry_scans();
        }
        return 0;
    } catch (const std::exception& e) {
        ROS_FATAL("coexplore_mapper: %s", e.what());
        return 3;
    }
}
