#pragma once
// The team's decisions, free of any simulation: given the shared belief and the state of each
// vehicle, what each vehicle does now (keep its trajectory, follow a new one, stop) and why.
// It never sees the ground truth; the simulator (sim/simulator.hpp) and, later, a robot's
// nodes drive it the same way:
//
//   Coordinator team(belief, {VehicleKind::Ground, VehicleKind::Aerial}, params);
//   every sensor frame: integrate the observations into the belief, then
//     team.observe(belief, changed_cells, vehicles, now);
//     for each decision of team.decide(belief, vehicles, now): keep, follow or stop.
//
// The rules are the paper's (Sec. 3: the UGV's harmonic field over frontier A, the UAV's
// primitives and global targets over obstacle tops and unknown space) and ours beyond it (the
// claims around each other's targets, the laser preview, the far-from-UGV weights, the cells
// given up on, the replan triggers and the consistency rules; README, "Team exploration").
// Teams: any number of ground and aerial vehicles. Among vehicles of one kind each leaves to the
// others what lies near their targets (team.same_kind_claim_radius_m); a UGV plans around the
// other UGVs (their planning disks are obstacles of its configuration space); the UAVs fly at
// altitudes team.uav_altitude_step_m apart. With one vehicle of each kind the rules are the
// paper's team of one UGV and one UAV, decision for decision.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/belief_map.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/team/far_from_ugv.hpp"
#include "coexplore/team/view_fallback.hpp"
#include "coexplore/team/plan_event.hpp"
#include "coexplore/team/team_config.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/piecewise_polynomial.hpp"
#include "coexplore/uav/uav_planner.hpp"
#include "coexplore/ugv/ugv_call_log.hpp"
#include "coexplore/ugv/ugv_planner.hpp"

namespace coex {

/// A vehicle as the coordinator sees it at a decision.
struct VehicleState {
    VehicleKind kind = VehicleKind::Ground;
    Vec2 p{}, v{}, a{};
    /// The trajectory it follows, begun at trajectory_start_s; null when it is at rest.
    const PiecewisePolynomial* trajectory = nullptr;
    double trajectory_start_s = 0;

    bool moving() const { return trajectory != nullptr; }
    /// Seconds of its trajectory still ahead at time now (0 at rest).
    double remaining_s(double now) const { return moving() ? trajectory->duration() - (now - trajectory_start_s) : 0.0; }
};

/// What a vehicle does now.
enum class Action {
    Keep,    ///< go on as before (its trajectory, or rest)
    Follow,  ///< follow Decision::trajectory from now on
    Stop,    ///< emergency stop: its trajectory is unsafe and no new one came out
};

/// What a planning call looked at, for display (the ROS explorer's markers); empty without one.
struct PlanDetail {
    std::vector<Vec2> path;      ///< UGV: the field's descent path, UGV first; UAV: the route's waypoints
    std::vector<Box> corridor;   ///< UGV: the corridor boxes
    std::vector<std::pair<Vec2, Vec2>> primitives;  ///< UAV: each primitive of the tree, start to end
};

struct Decision {
    Action action = Action::Keep;
    PiecewisePolynomial trajectory;  ///< for Follow, starting now at the vehicle's state
    std::optional<PlanEvent> plan;   ///< the planning call, when one was made
    PlanDetail detail;               ///< of that call
};

struct CoordinatorParams {
    UgvConfig ugv;
    UavConfig uav;
    TeamConfig team;
    PlannerKind planner = PlannerKind::Paper;
    bool airspace_free = false;  ///< the UAV may fly over unknown cells (declared free airspace)
    /// When set, every UGV planning call of the paper's planner is recorded (ugv/ugv_call_log.hpp).
    UgvCallWriter* record_ugv_calls = nullptr;
    /// The UGVs' view gains are kept between calls (ViewGainCache) until a cell within the
    /// laser's range of them changes; false computes them anew at every call (the same views:
    /// for tests and benchmarks).
    bool keep_view_gains = true;
};

class Coordinator {
public:
    /// [s] every vehicle at rest this long with nothing to plan: exhausted().
    static constexpr double kGiveUpAfter = 10.0;
    /// [s] between UGV replans unless its trajectory became unsafe.
    static constexpr double kMinReplanInterval = 0.5;
    /// [s] a vehicle at rest waits this long after a failed plan before it tries again.
    static constexpr double kRetryAfterFailure = 2.0;
    /// [m] a UGV cut off by another drives behind it only when that gets it at least this far
    /// (Selector::Behind); a shorter move waits for the other to clear the way.
    static constexpr double kMinBehindPath = 0.5;
    /// Camera frames over an unknown cell that stays unknown before it is given up as hopeless
    /// (occluded by a tall obstacle): it gives the UAV no gain any more.
    static constexpr int kHopelessAfter = 5;
    /// A miss explained by a known obstacle on the line of sight counts this many times less.
    static constexpr int kOccludedMissWeight = 6;
    /// A cell missed m times (full misses) weighs 1 / (1 + kMissDiscount m) in the UAV's gains.
    /// Chosen among 1, 4 and 16 on seeds 101-106 and the map corpus (docs/experiments.md,
    /// 2026-12-18): 1 made the UAV alone slower on the big corpus maps, 16 left two ROS maps below
    /// 0.99 coverage.
    static constexpr double kMissDiscount = 4.0;
    /// Rays of the laser preview (team.laser_preview_m): 1.5 degrees apart.
    static constexpr int kPreviewRays = 240;

