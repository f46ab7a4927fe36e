// coexplore_sim: the simulator's ground truth, sensors and vehicle motion as a ROS 1 node
// (the same TeamSimulation that `coexplore run` drives). Publishes /clock, tf, each vehicle's
// odometry and its laser scan (UGV) or camera points (UAV); follows the trajectories it
// receives, sample by sample; publishes the progress and the collisions. In lockstep (the
// default) it advances only when the explorer has answered a frame (/coexplore/frame_done), so
// that a seed gives the run `coexplore run` gives. With ~out it writes `run`'s outputs there.
#include <cstdio>
#include <map>
#include <set>

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PointStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/transform_broadcaster.h>

#include "coexplore/report/run_report.hpp"
#include "coexplore/sim/team_simulation.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore_ros/conversions.hpp"
#include "coexplore_ros/node_params.hpp"

using namespace coex;
using namespace coex::ros1;

namespace {

struct Ack {
    FrameStatus status = FrameStatus::Decided;
    std::set<std::string> commanded;
    std::string decision_ms, observe_ms, handle_ms;
};

class SimNode {
public:
    SimNode(ros::NodeHandle& nh, const NodeParams& p, const LoadedWorld& w, const SimConfig& c)
        : p_(p), world_(w.world), sim_(world_, run_options(p, w, c)), team_(team_of(p, c)) {
        clock_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
        progress_ = nh.advertise<std_msgs::Float64>("/coexplore/progress", 10);
        collisions_ = nh.advertise<geometry_msgs::PointStamped>("/coexplore/collisions", 100);
        ack_ = nh.subscribe("/coexplore/frame_done", 100, &SimNode::on_ack, this);
        for (std::size_t k = 0; k < team_.size(); ++k) {
            const std::string& n = team_[k].name;
            odom_.push_back(nh.advertise<nav_msgs::Odometry>("/" + n + "/odom", 10));
            sensor_.push_back(team_[k].kind == VehicleKind::Ground ? nh.advertise<sensor_msgs::LaserScan>("/" + n + "/scan", 10)
                                                                   : nh.advertise<sensor_msgs::PointCloud2>("/" + n + "/camera/points", 10));
            traj_.push_back(nh.subscribe<trajectory_msgs::MultiDOFJointTrajectory>(
                "/" + n + "/trajectory", 100, [this, k](const trajectory_msgs::MultiDOFJointTrajectory::ConstPtr& m) { on_trajectory(k, *m); }));
        }
        pending_.resize(team_.size());
        for (std::size_t k = 0; k < team_.size(); ++k) sim_.result().vehicles[k].name = team_[k].name;  // ~ugv_names, ~uav_names
    }

