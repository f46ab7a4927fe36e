#pragma once
// The simulated side of an exploration, without its decisions: the ground truth, the team's
// vehicles at their starts, their sensors, their motion along the trajectories they are given
// and the collision checks. `run_exploration` (sim/simulator.hpp) drives it with a
// team::Coordinator in the loop; the ROS sim node (ros/) drives it with the trajectories that
// arrive over ROS. Both therefore sense, move and judge a run the same way.
//
// One frame: sense(now) (each UGV's laser, then each UAV's camera, integrated into the shared
// belief in that order), then the vehicles' orders (follow / stop), then move() step by step to
// the next frame.
#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/world.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sim/moving_vehicle.hpp"
#include "coexplore/sim/simulator.hpp"
#include "coexplore/team/coordinator.hpp"

namespace coex {

class TeamSimulation {
public:
    /// Places the team of `options` (mode, ugvs, uavs, starts) in the world; throws InputError
    /// when a start leaves no room for a vehicle. The world must outlive the simulation.
    TeamSimulation(const World& world, const RunOptions& options);

    const World& world() const { return world_; }
    const SimConfig& config() const { return c_; }
    /// The kinds of the vehicles: the UGVs, then the UAVs (the coordinator's order).
    const std::vector<VehicleKind>& kinds() const { return kinds_; }
    /// [s] the fixed step, and the steps between sensor frames.
    double time_step_s() const { return c_.sim.time_step_s; }
    int steps_per_frame() const;

    /// A sensor frame at time now: every vehicle observes, the observations are integrated into
    /// the belief; returns the cells that changed (BeliefMap::integrate, all vehicles').
    const std::vector<int>& sense(double now);
    /// A second thread for sense(): each laser scan casts its rays on both threads (the same
    /// observations, LaserScanner::scan). Null: one thread. The worker must outlive its use.
    void use_worker(WorkerThread* worker) { worker_ = worker; }
    /// What vehicle k observed at the last sense().
    const Observation& observation(int k) const { return observations_[k]; }
    const BeliefMap& belief() const { return belief_; }
    /// Explored fraction of the world's explorable cells.
    double progress() const { return known_ / explorable_; }
    /// Observed fraction of the cells the team could observe (observable_set.hpp).
    double coverage() const { return observable_team_.empty() ? 0.0 : covered_team_ / std::max(1, result_.observable.team); }
    /// Every cell of the observable reference observed: nothing is left that the team could see.
    bool explored() const { return covered_team_ >= result_.observable.team; }

    std::vector<VehicleState> states() const;
    const MovingVehicle& vehicle(int k) const { return team_[k].vehicle; }
    double altitude_m(int k) const { return team_[k].altitude_m; }

    /// Vehicle k follows t from now on / stops where it is (counted as an emergency stop when it
    /// was moving).
    void follow(int k, PiecewisePolynomial t, double now);
    /// Vehicle k follows the samples of a trajectory (as they cross a middleware).
    void follow(int k, SampledTrajectory t);
    void stop(int k);
    /// A planning call of vehicle k, for its log and the run's plans.
    void record_plan(int k, const PlanEvent& e);
    /// Applies the coordinator's decisions of one frame (follow, stop, the plans' logs).
    void apply(std::vector<Decision> decisions, double now);

    /// Advances every vehicle to time `next` and checks where it is against the ground truth,
    /// and each pair of UGVs against each other (closer than the sum of their radii); with
    /// track, appends the positions to the tracks.
    void move(double next, bool track);

    /// The run's record so far (vehicles, collisions, progress samples, plans).
    RunResult& result() { return result_; }
    const RunResult& result() const { return result_; }

private:
    struct Member {
        VehicleKind kind;
        MovingVehicle vehicle;
        double radius_m = 0;    // UGV: body radius
        double altitude_m = 0;  // UAV: its flight altitude
        std::optional<DepthCamera> camera;
        bool in_contact = false;  // touching an obstacle at the last step
    };
    void place_team(int ugvs, int uavs);
    void add(VehicleKind kind, int k, int of_kind, Vec2 start);
    void integrate(int k, Observation obs, Observer who);
    void compute_observable();

    const World& world_;
    RunOptions o_;
    SimConfig c_;
    BeliefMap belief_;
    LaserScanner laser_{LaserParams{c_.ugv.laser_range_m, c_.ugv.laser_resolution_deg}};
    WorkerThread* worker_ = nullptr;
    std::vector<Member> team_;  // the coordinator's order: the UGVs, then the UAVs
    std::vector<VehicleKind> kinds_;
    std::vector<Observation> observations_;
    std::set<std::size_t> pair_contact_;  // pairs of UGVs in contact at the last step
    std::vector<std::uint8_t> counted_;
    std::vector<int> changed_;
    double explorable_ = 1, known_ = 0, known_ugv_ = 0, known_uav_ = 0;
    // The observable reference per kind and for the team, and what each kind has seen of it.
    std::vector<std::uint8_t> observable_ugv_, observable_uav_, observable_team_, seen_ugv_, seen_uav_;
    double covered_team_ = 0, covered_ugv_ = 0, covered_uav_ = 0;
    RunResult result_;
};

/// Whether a round body of radius r at p overlaps an obstacle or outside cell of the ground
/// truth, or leaves the map (the simulator's collision check for the UGV).
bool ugv_body_collides(const World& world, Vec2 p, double radius_m);
/// Whether a UAV at p and the altitude is outside the map or inside an obstacle at least as tall.
bool uav_body_collides(const World& world, Vec2 p, double altitude_m);

}  // namespace coex