    /// team: the kinds of the vehicles, in the order observe() and decide() take their states.
    /// belief: the shared map at the start.
    Coordinator(const BeliefMap& belief, std::vector<VehicleKind> team, const CoordinatorParams& params);

    /// After a sensor frame: the belief with the frame's observations and the cells that
    /// changed (BeliefMap::integrate), the vehicles as they are now.
    void observe(const BeliefMap& belief, const std::vector<int>& changed, const std::vector<VehicleState>& vehicles, double now);
    /// What each vehicle does now, in the order of the team. The vehicles plan in that order,
    /// each seeing the decisions of the ones before it. Call observe() first, with the same
    /// vehicles.
    std::vector<Decision> decide(const BeliefMap& belief, const std::vector<VehicleState>& vehicles, double now);
    /// Every vehicle has been at rest for more than kGiveUpAfter (each keeps failing to plan).
    bool exhausted(double now) const;

    const FrontierMap& frontiers() const { return frontiers_; }
    /// The second thread of the planning calls (team.parallel_planning; there is one whenever
    /// the team has a UGV or a UAV of the paper's planner), or null. Idle between observe() and
    /// decide() calls: a caller may run its own independent halves on it there (the
    /// simulator's laser scans).
    WorkerThread* worker() const { return worker_.get(); }
    /// The planner of the k-th UGV of the team (its field of the last plan: field_log_psi).
    const UgvPlanner& ugv_planner(int k) const { return ground_.at(static_cast<std::size_t>(k)).planner; }
    /// Frontier-A cells the UGV has given up on: it stood at them and they stayed frontiers.
    const std::vector<std::uint8_t>& ugv_ignored() const { return ugv_ignored_; }
    /// Unknown cells the UAVs have given up on (a flag per cell): their camera missed them too often.
    const std::vector<std::uint8_t>& hopeless() const { return hopeless_; }
    /// Per cell: missed by a UAV's camera while unknown where the ground, but not a top, was in
    /// view, so expected to be an obstacle top (uav.raise_missed_tops; the flag stays once known).
    const std::vector<std::uint8_t>& raised() const { return raised_; }
    /// Mean SOR sweeps and multigrid CG iterations per UGV field solve (0 before any).
    double field_iterations_mean() const { return field_solves_ > 0 ? field_iterations_ / field_solves_ : 0.0; }
    double field_cg_iterations_mean() const { return field_solves_ > 0 ? field_cg_iterations_ / field_solves_ : 0.0; }

private:
    // What the coordinator remembers of each vehicle between decisions.
    struct Intent {
        double last_plan_s = -1e9;
        double next_attempt_s = 0;  // after a failed plan
        Vec2 target{};
        bool has_target = false;
        bool global_target = false;  // UAV: heading to a target of the global selector
        bool view_target = false;    // UGV: heading to a view of the fallback (view_fallback.hpp)
        bool behind_target = false;  // UGV: heading behind another UGV that cuts it off (Selector::Behind)
        std::vector<int> promised;   // UGV: the unknown cells that view is expected to see
        bool committed = false;      // UAV: its trajectory goes on over unknown cells after its commit (UavConfig::commit_s)
    };
    struct Ground {
        int index = 0;  // in the team
        UgvPlanner planner;
        BernsteinWarmStart ladder;  // its last feasible stretch level
        BeliefMap view;             // the belief with the other UGVs' planning disks occupied (teams of several)
        std::vector<int> disk_cells;  // the cells of those disks in view
        bool no_frontier = false;   // its last plan reached no frontier and found no view: it takes no frontier from the UAVs
        std::array<ViewGainCache, 2> view_gains;  // its views' gains with the coarse and the laser's fan (alone: the shared belief is its view)
        std::vector<int> view_claim;  // the unknown cells left to the UAVs at its last view search
    };
    struct Aerial {
        int index = 0;
        UavConfig config;  // its own altitude (aerial_config)
        UavPlanner planner;
        DepthCamera camera;
    };
    // A route for the UAV before its trajectory is fitted.
    struct UavRoute {
        std::vector<Vec2> waypoints;
        std::vector<double> durations;  // the primitive path's own timing, when it has one
        bool global = false, has_braking = false;
        bool committed = false;  // the trajectory uav_trajectory gave goes on over unknown cells after its commit
        std::vector<std::pair<Vec2, Vec2>> primitives;  // the tree, for PlanDetail
    };

