// coexplore_explorer: the team's Coordinator as a ROS 1 node, for any N UGVs + M UAVs. Takes
// the belief (/map + /map_heights) and each vehicle's /NAME/odom; publishes for each vehicle its
// trajectory (/NAME/trajectory, trajectory_msgs/MultiDOFJointTrajectory sampled at the
// simulator's steps), a nav_msgs/Path of it (/NAME/path) and its goal (/NAME/goal); the
// frontiers as markers (/coexplore/frontiers); what each plan looked at (/NAME/plan_markers: the
// UGV's descent path and corridor boxes, the UAV's route and primitives, the target) and the
// UGV's field (/NAME/field, an OccupancyGrid on a log scale); and, after each frame, /coexplore/frame_done
// (diagnostic_msgs/DiagnosticStatus: the step, the vehicles commanded, the status), which the
// sim waits for in lockstep; it also carries the coordinator's decision_ms and handle_ms, the
// explorer's whole latency from the map's arrival to the answer.
#include <map>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PointStamped.h>
#include <ros/ros.h>

#include "coexplore/util/stopwatch.hpp"
#include "coexplore_ros/conversions.hpp"
#include "coexplore_ros/node_params.hpp"

using namespace coex;
using namespace coex::ros1;

namespace {

class ExplorerNode {
public:
    ExplorerNode(ros::NodeHandle& nh, const NodeParams& p, const SimConfig& c, bool airspace_free)
        : p_(p), core_(c, parse_planner_kind(p.planner), airspace_free, team_of(p, c)) {
        const auto& team = core_.team();
        map_sub_ = nh.subscribe("/map", 5, &ExplorerNode::on_map, this);
        heights_sub_ = nh.subscribe("/map_heights", 5, &ExplorerNode::on_heights, this);
        done_ = nh.advertise<diagnostic_msgs::DiagnosticStatus>("/coexplore/frame_done", 100);
        frontiers_ = nh.advertise<visualization_msgs::MarkerArray>("/coexplore/frontiers", 1, true);
        odom_.resize(team.size());
        for (std::size_t k = 0; k < team.size(); ++k) {
            const std::string& n = team[k].name;
            odom_subs_.push_back(nh.subscribe<nav_msgs::Odometry>("/" + n + "/odom", 20, [this, k](const nav_msgs::Odometry::ConstPtr& m) { on_odom(k, m); }));
            traj_.push_back(nh.advertise<trajectory_msgs::MultiDOFJointTrajectory>("/" + n + "/trajectory", 10));
            path_.push_back(nh.advertise<nav_msgs::Path>("/" + n + "/path", 1, true));
            goal_.push_back(nh.advertise<geometry_msgs::PointStamped>("/" + n + "/goal", 1, true));
            plan_markers_.push_back(nh.advertise<visualization_msgs::MarkerArray>("/" + n + "/plan_markers", 1, true));
            field_.push_back(team[k].kind == VehicleKind::Ground ? nh.advertise<nav_msgs::OccupancyGrid>("/" + n + "/field", 1, true) : ros::Publisher());
        }
    }

private:
    void on_map(const nav_msgs::OccupancyGrid::ConstPtr& m) {
        maps_[m->header.stamp] = m;
        received_[m->header.stamp] = std::chrono::steady_clock::now();
        try_frames();
    }
    void on_heights(const sensor_msgs::Image::ConstPtr& m) {
        heights_[m->header.stamp] = m;
        try_frames();
    }
    void on_odom(std::size_t k, const nav_msgs::Odometry::ConstPtr& m) {
        odom_[k][m->header.stamp] = m;
        while (odom_[k].size() > 50) odom_[k].erase(odom_[k].begin());
        try_frames();
    }

    // Decides the oldest frame whose map, heights and (in lockstep) every odometry of the same
    // stamp are here; without lockstep the newest odometry of each vehicle.
    void try_frames() {
        while (!maps_.empty()) {
            const ros::Time stamp = maps_.begin()->first;
            const auto h = heights_.find(stamp);
            if (h == heights_.end()) return;
            const int step = step_of(stamp, core_.time_step_s());
            if (step == last_step_) {  // the frame again (the sim sent it again): the same answer
                republish();
                drop(stamp);
                continue;
            }
            if (step < last_step_) {
                drop(stamp);
                continue;
            }
            std::vector<std::optional<Vec2>> pos(odom_.size()), vel(odom_.size());
            for (std::size_t k = 0; k < odom_.size(); ++k) {
                auto it = p_.lockstep ? odom_[k].find(stamp) : (odom_[k].empty() ? odom_[k].end() : std::prev(odom_[k].end()));
                if (it == odom_[k].end()) {
                    if (p_.lockstep) return;  // wait for it
                    ROS_WARN_THROTTLE(2, "coexplore_explorer: no odometry on /%s/odom: the vehicle is stopped", core_.team()[k].name.c_str());
                    continue;
                }
                if (!p_.lockstep && std::abs((it->first - stamp).toSec()) > 0.5) {
                    ROS_WARN_THROTTLE(2, "coexplore_explorer: /%s/odom is %.2f s from the map: the vehicle is stopped", core_.team()[k].name.c_str(),
                                      (it->first - stamp).toSec());
                    continue;
                }
                std::string why;
                const std::optional<PlanarState> s = state_from_odometry(*it->second, why);
                if (!s) {
                    ROS_WARN_THROTTLE(2, "coexplore_explorer: /%s/odom rejected: %s; the vehicle is stopped", core_.team()[k].name.c_str(), why.c_str());
                    continue;
                }
                pos[k] = s->p;
                vel[k] = s->v;
            }
            std::string why;
            const std::optional<BeliefMap> belief = belief_from_messages(*maps_.begin()->second, *h->second, why);
            if (!belief) {
                ROS_WARN_THROTTLE(2, "coexplore_explorer: /map rejected: %s", why.c_str());
                drop(stamp);
                continue;
            }
            decide(*belief, step, stamp, pos, vel, received_[stamp]);
            drop(stamp);
        }
    }

