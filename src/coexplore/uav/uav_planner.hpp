#pragma once
// The aerial planner of the paper's Sec. 3.2: a motion-primitive tree (Likhachev & Ferguson
// 2009) of the double integrator, each primitive scored by information gain along its path over
// its LQMT cost (Eqs. score, cost, UAV_info_gain), with the global frontier target selector as
// the fallback when no primitive scores above zero.
#include <string>
#include <vector>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/frontier/unknown_regions.hpp"
#include "coexplore/map/belief_map.hpp"
#include "coexplore/map/grid_dijkstra.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/uav/double_integrator.hpp"
#include "coexplore/util/worker_thread.hpp"
#include "coexplore/util/zeroed_array.hpp"

namespace coex {

struct UavPlannerParams {
    int accel_levels = 5;          ///< levels per axis, evenly spread over [-max_accel, max_accel]
    double max_accel_mps2 = 2.0;
    double tau_s = 1.0;            ///< duration of one primitive (the paper: 0.6 s)
    int depth = 2;                 ///< 5 x 5 levels, depth 2: at most 25 + 625 = 650 primitives
    double max_speed_mps = 1.4;    ///< per axis (with saturate_speed: of the speed, as the trajectory's limit)
    /// A primitive whose end speed exceeds the limit: false, trimmed (the paper's Fig. 3, per
    /// axis); true, its acceleration is changed to end at the nearest velocity within the
    /// speed limit (the projection of its end velocity onto the disc of max_speed_mps, which
    /// never needs more acceleration than the level it replaces), and a duplicate of a sibling
    /// is dropped. With 5 levels of 2 m/s^2 over 1 s the trimmed tree reaches 0 and 1 m/s per
    /// axis only; the saturated one reaches the limit.
    bool saturate_speed = true;
    double altitude_m = 2.0;
    double no_fly_margin_m = 0.2;  ///< obstacles taller than altitude - margin are no-fly
    bool airspace_free = false;    ///< fly over unknown cells (declared free airspace)
    /// > 0, without airspace_free: the tree's primitives may pass over unknown cells after the
    /// first commit_s seconds of the path, when a first primitive's first commit_s seconds and
    /// a stop from there at max_accel_mps2 (stop_flyable) stay over flyable cells. The caller
    /// replans within commit_s, when the camera has seen ahead (it sees a footprint's half
    /// extent ahead of the UAV), and brakes to that stop if the replan fails. 0: every
    /// primitive over flyable cells only, whose speed the short view ahead then caps (the
    /// whole path and the stop after it within a half footprint).
    double commit_s = 0.0;
    /// Eq. UAV_info_gain weights. The paper's w_U is 0.01; 0.15 gives faster teams and a faster
    /// UAV alone on all four environments over seeds 1-6 (docs/experiments.md).
    double w_a = 0.1, w_b = 0.89, w_u = 0.15;
    double r_accel = 0.05;         ///< R = r I in Eq. cost
    double rho = 1.0;              ///< time weight in Eq. cost
    int camera_samples = 2;        ///< camera poses sampled per primitive
    double ugv_claim_radius_m = 3.0;
    /// > 0: the global target also replaces the best primitive when its gain per second of
    /// flight at full speed exceeds this many times the primitive's score (0: the paper, global
    /// only when no primitive scores above zero).
    double global_rate_factor = 3.0;
    bool claim_unknown = true;   ///< the claim also covers unknown cells (the UGV's laser will see them)
    /// Where the global target goes, once global_rate_factor says to leave the primitives: true,
    /// to the unknown region (UnknownRegions) the UAV would clear at the highest rate, its gain
    /// over the flight to its best frontier cell plus the sweep of its area at the footprint's
    /// width and full speed, to that cell; false, to the frontier cell with the most footprint
    /// gain per metre (the paper). For the team: the UGV's laser clears small pockets on its
    /// way, and a large region far from it waits for the UGV otherwise.
    bool region_rate_targets = false;
    /// >= 0: predict what a pose sees with the cells' expected surface heights
    /// (expected_surface_heights, obstacles only the laser saw taken this tall): an obstacle top
    /// close below the camera is seen in a narrow strip only. < 0: the flat ground footprint.
    double unseen_obstacle_height_m = -1.0;
    /// Height of the top the planner expects at a cell flagged `raised` in plan() [m] (the team's
    /// uav.unseen_obstacle_height_m).
    double raised_top_m = 1.0;
    /// How the primitives' gains are summed over their flat footprints (not with
    /// unseen_obstacle_height_m >= 0): true, rectangle by rectangle, skipping the runs of cells
    /// the path saw before; false, cell by cell with a count of sightings (the reference the
    /// tests compare with). The same sums, bit for bit.
    bool rectangle_gains = true;
    CameraParams camera;
};

enum class TrimReason { None, Speed, LeavesMap, NoFly };

struct Primitive {
    int parent = -1;         ///< index of the parent primitive, -1 for the root
    int depth = 1;
    Vec2 accel{};
    UavState start, end;
    TrimReason trimmed = TrimReason::None;
    double info_gain = 0, cost = 0, score = 0;  ///< along the path from the UAV to this primitive
};

struct TimedWaypoint {
    double t = 0;
    Vec2 p{};
};

/// Which rule chose the plan's target (Sec. 3.2: the best primitive, or the global frontier target).
enum class UavSelector { None, Primitive, Global };
const char* to_string(UavSelector s);  ///< "", "primitive", "global"

/// Why the planner gave no path (UavPlan::failure).
enum class UavFailure {
    None,
    GlobalTargetUnreachable,  ///< the global target cannot be reached without entering no-fly cells
    NothingToExplore,         ///< no primitive scores above zero and no frontier is left
};
const char* to_string(UavFailure f);  ///< the message ("" for None)

/// Which targets plan() may choose: any (the paper's rule), or only a global frontier target (the
/// fallback when the best primitive's path gives no flyable trajectory).
enum class UavTargets { Any, GlobalOnly };

struct UavPlan {
    bool ok = false;
    UavFailure failure = UavFailure::None;
    UavSelector selector = UavSelector::None;
    std::vector<TimedWaypoint> path;
    Vec2 target{};
    double score = 0, info_gain = 0, cost = 0;
    int primitives = 0, trimmed = 0, best = -1;
    std::vector<Primitive> tree;
    double ms = 0;
};

class UavPlanner {
public:
    explicit UavPlanner(UavPlannerParams params = {});
    /// ugv_target: where the UGV is heading, when it is known (team mode). Frontier-A cells
    /// within ugv_claim_radius_m of it are left to the UGV: they count nothing for the UAV.
    /// hopeless: optional per-cell flags of unknown cells the camera has failed to observe
    /// though they lay in its footprint several times (occluded by tall obstacles): they give no
    /// gain, and neither does a frontier cell (A or B) whose unknown neighbours are all hopeless.
    /// left_to_ugv: optional per-cell flags of cells the team leaves to the UGV (frontier cells
    /// it can drive to, cells its laser is expected to see soon): they count nothing for the UAV.
    /// gain_weights: optional per-cell factors on the Eq. UAV_info_gain weights (the team's
    /// far_from_ugv_weights). targets: GlobalOnly scores the tree but takes no primitive.
    /// raised: optional per-cell flags of cells expected to be obstacle tops of
    /// raised_top_m (the camera missed them where the ground would have been in view): without
    /// height-aware prediction, they are predicted seen only within (altitude - raised_top_m)
    /// tan(fov / 2), by the primitives and by the global selector's hover footprints.
    UavPlan plan(const BeliefMap& belief, const FrontierMap& frontiers, const UavState& uav, const Vec2* ugv_target = nullptr,
                 const std::vector<std::uint8_t>* hopeless = nullptr, const std::vector<std::uint8_t>* left_to_ugv = nullptr,
                 const std::vector<float>* gain_weights = nullptr, UavTargets targets = UavTargets::Any,
                 const std::vector<std::uint8_t>* raised = nullptr);
    /// The cells plan() reads (its window): the known part of the map (BeliefMap::known_box) and
    /// the UAV's cell, grown by the reach of the primitive tree and a camera footprint's half
    /// extent, clipped to the map. Every frontier cell is known, so every footprint plan()
    /// scores lies inside, and plan()'s passes over the map cost the window's area, not the
    /// map's. The per-cell inputs of plan() (hopeless, left_to_ugv, gain_weights) are read only
    /// inside it. Unknown space beyond it enters only the unknown regions of
    /// region_rate_targets, each counted up to the window's edge (UnknownRegions::label).
    GridBox window(const BeliefMap& belief, const UavState& uav) const;
    /// The cells of `belief` that changed since the last call (BeliefMap::integrate's lists):
    /// the flyable component of the global selector is then kept between plans and grown from
    /// them, instead of filled anew (the same cells either way). Once called, it must see every
    /// change before the next plan; a plan whose belief changed otherwise (BeliefMap::revision)
    /// fills anew.
    void note_changes(const BeliefMap& belief, const std::vector<int>& changed);
    /// A second thread for plan()'s independent halves (nullptr: none, the default): the global
    /// selector's tables are built on it while the primitives are scored. The same plans either
    /// way; the worker must outlive the planner's use of it and run nothing else meanwhile.
    void use_worker(WorkerThread* worker) { worker_ = worker; }
    /// Whether the last plan's global selector could reach cell i (its flyable component; false
    /// outside that plan's window or when the plan did not need it).
    bool reached(int i) const { return reach_valid_ && i >= 0 && i < static_cast<int>(reach_.size()) && reach_[i]; }
    /// Whether the UAV may fly over cell i.
    bool flyable(const BeliefMap& belief, int i) const;
    /// Whether it may plan to fly over cell i once it will have seen it (commit_s): flyable, or
    /// unknown.
    bool flyable_once_seen(const BeliefMap& belief, int i) const;
    /// Whether a straight stop from s at a constant deceleration of decel_mps2 (along -v, over
    /// |v|^2 / (2 decel)) stays over flyable cells of the map.
    bool stop_flyable(const BeliefMap& belief, const UavState& s, double decel_mps2) const;
    /// Weight of one cell in Eq. UAV_info_gain.
    double cell_gain(const BeliefMap& belief, const FrontierMap& frontiers, int i) const;
    const UavPlannerParams& params() const { return params_; }

private:
    /// flyable() of a cell in state s with the height h (height_m) seen there.
    bool flyable_cell(CellState s, float h) const;
    /// Summed-area counts over a window of the cells that are not flyable once seen: a box of
    /// cells without any needs no look at each (segment_flyable).
    struct BlockedCounts {
        const int* table = nullptr;  ///< entry (y - w.y0) W + x - w.x0 (W = w.x1 - w.x0 + 1): cells [w.x0, x) x [w.y0, y)
        GridBox w;
        /// Whether cells [x0, x1] x [y0, y1] all lie in the window and none is counted.
        bool clear(int x0, int x1, int y0, int y1) const;
    };
    /// Whether the primitive from s at a over [t0, t1] stays over flyable cells (once_seen:
    /// flyable_once_seen cells). With `blocked`, a path whose bounding box (a cell wider on each
    /// side) holds no cell that fails the check passes without its samples (the same answer).
    bool segment_flyable(const BeliefMap& belief, const UavState& s, Vec2 a, double t0, double t1, bool once_seen = false,
                         const BlockedCounts* blocked = nullptr) const;
    /// Whether a primitive of the tree (its start s, acceleration a, depth) is kept: the whole
    /// of it over flyable cells, or with commit_s the rule of UavPlannerParams::commit_s.
    bool primitive_flyable(const BeliefMap& belief, const UavState& s, Vec2 a, int depth, const BlockedCounts* blocked = nullptr) const;
    /// The acceleration level a from velocity v0 with saturate_speed: unchanged when the end
    /// speed is within the limit, else the one ending at the limit nearest v0 + a tau.
    Vec2 saturated(Vec2 v0, Vec2 a) const;
    std::vector<Vec2> grid_route(const BeliefMap& belief, Vec2 from, Vec2 to);
    /// The cells grid_route can reach from `from` (the same graph: 8-connected over flyable
    /// cells, no corner cut) without leaving the window, as flags in reach_ (valid inside it).
    void flood_flyable(const BeliefMap& belief, Vec2 from, const GridBox& window);