    /// m's view of the map after a frame with the belief's `changed` cells: the belief, or in a
    /// team of several UGVs the belief with the others' planning disks occupied, and then
    /// view_changed: the cells in which it may differ from m's last view (alone: `changed`).
    const BeliefMap& planning_view(Ground& m, const BeliefMap& belief, const std::vector<int>& changed, const std::vector<VehicleState>& vehicles,
                                   std::vector<int>& view_changed) const;
    const BeliefMap& view_of(const Ground& m, const BeliefMap& belief) const { return ground_.size() < 2 ? belief : m.view; }

    Decision decide_ugv(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, double now);
    UgvPlan ugv_field_plan(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, double now);
    /// m's planner on `map` from p, counted in the field statistics (field_iterations_, ...).
    UgvPlan solve_field(Ground& m, const BeliefMap& map, Vec2 p, const std::vector<std::uint8_t>* leave_out);
    /// The paper's planner with its fallbacks: the field, then (Selector::Behind) behind another
    /// UGV, then (Selector::View) a view; `selector` says which gave the plan, `promised` the
    /// view's cells.
    UgvPlan ugv_paper_plan(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, double now, Selector& selector,
                           std::vector<int>& promised);
    /// The targets of the UAVs in flight: the UGVs leave what lies within ugv.uav_claim_radius_m
    /// of them to the UAVs (frontier cells in the field, unknown cells in the views).
    std::vector<Vec2> flying_uav_targets(const std::vector<VehicleState>& state) const;
    const std::vector<int>& frontier_owners(const BeliefMap& belief, const std::vector<VehicleState>& state);
    /// Selector::Behind: the field on the shared belief (the other UGVs not in the way), its
    /// path cut where it enters another UGV's disk in this one's view. Empty when the field on
    /// the belief reaches no frontier either, or the cut path is shorter than kMinBehindPath.
    UgvPlan ugv_behind_plan(const BeliefMap& belief, Ground& m, const VehicleState& ugv);
    UgvPlan ugv_view_plan(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, std::vector<int>& promised);
    bool ugv_trajectory_safe(const BeliefMap& belief, const Ground& m, const VehicleState& ugv, double now) const;
    void give_up_reached_target(const BeliefMap& belief, const VehicleState& ugv, Intent& me);

