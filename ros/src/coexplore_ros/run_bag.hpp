#pragma once
// `coexplore run --bag FILE`: the run written as a ROS 1 bag with librosbag, without a master,
// so that it can be replayed in RViz (`rosbag play --clock FILE`) or opened in Foxglove. This
// header is free of ROS (the C++20 tool includes it); the writer is built with the ROS targets.
#include <memory>
#include <string>
#include <vector>

#include "coexplore/sim/simulator.hpp"

namespace coex::ros1 {

class RunBag {
public:
    /// Opens FILE.part for writing (InputError when it cannot); close() renames it to FILE.
    /// altitude_m: each vehicle's z (0 for UGVs), in the team's order; dt: the simulator's step,
    /// at which the trajectories are sampled.
    RunBag(const std::string& path, std::vector<double> altitude_m, double dt);
    ~RunBag();
    RunBag(const RunBag&) = delete;
    RunBag& operator=(const RunBag&) = delete;

    /// One frame: /clock, /tf, /NAME/odom at every frame; /map and /map_heights when the belief
    /// changed, and /coexplore/frontiers with them; /NAME/trajectory, /NAME/path and /NAME/goal
    /// for every new trajectory.
    void frame(const FrameRecord& f);
    /// Finishes the bag and moves it to its name.
    void close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace coex::ros1