    UavPlannerParams params_;
    DepthCamera camera_;
    WorkerThread* worker_ = nullptr;
    // The per-cell arrays are ZeroedArrays (util/zeroed_array.hpp): made at the first plan, they
    // cost only the pages of the windows the plans read, not the whole map.
    ZeroedArray<int> seen_count_;
    std::vector<int> footprint_;
    ZeroedArray<double> gain_;
    /// Bit i % 64 of word i / 64: gain_[i] != 0 (valid in the plan's window). The runs of the
    /// primitives' footprints add only these cells: adding +0.0 changes no sum, so the sums are
    /// the same, bit for bit, and most cells of the explored part gain nothing.
    ZeroedArray<std::uint64_t> gain_nonzero_;
    ZeroedArray<double> gain_sum_;  ///< summed-area table of gain_ for the global selector (without the raised cells)
    ZeroedArray<double> raised_sum_;  ///< the same of the raised cells' gains
    std::vector<int> raised_count_;   ///< summed-area counts of the raised cells over the window
    std::vector<int> blocked_count_;  ///< BlockedCounts::table of the plan's window
    std::vector<int> nonzero_count_;  ///< summed-area counts of the cells of nonzero gain over the window
    ZeroedArray<std::uint64_t> raised_bits_;  ///< bit i % 64 of word i / 64: cell i raised (valid in the plan's window)
    UnknownRegions regions_;        ///< with region_rate_targets
    ZeroedArray<float> surface_m_;  ///< expected surface heights, when predicted with them
    ZeroedArray<std::uint8_t> reach_;  ///< flood_flyable: the global targets grid_route can reach (valid in reach_window_)
    std::vector<int> fill_stack_;  ///< flood_flyable: span_fill's seeds
    // The component kept between plans (note_changes).
    bool reach_valid_ = false;
    const BeliefMap* reach_belief_ = nullptr;
    std::uint64_t reach_revision_ = 0;  ///< the belief's revision that reach_ and pending_ account for
    GridBox reach_window_;
    int reach_start_ = -1;
    bool reach_start_flyable_ = false;
    std::vector<int> pending_;  ///< cells noted as changed since the last fill and flyable then
    GridDijkstra route_search_;     ///< grid_route's search, its arrays reused
    ZeroedArray<std::uint8_t> claim_;  ///< mark_claim of the plan's ugv_target (valid in the plan's window)
};

}  // namespace coex