    Decision decide_uav(const BeliefMap& belief, Aerial& m, const std::vector<VehicleState>& state, double now);
    /// Whether UAV m plans at `now` (periodically while it flies; at rest, once its retry time after a failure has come).
    bool uav_plan_due(const Aerial& m, const VehicleState& uav, double now) const;
    /// What the UAV planner takes besides the belief: the cells whose gain is left to others and
    /// the per-cell gain weights (nullptr: none).
    struct UavGainInputs {
        const std::vector<std::uint8_t>* left = nullptr;
        const std::vector<float>* weights = nullptr;
    };
    UavRoute uav_paper_route(const BeliefMap& belief, Aerial& m, const VehicleState& uav, const UavGainInputs& in, UavTargets targets);
    UavRoute uav_nearest_route(const BeliefMap& belief, const Aerial& m, const VehicleState& uav) const;
    /// left_to_others_ within window: the cells nearer to another UAV than to m (team.uav_partition).
    void leave_cells_nearer_other_uavs(const GridGeometry& g, const Aerial& m, const std::vector<VehicleState>& state, const GridBox& window);
    /// The cells whose gain the UAV leaves to others, valid inside `window` (UavPlanner::window,
    /// the cells its plan reads; the cost is the window's area, not the map's). partition: with
    /// team.uav_partition's Voronoi cells of the other UAVs (the caller checks that there are some).
    const std::vector<std::uint8_t>* cells_left_to_others(const BeliefMap& belief, const Aerial& m, const std::vector<VehicleState>& state, double now,
                                                          bool partition, const GridBox& window);
    /// The far-from-UGV weights (nullptr: off). The cost of these two is the cells whose weight
    /// is not the default (near a UGV, frontier B, missed), not the map's area.
    SparseWeights* far_from_ugv_gains(const BeliefMap& belief, const std::vector<VehicleState>& state);
    /// weights (nullptr: all 1) times 1 / (1 + kMissDiscount x the cell's full misses), in place,
    /// or weights when no cell was missed.
    const std::vector<float>* discounted_by_misses(SparseWeights* weights);
    /// How a trajectory t of m lies over the map: over flyable cells all along, or (may_commit,
    /// the commit rule of UavConfig::commit_s) going on over unknown cells after its commit:
    /// its first commit_s + kCommitLate_s over flyable cells, a stop from every state of
    /// [commit_s, commit_s + kCommitLate_s] too, the rest over flyable or unknown cells.
    enum class UavTrajectoryOver { Neither, Flyable, Committable };
    UavTrajectoryOver uav_trajectory_over(const BeliefMap& belief, const Aerial& m, const PiecewisePolynomial& t, bool may_commit) const;
    std::optional<PiecewisePolynomial> uav_trajectory(const BeliefMap& belief, const Aerial& m, const VehicleState& uav, UavRoute& route) const;
    std::vector<Vec2> ugv_preview_poses(const VehicleState& ugv, double now) const;

    std::vector<VehicleKind> team_;
    CoordinatorParams c_;
    FrontierMap frontiers_;
    std::vector<Ground> ground_;
    std::vector<Aerial> aerial_;
    /// team.parallel_planning: the second thread of the planning calls (one at a time): the
    /// UAVs' halves, the UGVs' second field subtree and second trajectory axis.
    std::unique_ptr<WorkerThread> worker_;
    std::vector<Intent> intent_;
    std::vector<int> footprint_;
    std::vector<std::uint16_t> camera_misses_;
    std::vector<std::uint8_t> raised_;          // cells missed while unknown, expected to be obstacle tops (uav.raise_missed_tops)
    bool any_raised_ = false;
    std::vector<std::uint8_t> hopeless_;
    std::vector<std::uint8_t> ugv_ignored_;
    std::vector<float> ugv_view_missed_from_;   // per unknown cell a UGV's view promised and did not see: the least distance it was missed from [m]
    std::vector<std::uint8_t> view_left_out_;    // scratch of ugv_view_plan: the UAVs' claims on unknown cells, zero between calls
    std::vector<int> view_changed_;              // scratch of observe: the cells of a UGV's view that changed
    std::vector<std::uint8_t> passable_;        // per view plan: the UGV's configuration space
    std::vector<int> owner_;                    // per UGV plan (team.ugv_partition): the nearest UGV of each free cell
    std::vector<std::uint8_t> ugv_claimed_;     // ugv_ignored_ plus the others' claims, per plan
    std::vector<std::uint8_t> reached_;         // per UAV plan: a UGV's traversable component
    std::vector<int> fill_stack_;               // span_fill's seeds
    SparseWeights ones_;                        // discounted_by_misses without far weights: 1 but at missed cells
    std::vector<int> missed_;                   // the cells with camera_misses_ above 0, in the order of their first miss
    std::vector<SparseWeights> ugv_far_;        // far_from_ugv_weights of each UGV, per UAV plan
    SparseWeights far_weights_;                 // their minimum (several UGVs), per UAV plan
    std::vector<std::uint8_t> left_to_others_;  // per UAV plan: cells whose gain is left to others
    double field_iterations_ = 0, field_cg_iterations_ = 0, field_solves_ = 0;
    double stalled_since_ = -1;
};

}  // namespace coex
