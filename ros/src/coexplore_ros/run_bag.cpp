#include "coexplore_ros/run_bag.hpp"

#include <cstdio>
#include <filesystem>

#include <geometry_msgs/PointStamped.h>
#include <rosbag/bag.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>

#include "coexplore/util/error.hpp"
#include "coexplore_ros/conversions.hpp"

namespace coex::ros1 {

struct RunBag::Impl {
    std::string path, part;
    std::vector<double> z;
    double dt = 0.05;
    rosbag::Bag bag;
    bool open = false;
    std::vector<CellState> last_states;
    std::vector<float> last_heights;
};

RunBag::RunBag(const std::string& path, std::vector<double> altitude_m, double dt) : impl_(std::make_unique<Impl>()) {
    impl_->dt = dt;
    impl_->path = path;
    impl_->part = path + ".part";
    impl_->z = std::move(altitude_m);
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) throw InputError(path, 0, "cannot write: folder " + parent.string() + " does not exist");
    try {
        impl_->bag.open(impl_->part, rosbag::bagmode::Write);
    } catch (const std::exception& e) {
        throw InputError(path, 0, std::string("cannot write the bag: ") + e.what());
    }
    impl_->open = true;
}

RunBag::~RunBag() {
    if (!impl_->open) return;
    impl_->bag.close();
    std::remove(impl_->part.c_str());  // not closed: the run failed, leave no half-written bag
}

void RunBag::frame(const FrameRecord& f) {
    Impl& m = *impl_;
    const ros::Time stamp = to_ros_time(f.t_s);
    const ros::Time at = stamp < ros::TIME_MIN ? ros::TIME_MIN : stamp;  // a bag holds no message at time 0
    rosgraph_msgs::Clock clock;
    clock.clock = stamp;
    m.bag.write("/clock", at, clock);
    tf2_msgs::TFMessage tf;
    for (std::size_t k = 0; k < f.vehicles.size(); ++k) {
        const std::string& name = f.result.vehicles[k].name;
        const VehicleState& v = f.vehicles[k];
        tf.transforms.push_back(to_transform(name, v.p, m.z[k], stamp));
        m.bag.write("/" + name + "/odom", at, to_odometry(name, v.p, v.v, m.z[k], stamp));
    }
    m.bag.write("/tf", at, tf);
    // The belief when it changed (a 200 x 200 map is 200 kB a time).
    bool changed = m.last_states != f.belief.states();
    if (!changed)
        for (int i = 0; i < f.belief.geometry().size() && !changed; ++i) changed = f.belief.height_m(i) != m.last_heights[static_cast<std::size_t>(i)];
    if (changed) {
        m.last_states = f.belief.states();
        m.last_heights.resize(static_cast<std::size_t>(f.belief.geometry().size()));
        for (int i = 0; i < f.belief.geometry().size(); ++i) m.last_heights[static_cast<std::size_t>(i)] = f.belief.height_m(i);
        m.bag.write("/map", at, to_occupancy_grid(f.belief, stamp));
        m.bag.write("/map_heights", at, to_height_image(f.belief, stamp));
        m.bag.write("/coexplore/frontiers", at, frontier_markers(f.frontiers, f.belief.geometry(), stamp));
    }
    const double dt = m.dt;
    for (std::size_t k = 0; k < f.decisions.size(); ++k) {
        const Decision& d = f.decisions[k];
        if (d.action != Action::Follow) continue;
        const std::string& name = f.result.vehicles[k].name;
        SampledTrajectory s = sample_at_steps(d.trajectory, static_cast<int>(std::lround(f.t_s / dt)), dt);
        const trajectory_msgs::MultiDOFJointTrajectory t = to_trajectory_msg(s, d.trajectory.duration(), m.z[k], name);
        m.bag.write("/" + name + "/trajectory", at, t);
        m.bag.write("/" + name + "/path", at, to_path(t));
        if (d.plan) {
            geometry_msgs::PointStamped goal;
            goal.header.stamp = stamp;
            goal.header.frame_id = kMapFrame;
            goal.point.x = d.plan->target.x;
            goal.point.y = d.plan->target.y;
            goal.point.z = m.z[k];
            m.bag.write("/" + name + "/goal", at, goal);
        }
    }
}

void RunBag::close() {
    Impl& m = *impl_;
    if (!m.open) return;
    m.bag.close();
    m.open = false;
    std::error_code ec;
    std::filesystem::rename(m.part, m.path, ec);
    if (ec) throw InputError(m.path, 0, "cannot write the bag: " + ec.message());
}

}  // namespace coex::ros1