    int run(const std::string& out) {
        if (p_.lockstep && !wait_for_peers()) return 1;
        const double dt = sim_.time_step_s();
        const int per_frame = sim_.steps_per_frame();
        const int track_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
        const SimConfig& c = sim_.config();
        RunResult& result = sim_.result();
        double t = 0;
        for (int step = 0; ros::ok(); ++step) {
            t = step * dt;
            if (step % per_frame == 0) {
                sim_.sense(t);
                publish_frame(step);
                const double progress = sim_.progress();
                if (!result.t95_s && progress >= 0.95) result.t95_s = t;
                if (progress >= c.sim.stop_progress - 1e-12) {
                    result.end_reason = EndReason::StopProgress;
                    break;
                }
                if (sim_.explored()) {
                    result.end_reason = EndReason::Explored;
                    break;
                }
                if (p_.lockstep) {
                    const std::optional<Ack> ack = wait_for_answer(step);
                    if (!ack) return 1;
                    if (ack->status != FrameStatus::Decided) {
                        result.end_reason = ack->status == FrameStatus::NoFrontierLeft ? EndReason::NoFrontierLeft : EndReason::Exhausted;
                        break;
                    }
                } else {
                    ros::spinOnce();
                }
                apply_commands(step);
            }
            if (t >= c.sim.time_limit_s - 1e-9) {
                result.end_reason = EndReason::TimeLimit;
                break;
            }
            const std::size_t before = result.collisions.size();
            sim_.move((step + 1) * dt, (step + 1) % track_every == 0);
            for (std::size_t i = before; i < result.collisions.size(); ++i) {
                geometry_msgs::PointStamped m;
                m.header.stamp = to_ros_time(result.collisions[i].t_s);
                m.header.frame_id = base_frame(team_[static_cast<std::size_t>(result.collisions[i].vehicle)].name);
                collisions_.publish(m);
                ROS_WARN("coexplore_sim: %s collided at t = %.2f s", team_[static_cast<std::size_t>(result.collisions[i].vehicle)].name.c_str(),
                         result.collisions[i].t_s);
            }
            if (!p_.lockstep) ros::WallDuration(dt).sleep();
        }
        result.sim_time_s = t;
        result.final_progress = sim_.progress();
        result.final_belief = sim_.belief();
        ROS_INFO("coexplore_sim: %s at t = %.2f s, progress %.4f", to_string(result.end_reason), t, result.final_progress);
        if (!out.empty()) {
            write_run_outputs(out, world_, result, parse_team_mode(p_.mode), parse_planner_kind(p_.planner), p_.env.empty() ? 0 : p_.seed);
            // Every command followed: its start step, the vehicle, follow or stop, and where it ends.
            write_file_atomically(out + "/commands.csv", "step,vehicle,command,end_x,end_y\n" + commands_);
            // Wall-clock per frame [ms]: the round trip, the explorer's handling (from the map's
            // arrival to its answer), the coordinator's observe and decide within it.
            if (p_.lockstep) write_file_atomically(out + "/ros_timing.csv", "step,round_trip_ms,explorer_handle_ms,observe_ms,decision_ms\n" + timing_);
        }
        return 0;
    }

private:
    void publish_frame(int step) {
        const ros::Time stamp = to_ros_time(step * sim_.time_step_s());
        rosgraph_msgs::Clock clock;
        clock.clock = stamp;
        clock_.publish(clock);
        for (std::size_t k = 0; k < team_.size(); ++k) {
            const MovingVehicle& v = sim_.vehicle(static_cast<int>(k));
            tf_.sendTransform(to_transform(team_[k].name, v.p, team_[k].z_m, stamp));
            odom_[k].publish(to_odometry(team_[k].name, v.p, v.v, team_[k].z_m, stamp));
        }
        for (std::size_t k = 0; k < team_.size(); ++k) {
            const MovingVehicle& v = sim_.vehicle(static_cast<int>(k));
            if (team_[k].kind == VehicleKind::Ground) {
                sensor_[k].publish(to_laser_scan(laser_.ranges(world_, v.p), laser_.params(), team_[k].name, stamp));
            } else {
                sensor_[k].publish(to_point_cloud(sim_.observation(static_cast<int>(k)), world_.geometry(), stamp));
            }
        }
        std_msgs::Float64 progress;
        progress.data = sim_.progress();
        progress_.publish(progress);
    }

    bool wait_for_peers() {
        const ros::WallTime start = ros::WallTime::now();
        while (ros::ok()) {
            bool ready = ack_.getNumPublishers() > 0;
            for (std::size_t k = 0; k < team_.size(); ++k)
                ready = ready && sensor_[k].getNumSubscribers() > 0 && odom_[k].getNumSubscribers() > 0 && traj_[k].getNumPublishers() > 0;
            if (ready) return true;
            if ((ros::WallTime::now() - start).toSec() > 120) {
                ROS_ERROR("coexplore_sim: no mapper and explorer after 120 s (lockstep needs both)");
                return false;
            }
            ROS_INFO_THROTTLE(5, "coexplore_sim: waiting for the mapper and the explorer");
            ros::WallDuration(0.05).sleep();
            ros::spinOnce();
        }
        return false;
    }