    void drop(const ros::Time& stamp) {
        maps_.erase(maps_.begin(), maps_.upper_bound(stamp));
        received_.erase(received_.begin(), received_.upper_bound(stamp));
        heights_.erase(heights_.begin(), heights_.upper_bound(stamp));
    }

    // received: when the frame's map arrived (for handle_ms: the explorer's whole latency).
    void decide(const BeliefMap& belief, int step, const ros::Time& stamp, const std::vector<std::optional<Vec2>>& pos,
                const std::vector<std::optional<Vec2>>& vel, std::chrono::steady_clock::time_point received) {
        const ExplorerCore::Result r = core_.frame(belief, step, pos, vel);
        const auto& team = core_.team();
        last_.clear();
        std::string commanded;
        int ground = 0;
        for (std::size_t k = 0; k < team.size(); ++k) {
            const Command& c = r.commands[k];
            const int ground_index = team[k].kind == VehicleKind::Ground ? ground++ : -1;
            if (c.plan) {
                // What the plan looked at, whatever became of it (only when someone looks: the
                // field is a whole grid).
                if (plan_markers_[k].getNumSubscribers() > 0) plan_markers_[k].publish(plan_markers(c.detail, c.plan->target, team[k].z_m, team[k].name, stamp));
                if (ground_index >= 0 && field_[k].getNumSubscribers() > 0 && core_.coordinator())
                    field_[k].publish(field_grid(core_.coordinator()->ugv_planner(ground_index), belief.geometry(), stamp));
            }
            if (c.action == Action::Keep) continue;
            const MovingVehicle& m = core_.mirror(static_cast<int>(k));
            trajectory_msgs::MultiDOFJointTrajectory msg = c.action == Action::Follow ? to_trajectory_msg(c.samples, c.duration_s, team[k].z_m, team[k].name)
                                                                                       : stop_msg(m.p, team[k].z_m, step, core_.time_step_s(), team[k].name);
            last_.emplace_back(k, msg);
            commanded += (commanded.empty() ? "" : ",") + team[k].name;
            if (c.plan && c.action == Action::Follow) {
                geometry_msgs::PointStamped goal;
                goal.header.stamp = stamp;
                goal.header.frame_id = kMapFrame;
                goal.point.x = c.plan->target.x;
                goal.point.y = c.plan->target.y;
                goal.point.z = team[k].z_m;
                goal_[k].publish(goal);
            }
        }
        diagnostic_msgs::DiagnosticStatus done;
        done.name = "coexplore_explorer";
        done.message = to_string(r.status);
        done.level = diagnostic_msgs::DiagnosticStatus::OK;
        done.values.resize(5);
        done.values[0].key = "step";
        done.values[0].value = std::to_string(step);
        done.values[1].key = "commanded";
        done.values[1].value = commanded;
        done.values[2].key = "decision_ms";  // Coordinator::decide, as run's decision_ms
        done.values[2].value = std::to_string(r.decide_ms);
        done.values[4].key = "observe_ms";
        done.values[4].value = std::to_string(r.observe_ms);
        last_done_ = done;
        last_step_ = step;
        last_done_.values[3].key = "handle_ms";  // from the map's arrival to the answer, conversions included
        last_done_.values[3].value = std::to_string(ms_since(received));
        republish();
        if (core_.coordinator() && frontiers_.getNumSubscribers() > 0) frontiers_.publish(frontier_markers(core_.coordinator()->frontiers(), belief.geometry(), stamp));
    }

    void republish() {
        for (const auto& [k, msg] : last_) {
            traj_[k].publish(msg);
            path_[k].publish(to_path(msg));
        }
        done_.publish(last_done_);
    }

    NodeParams p_;
    ExplorerCore core_;
    ros::Subscriber map_sub_, heights_sub_;
    std::vector<ros::Subscriber> odom_subs_;
    ros::Publisher done_, frontiers_;
    std::vector<ros::Publisher> traj_, path_, goal_, plan_markers_, field_;
    std::map<ros::Time, nav_msgs::OccupancyGrid::ConstPtr> maps_;
    std::map<ros::Time, sensor_msgs::Image::ConstPtr> heights_;
    std::map<ros::Time, std::chrono::steady_clock::time_point> received_;
    std::vector<std::map<ros::Time, nav_msgs::Odometry::ConstPtr>> odom_;
    std::vector<std::pair<std::size_t, trajectory_msgs::MultiDOFJointTrajectory>> last_;
    diagnostic_msgs::DiagnosticStatus last_done_;
    int last_step_ = -1;
};

}  // namespace

int main(int argc, char** argv) {
    ros::init(argc, argv, "coexplore_explorer");
    ros::NodeHandle nh, pnh("~");
    try {
        const NodeParams p = read_params(pnh);
        const LoadedWorld w = load_world(p);  // for the configuration's world-specific values and airspace_free
        const SimConfig c = load_config(p, w.world);
        ExplorerNode node(nh, p, c, w.world.airspace_free());
        ros::spin();
        return 0;
    } catch (const std::exception& e) {
        ROS_FATAL("coexplore_explorer: %s", e.what());
        return 3;
    }
}