    // The explorer's answer to frame `step`, with every trajectory it announced; the frame is
    // sent again every 2 s meanwhile (a message lost while a node connects).
    std::optional<Ack> wait_for_answer(int step) {
        const ros::WallTime first = ros::WallTime::now();
        ros::WallTime sent = first;
        while (ros::ok()) {
            ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.002));
            const auto it = acks_.find(step);
            if (it != acks_.end()) {
                bool all = true;
                for (std::size_t k = 0; k < team_.size(); ++k)
                    if (it->second.commanded.count(team_[k].name) && !pending_[k].count(step)) all = false;
                if (all) {
                    Ack a = it->second;
                    // The frame's round trip: sensors out, mapper, explorer, trajectories back.
                    timing_ += std::to_string(step) + "," + std::to_string((ros::WallTime::now() - first).toSec() * 1e3) + "," + a.handle_ms + "," +
                               a.observe_ms + "," + a.decision_ms + "\n";
                    acks_.erase(acks_.begin(), std::next(it));
                    return a;
                }
            }
            if ((ros::WallTime::now() - sent).toSec() > 2.0) {
                ROS_WARN_THROTTLE(10, "coexplore_sim: no answer to the frame at t = %.2f s yet; sending it again", step * sim_.time_step_s());
                publish_frame(step);
                sent = ros::WallTime::now();
            }
        }
        return std::nullopt;
    }

    void apply_commands(int step) {
        for (std::size_t k = 0; k < team_.size(); ++k) {
            auto& q = pending_[k];
            for (auto it = q.begin(); it != q.end() && it->first <= step;) {
                TrajectoryCommand& c = it->second;
                char line[160];
                std::snprintf(line, sizeof line, "%d,%s,%s,%.17g,%.17g\n", it->first, team_[k].name.c_str(), c.stop ? "stop" : "follow", c.samples.end.x,
                              c.samples.end.y);
                commands_ += line;
                if (c.stop) sim_.stop(static_cast<int>(k));
                else sim_.follow(static_cast<int>(k), std::move(c.samples));
                it = q.erase(it);
            }
        }
    }

    void on_trajectory(std::size_t k, const trajectory_msgs::MultiDOFJointTrajectory& m) {
        std::string why;
        std::optional<TrajectoryCommand> c = command_from_msg(m, sim_.time_step_s(), why);
        if (!c) {
            ROS_WARN_THROTTLE(1, "coexplore_sim: /%s/trajectory rejected: %s", team_[k].name.c_str(), why.c_str());
            return;
        }
        pending_[k][c->samples.start_step] = std::move(*c);
    }

    void on_ack(const diagnostic_msgs::DiagnosticStatus& m) {
        Ack a;
        int step = -1;
        for (const auto& kv : m.values) {
            if (kv.key == "step") step = std::atoi(kv.value.c_str());
            if (kv.key == "decision_ms") a.decision_ms = kv.value;
            if (kv.key == "handle_ms") a.handle_ms = kv.value;
            if (kv.key == "observe_ms") a.observe_ms = kv.value;
            if (kv.key == "commanded") {
                std::size_t s = 0;
                while (s < kv.value.size()) {
                    const std::size_t e = kv.value.find(',', s);
                    const std::string name = kv.value.substr(s, e == std::string::npos ? std::string::npos : e - s);
                    if (!name.empty()) a.commanded.insert(name);
                    if (e == std::string::npos) break;
                    s = e + 1;
                }
            }
        }
        if (m.message == to_string(FrameStatus::NoFrontierLeft)) a.status = FrameStatus::NoFrontierLeft;
        if (m.message == to_string(FrameStatus::Exhausted)) a.status = FrameStatus::Exhausted;
        if (step >= 0) acks_[step] = a;
    }

    NodeParams p_;
    World world_;
    TeamSimulation sim_;
    std::vector<TeamMember> team_;
    LaserScanner laser_{LaserParams{sim_.config().ugv.laser_range_m, sim_.config().ugv.laser_resolution_deg}};
    ros::Publisher clock_, progress_, collisions_;
    std::vector<ros::Publisher> odom_, sensor_;
    std::vector<ros::Subscriber> traj_;
    ros::Subscriber ack_;
    tf2_ros::TransformBroadcaster tf_;
    std::vector<std::map<int, TrajectoryCommand>> pending_;
    std::map<int, Ack> acks_;
    std::string commands_, timing_;
};

}  // namespace

int main(int argc, char** argv) {
    ros::init(argc, argv, "coexplore_sim");
    ros::NodeHandle nh, pnh("~");
    try {
        const NodeParams p = read_params(pnh);
        if (p.env.empty() && p.map.empty()) throw InputError("~env/~map", 0, "the simulator needs a world: give ~env or ~map");
        const LoadedWorld w = load_world(p);
        const SimConfig c = load_config(p, w.world);
        std::string out;
        pnh.param("out", out, out);
        SimNode node(nh, p, w, c);
        return node.run(out);
    } catch (const std::exception& e) {
        ROS_FATAL("coexplore_sim: %s", e.what());
        return 3;
    }
}
