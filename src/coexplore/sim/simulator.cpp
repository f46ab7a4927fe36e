#include "coexplore/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/map/inflation.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/sensing/laser_preview.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sensing/surface_heights.hpp"
#include "coexplore/sim/far_from_ugv.hpp"
#include "coexplore/sim/nearest_frontier.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/minimum_jerk.hpp"
#include "coexplore/uav/uav_planner.hpp"
#include "coexplore/ugv/ugv_planner.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

TeamMode parse_team_mode(const std::string& s) {
    if (s == "collab") return TeamMode::Collab;
    if (s == "ugv") return TeamMode::UgvOnly;
    if (s == "uav") return TeamMode::UavOnly;
    throw InputError("--mode", 0, "expected collab, ugv or uav, got '" + s + "'");
}

PlannerKind parse_planner_kind(const std::string& s) {
    if (s == "paper") return PlannerKind::Paper;
    if (s == "nearest") return PlannerKind::Nearest;
    throw InputError("--planner", 0, "expected paper or nearest, got '" + s + "'");
}

const char* to_string(TeamMode m) { return m == TeamMode::Collab ? "collab" : (m == TeamMode::UgvOnly ? "ugv" : "uav"); }
const char* to_string(PlannerKind p) { return p == PlannerKind::Paper ? "paper" : "nearest"; }

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A vehicle moving along its current trajectory; at rest where it has none.
struct MovingVehicle {
    Vec2 p{}, v{}, a{};
    PiecewisePolynomial trajectory;
    bool moving = false;
    double trajectory_start_s = 0;
    double last_plan_s = -1e9;
    double next_attempt_s = 0;  // after a failed plan, wait before the next try
    Vec2 target{};
    bool has_target = false;
    bool global_target = false;  // UAV: heading to a target of the global selector

    void follow(PiecewisePolynomial t, double now) {
        trajectory = std::move(t);
        trajectory_start_s = now;
        moving = true;
    }
    void advance(double now) {
        if (!moving) return;
        const double s = now - trajectory_start_s;
        if (s >= trajectory.duration()) {
            p = trajectory.evaluate(trajectory.duration());
            v = a = {};
            moving = false;
            return;
        }
        p = trajectory.evaluate(s);
        v = trajectory.evaluate(s, 1);
        a = trajectory.evaluate(s, 2);
    }
    void stop() {
        moving = false;
        v = a = {};
    }
    double remaining_s(double now) const { return moving ? trajectory.duration() - (now - trajectory_start_s) : 0.0; }
};

// The body disk of radius r against the obstacle cells of the ground truth (and the border).
bool ugv_collides(const World& w, Vec2 p, double r) {
    const GridGeometry& g = w.geometry();
    if (p.x - r < g.origin_x_m || p.y - r < g.origin_y_m || p.x + r > g.origin_x_m + g.width_m() || p.y + r > g.origin_y_m + g.height_m())
        return true;
    const Cell lo = g.cell_at({p.x - r, p.y - r}), hi = g.cell_at({p.x + r, p.y + r});
    for (int y = std::max(0, lo.y); y <= std::min(g.height - 1, hi.y); ++y)
        for (int x = std::max(0, lo.x); x <= std::min(g.width - 1, hi.x); ++x) {
            const int i = g.index(x, y);
            if (w.is_free(i)) continue;
            const double x0 = g.origin_x_m + x * g.resolution_m, y0 = g.origin_y_m + y * g.resolution_m;
            const double dx = std::max({x0 - p.x, 0.0, p.x - (x0 + g.resolution_m)});
            const double dy = std::max({y0 - p.y, 0.0, p.y - (y0 + g.resolution_m)});
            if (dx * dx + dy * dy < r * r - 1e-12) return true;
        }
    return false;
}

// The polyline with a waypoint at least every metre of each leg: one quintic over a long straight
// leg would peak at 1.875 times its mean speed, so the time scaling would fly it at about half
// the speed limit.
std::vector<Vec2> every_metre(const std::vector<Vec2>& route) {
    std::vector<Vec2> out;
    if (route.empty()) return out;
    out.push_back(route[0]);
    for (std::size_t k = 1; k < route.size(); ++k) {
        const Vec2 a = route[k - 1], b = route[k];
        const int pieces = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 1.0)));
        for (int m = 1; m <= pieces; ++m) out.push_back({a.x + (b.x - a.x) * m / pieces, a.y + (b.y - a.y) * m / pieces});
    }
    return out;
}

bool uav_collides(const World& w, Vec2 p, double altitude) {
    const GridGeometry& g = w.geometry();
    const Cell c = g.cell_at(p);
    if (!g.contains(c)) return true;
    const int i = g.index(c);
    return w.is_obstacle(i) && w.height_m(i) >= altitude;
}

class Exploration {
public:
    Exploration(const World& world, const RunOptions& o)
        : world_(world),
          o_(o),
          c_(o.config),
          belief_(BeliefMap::for_world(world)),
          laser_(LaserParams{c_.ugv.laser_range_m, c_.ugv.laser_resolution_deg}),
          camera_(CameraParams{c_.uav.altitude_m, c_.uav.fov_x_deg, c_.uav.fov_y_deg}),
          ugv_planner_(ugv_params()),
          uav_planner_(uav_params()),
          counted_(static_cast<std::size_t>(world.geometry().size()), 0),
          camera_misses_(static_cast<std::size_t>(world.geometry().size()), 0),
          hopeless_(static_cast<std::size_t>(world.geometry().size()), 0),
          ugv_ignored_(static_cast<std::size_t>(world.geometry().size()), 0) {
        validate(c_, "configuration");
        explorable_ = world.explorable_count();
        result_.world = world.name();
        result_.ugv.active = o.mode != TeamMode::UavOnly;
        result_.uav.active = o.mode != TeamMode::UgvOnly;
        ugv_.p = o.ugv_start.value_or(world.start());
        uav_.p = o.uav_start.value_or(ugv_.p);
        auto xy = [](Vec2 p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; };
        if (result_.ugv.active && ugv_collides(world, ugv_.p, c_.ugv.radius_m))
            throw InputError(o.ugv_start ? "--ugv-start" : "world", 0,
                             "the UGV's start " + xy(ugv_.p) + " leaves no room for its body (radius " + std::to_string(c_.ugv.radius_m) +
                                 " m): an obstacle, an unknown cell of the map or the map's edge is too close");
        if (result_.uav.active && uav_collides(world, uav_.p, c_.uav.altitude_m))
            throw InputError(o.uav_start ? "--uav-start" : "world", 0,
                             "the UAV's start " + xy(uav_.p) + " is outside the map or in an obstacle taller than its altitude");
        result_.ugv_start = ugv_.p;
        result_.uav_start = uav_.p;
        frontiers_.recompute(belief_);
    }

    RunResult run() {
        const double dt = c_.sim.time_step_s;
        const int sensor_every = std::max(1, static_cast<int>(std::lround(1.0 / (c_.sim.sensor_rate_hz * dt))));
        const int track_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
        int step = 0;
        double t = 0;
        bool ugv_in_contact = false, uav_in_contact = false;
        for (;; ++step) {
            t = step * dt;
            if (step % sensor_every == 0) {
                sense(t);
                const double progress = known_ / explorable_;
                if (o_.on_progress) o_.on_progress(t, progress);
                if (!result_.t95_s && progress >= 0.95) result_.t95_s = t;
                if (progress >= c_.sim.stop_progress - 1e-12) {
                    result_.end_reason = "stop_progress reached";
                    break;
                }
                if (frontiers_.cells().empty()) {
                    result_.end_reason = "no frontier left";
                    break;
                }
                if (idle(ugv_, result_.ugv) && idle(uav_, result_.uav) && t > 1.0 && stalled_since_ >= 0 && t - stalled_since_ > 10.0) {
                    result_.end_reason = "no frontier reachable by any vehicle";
                    break;
                }
                if (result_.ugv.active) plan_ugv_if_needed(t);
                if (result_.uav.active) plan_uav_if_needed(t);
            }
            if (t >= c_.sim.time_limit_s - 1e-9) {
                result_.end_reason = "time limit";
                break;
            }
            // Advance to the next step and check it against the ground truth.
            const double next = (step + 1) * dt;
            for (auto [vehicle, log, is_ugv] : {std::tuple{&ugv_, &result_.ugv, true}, std::tuple{&uav_, &result_.uav, false}}) {
                if (!log->active) continue;
                const Vec2 before = vehicle->p;
                vehicle->advance(next);
                log->path_length_m += std::hypot(vehicle->p.x - before.x, vehicle->p.y - before.y);
                const bool contact = is_ugv ? ugv_collides(world_, vehicle->p, c_.ugv.radius_m) : uav_collides(world_, vehicle->p, c_.uav.altitude_m);
                bool& in_contact = is_ugv ? ugv_in_contact : uav_in_contact;
                if (contact && !in_contact) result_.collisions.push_back({next, is_ugv ? "ugv" : "uav", vehicle->p});
                in_contact = contact;
                if ((step + 1) % track_every == 0) log->track.push_back(vehicle->p);
            }
        }
        result_.sim_time_s = t;
        result_.final_progress = known_ / explorable_;
        result_.field_iterations_mean = field_solves_ > 0 ? field_iterations_ / field_solves_ : 0.0;
        result_.field_cg_iterations_mean = field_solves_ > 0 ? field_cg_iterations_ / field_solves_ : 0.0;
        result_.final_belief = belief_;
        return std::move(result_);
    }

private:
    UgvPlannerParams ugv_params() const {
        UgvPlannerParams p;
        p.radius_m = c_.ugv.planning_radius_m();
        p.solver = parse_field_solver(c_.ugv.field_solver);
        return p;
    }
    UavPlannerParams uav_params() const {
        UavPlannerParams p;
        p.altitude_m = c_.uav.altitude_m;
        p.max_speed_mps = c_.uav.max_speed_mps;
        p.max_accel_mps2 = c_.uav.max_accel_mps2;
        p.tau_s = c_.uav.primitive_duration_s;
        p.r_accel = c_.uav.accel_weight;
        p.rho = c_.uav.time_weight;
        p.w_a = c_.uav.weight_frontier_a;
        p.w_b = c_.uav.weight_frontier_b;
        p.w_u = c_.uav.weight_unknown;
        p.airspace_free = world_.airspace_free();
        p.camera = CameraParams{c_.uav.altitude_m, c_.uav.fov_x_deg, c_.uav.fov_y_deg};
        p.ugv_claim_radius_m = c_.uav.ugv_claim_radius_m;
        p.claim_unknown = true;
        p.global_rate_factor = c_.uav.global_rate_factor;
        p.region_rate_targets = c_.team.region_rate_targets && o_.mode == TeamMode::Collab;
        p.unseen_obstacle_height_m = c_.uav.height_aware_prediction ? c_.uav.unseen_obstacle_height_m : -1.0;
        return p;
    }

    static bool idle(const MovingVehicle& v, const VehicleLog& log) { return !log.active || !v.moving; }

    void integrate(const Observation& obs, Observer who) {
        const std::vector<int> changed = belief_.integrate(obs, who);
        for (int i : changed) {
            if (counted_[i] || !belief_.is_known(i)) continue;
            counted_[i] = 1;
            ++known_;
            (belief_.first_observer(i) == Observer::Ugv ? known_ugv_ : known_uav_) += 1;
        }
        changed_.insert(changed_.end(), changed.begin(), changed.end());
    }

    void sense(double now) {
        changed_.clear();
        if (result_.ugv.active) integrate(laser_.scan(world_, ugv_.p), Observer::Ugv);
        if (result_.uav.active) {
            integrate(camera_.capture(world_, uav_.p), Observer::Uav);
            // Unknown cells that stayed unknown under the camera's footprint were occluded (with
            // height_aware_prediction: only where their expected surface was in view).
            const GridGeometry& g = belief_.geometry();
            const auto unseen = static_cast<float>(c_.uav.unseen_obstacle_height_m);
            camera_.footprint_cells(g, uav_.p, footprint_);
            for (int i : footprint_) {
                if (belief_.state(i) != CellState::Unknown) continue;
                if (c_.uav.height_aware_prediction && !camera_.predicted_in_view(uav_.p, g.center(i), expected_surface_height(belief_, i, unseen)))
                    continue;
                if (++camera_misses_[i] >= kHopelessAfter) hopeless_[i] = 1;
            }
        }
        frontiers_.update(belief_, changed_);
        if (result_.ugv.active) ugv_planner_.update_configuration_space(belief_);
        result_.progress.push_back({now, known_ / explorable_, known_ugv_ / explorable_, known_uav_ / explorable_});
        const bool both_idle = idle(ugv_, result_.ugv) && idle(uav_, result_.uav);
        if (!both_idle) stalled_since_ = -1;
        else if (stalled_since_ < 0) stalled_since_ = now;
    }

    // --- UGV ---------------------------------------------------------------------------------
    bool ugv_trajectory_safe(double now) const {
        if (!ugv_.moving) return true;
        const GridGeometry& g = belief_.geometry();
        // The cell the trajectory starts in is exempt: a UGV that finds itself within the
        // safety margin of an obstacle seen late plans its way out of it (UgvPlanner::plan_along).
        const Cell start = g.cell_at(ugv_.trajectory.evaluate(0.0));
        for (double s = now - ugv_.trajectory_start_s; s < ugv_.trajectory.duration(); s += 0.1) {
            const Cell c = g.cell_at(ugv_.trajectory.evaluate(s));
            if (c == start) continue;
            if (!g.contains(c) || !ugv_planner_.traversable(g.index(c))) return false;
        }
        return true;
    }

    void plan_ugv_if_needed(double now) {
        const GridGeometry& g = belief_.geometry();
        // Arrived, and the target is still a frontier: the laser cannot resolve it from where the
        // UGV can stand. Give up on the frontier cells around it.
        if (!ugv_.moving && ugv_.has_target && std::hypot(ugv_.p.x - ugv_.target.x, ugv_.p.y - ugv_.target.y) < 0.3 &&
            frontiers_.type(g.index(g.cell_at(ugv_.target))) == FrontierType::A) {
            for (int i : frontiers_.cells()) {
                const Vec2 c = g.center(i);
                if (std::hypot(c.x - ugv_.target.x, c.y - ugv_.target.y) <= 0.5) ugv_ignored_[i] = 1;
            }
            ugv_.has_target = false;
        }
        const bool target_lost = ugv_.moving && frontiers_.type(g.index(g.cell_at(ugv_.target))) != FrontierType::A;
        const bool unsafe = !ugv_trajectory_safe(now);
        const bool periodic = now - ugv_.last_plan_s >= c_.ugv.replan_period_s;
        if (!(unsafe || target_lost || !ugv_.moving || periodic)) return;
        if (!ugv_.moving && now < ugv_.next_attempt_s) return;
        if (!unsafe && now - ugv_.last_plan_s < kMinReplanInterval) return;
        const auto t0 = std::chrono::steady_clock::now();
        UgvPlan plan;
        if (o_.planner == PlannerKind::Paper) {
            // The UAV's claim: frontier-A cells near where it is flying to are left to it (its
            // camera will resolve them first), unless that leaves the UGV without a frontier.
            const std::vector<std::uint8_t>* ignored = &ugv_ignored_;
            if (result_.uav.active && uav_.moving && c_.ugv.uav_claim_radius_m > 0) {
                ugv_claimed_ = ugv_ignored_;
                const double r = c_.ugv.uav_claim_radius_m;
                for (int i : frontiers_.cells()) {
                    const Vec2 c = g.center(i);
                    if (std::hypot(c.x - uav_.target.x, c.y - uav_.target.y) <= r) ugv_claimed_[i] = 1;
                }
                ignored = &ugv_claimed_;
            }
            if (o_.record_ugv_calls)
                o_.record_ugv_calls->add(now, ugv_.p, ugv_.v, ugv_.a, belief_, ugv_ignored_, ignored != &ugv_ignored_ ? ignored : nullptr);
            auto solve = [&](const std::vector<std::uint8_t>* leave_out) {
                plan = ugv_planner_.plan(belief_, frontiers_, ugv_.p, leave_out);
                field_iterations_ += plan.stats.field.iterations;
                field_cg_iterations_ += plan.stats.field.multigrid_iterations;
                ++field_solves_;
            };
            solve(ignored);
            if (!plan.reached_frontier && ignored != &ugv_ignored_) solve(&ugv_ignored_);
        } else {
            const Cell start = g.cell_at(ugv_.p);
            const std::vector<int> cells = nearest_frontier_path(
                g, g.index(start), [&](int i) { return ugv_planner_.traversable(i); },
                [&](int i) { return frontiers_.type(i) == FrontierType::A && !ugv_ignored_[i] && ugv_planner_.traversable(i); });
            if (cells.empty()) plan.failure = "no reachable frontier";
            else plan = ugv_planner_.plan_along(cells, ugv_.p);
        }
        ugv_.last_plan_s = now;
        std::optional<PiecewisePolynomial> trajectory;
        std::string failure = plan.failure;
        if (plan.reached_frontier && plan.corridor.empty()) failure = "no corridor along the path";
        if (plan.reached_frontier && !plan.corridor.empty()) {
            BernsteinParams bp;
            bp.max_speed_mps = c_.ugv.max_speed_mps;
            bp.max_accel_mps2 = c_.ugv.max_accel_mps2;
            bp.allocation_fraction = c_.ugv.allocation_fraction;
            bp.max_piece_duration_s = c_.ugv.max_piece_duration_s;
            const BernsteinResult r = plan_bernstein_trajectory(plan.corridor, ugv_.p, ugv_.v, ugv_.a, plan.path.back(), bp, &ugv_ladder_);
            if (r.ok) trajectory = r.trajectory;
            if (!r.ok) failure = "trajectory: " + r.failure.substr(0, r.failure.find(" for every") == std::string::npos ? r.failure.size() : r.failure.find(" for every"));
        }
        result_.ugv.planning.ms.push_back(ms_since(t0));
        ++result_.ugv.replans;
        PlanEvent event{now, "ugv", ugv_.p, o_.planner == PlannerKind::Paper ? "field" : "nearest", "failed",
                        plan.target, trajectory ? trajectory->duration() : 0.0, result_.ugv.planning.ms.back(), failure};
        if (!trajectory) {
            result_.plans.push_back(event);
            ++result_.ugv.failure_reasons[failure];
            ++result_.ugv.plan_failures;
            ugv_.next_attempt_s = now + kRetryAfterFailure;
            // A trajectory that is still safe is kept when only its target is lost and no new
            // plan came out (no QP solution from the current state in a narrow diagonal gap, say):
            // it still leads to where the frontier was, and stopping would cost a restart from
            // rest and kRetryAfterFailure of standing still.
            if (unsafe) {
                if (ugv_.moving) ++result_.ugv.emergency_stops;
                ugv_.stop();
            }
            return;
        }
        // Consistency: a periodic replan (the current trajectory is safe and its target still a
        // frontier) is accepted only when the new trajectory is clearly shorter than what remains
        // of the current one, whether it changes the target or only the way there: the descent
        // around an obstacle can flip sides from one replan to the next when both are nearly as
        // good, and following each flip turned the UGV back and forth.
        const bool keep = ugv_.moving && !unsafe && !target_lost && trajectory->duration() > 0.8 * ugv_.remaining_s(now);
        event.outcome = keep ? "kept" : "followed";
        result_.plans.push_back(event);
        if (keep) return;
        ugv_.target = plan.target;
        ugv_.has_target = true;
        ugv_.follow(*trajectory, now);
    }

    // --- UAV ---------------------------------------------------------------------------------
    /// Where the UGV will be each second along its trajectory over the next
    /// team.laser_preview_m at its top speed (held at the trajectory's end); none when it stands
    /// (what its laser sees from where it is, it has seen: a UGV stuck in a strip must not keep
    /// cells from the UAV).
    std::vector<Vec2> ugv_preview_poses(double now) const {
        std::vector<Vec2> poses;
        if (!ugv_.moving) return poses;
        const double horizon_s = c_.team.laser_preview_m / c_.ugv.max_speed_mps;
        for (double s = 1.0; s <= horizon_s + 1e-9; s += 1.0)
            poses.push_back(ugv_.trajectory.evaluate(std::min(now - ugv_.trajectory_start_s + s, ugv_.trajectory.duration())));
        return poses;
    }

    void plan_uav_if_needed(double now) {
        const bool periodic = now - uav_.last_plan_s >= c_.uav.replan_period_s;
        // Periodic replanning also during a flight to a global target: the UGV's laser may
        // resolve the target first, or gain may show up on the way.
        if (uav_.moving && !periodic) return;
        if (!uav_.moving && now < uav_.next_attempt_s) return;
        const GridGeometry& g = belief_.geometry();
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<Vec2> waypoints;
        std::vector<double> durations;  // the primitive path's own timing, when it has one
        bool global = false, has_braking = false;
        if (o_.planner == PlannerKind::Paper) {
            const Vec2* claim = (result_.ugv.active && ugv_.moving) ? &ugv_.target : nullptr;
            // Optional (team.ground_frontiers_to_ugv), the paper's division of labour: ground
            // frontiers the UGV can drive to are the UGV's; the UAV takes obstacle tops, unknown
            // space and the frontiers beyond its reach.
            const std::vector<std::uint8_t>* left_to_ugv = nullptr;
            const bool preview = result_.ugv.active && c_.team.laser_preview_m > 0;
            if (result_.ugv.active && (c_.team.ground_frontiers_to_ugv || preview)) {
                uav_left_to_ugv_.assign(static_cast<std::size_t>(g.size()), 0);
                if (c_.team.ground_frontiers_to_ugv) {
                    const Cell uc = g.cell_at(ugv_.p);
                    std::vector<std::uint8_t> drivable(static_cast<std::size_t>(g.size()), 0);
                    for (int i = 0; i < g.size(); ++i) drivable[i] = ugv_planner_.traversable(i) ? 1 : 0;
                    if (g.contains(uc)) {
                        drivable[g.index(uc)] = 1;
                        uav_left_to_ugv_ = flood_fill(g, drivable, g.index(uc));
                    }
                    // Cells the UGV has given up on (it arrived and its laser could not resolve
                    // them) go back to the UAV, else no one would take them.
                    for (int i = 0; i < g.size(); ++i)
                        if (frontiers_.type(i) != FrontierType::A || ugv_ignored_[i]) uav_left_to_ugv_[i] = 0;
                }
                if (preview)
                    preview_laser_view(belief_, ugv_preview_poses(now),
                                       LaserPreviewParams{c_.ugv.laser_range_m, kPreviewRays, c_.team.laser_preview_unknown_m}, uav_left_to_ugv_);
                left_to_ugv = &uav_left_to_ugv_;
            }
            const std::vector<float>* gain_weights = nullptr;
            if (result_.ugv.active && c_.team.far_from_ugv_gain > 0 && g.contains(g.cell_at(ugv_.p))) {
                uav_drivable_.assign(static_cast<std::size_t>(g.size()), 0);
                for (int i = 0; i < g.size(); ++i) {
                    const CellState st = belief_.state(i);
                    uav_drivable_[i] = st == CellState::Unknown || (st == CellState::Free && ugv_planner_.traversable(i));
                }
                far_from_ugv_weights(g, g.index(g.cell_at(ugv_.p)), uav_drivable_, frontiers_,
                                     FarFromUgvParams{c_.team.far_from_ugv_gain, c_.team.far_from_ugv_distance_m}, far_weights_);
                gain_weights = &far_weights_;
            }
            const UavPlan plan =
                uav_planner_.plan(belief_, frontiers_, UavState{uav_.p, uav_.v}, claim, &hopeless_, left_to_ugv, gain_weights);
            for (const TimedWaypoint& w : plan.path) waypoints.push_back(w.p);
            global = plan.selector == "global";
            if (!global && plan.best >= 0) {
                for (std::size_t k = 1; k < plan.path.size(); ++k) durations.push_back(plan.path[k].t - plan.path[k - 1].t);
                // The primitive ends moving; the trajectory must end at rest. A braking segment
                // beyond its end (at half the acceleration limit) keeps the primitive's speed
                // profile; replanning every period means the braking is rarely flown.
                const Vec2 v_end = plan.tree[plan.best].end.v;
                const double speed = std::hypot(v_end.x, v_end.y);
                if (speed > 0.05) {
                    const double brake = 0.5 * c_.uav.max_accel_mps2, d = speed * speed / (2 * brake);
                    waypoints.push_back({waypoints.back().x + v_end.x / speed * d, waypoints.back().y + v_end.y / speed * d});
                    durations.push_back(2 * d / speed);
                    has_braking = true;
                }
            }
        } else {
            const std::vector<int> cells = nearest_frontier_path(
                g, g.index(g.cell_at(uav_.p)), [&](int i) { return uav_planner_.flyable(belief_, i); },
                [&](int i) { return frontiers_.type(i) != FrontierType::None; });
            for (int i : cells) waypoints.push_back(g.center(i));
            if (!waypoints.empty()) waypoints.front() = uav_.p;
            global = true;
        }
        // Keep one waypoint about every metre of a long grid route (min-jerk through every cell
        // centre would be needlessly slow); the primitive path is kept as it is. Where the
        // smooth curve through the thinned route cuts a corner into no-fly cells (a narrow
        // passage between unknown cells of a map file), denser waypoints are tried below.
        const std::vector<Vec2> grid_route = global ? waypoints : std::vector<Vec2>{};
        const bool thin_route = waypoints.size() > 12;
        const std::vector<Vec2> route = thin_route ? waypoints : std::vector<Vec2>{};
        auto thinned = [&](double step_m) {
            std::vector<Vec2> thin{route.front()};
            double run = 0;
            for (std::size_t k = 1; k + 1 < route.size(); ++k) {
                run += std::hypot(route[k].x - route[k - 1].x, route[k].y - route[k - 1].y);
                if (run >= step_m) {
                    thin.push_back(route[k]);
                    run = 0;
                }
            }
            thin.push_back(route.back());
            return thin;
        };
        if (thin_route) {
            waypoints = thinned(1.0);
            durations.clear();
            has_braking = false;
        }
        // A straight global route gets a waypoint every metre (every_metre).
        if (global && waypoints.size() == 2) waypoints = every_metre(waypoints);
        std::optional<PiecewisePolynomial> trajectory;
        if (waypoints.size() >= 2) {
            MinimumJerkParams mp;
            mp.max_speed_mps = c_.uav.max_speed_mps;
            mp.max_accel_mps2 = c_.uav.max_accel_mps2;
            mp.allocation_fraction = c_.uav.allocation_fraction;
            const MinimumJerkResult r = plan_minimum_jerk(waypoints, uav_.v, uav_.a, mp, durations);
            if (r.ok && uav_trajectory_flyable(r.trajectory)) trajectory = r.trajectory;
            // The braking segment may leave the map or the flyable cells: then stop at the
            // primitive's end instead.
            if (!trajectory && has_braking && waypoints.size() >= 3) {
                waypoints.pop_back();
                durations.pop_back();
                const MinimumJerkResult s = plan_minimum_jerk(waypoints, uav_.v, uav_.a, mp, durations);
                if (s.ok && uav_trajectory_flyable(s.trajectory)) trajectory = s.trajectory;
            }
            for (const double step_m : {0.4, 0.0}) {
                if (trajectory || !thin_route) break;
                waypoints = thinned(step_m);
                const MinimumJerkResult s = plan_minimum_jerk(waypoints, uav_.v, uav_.a, mp);
                if (s.ok && uav_trajectory_flyable(s.trajectory)) trajectory = s.trajectory;
            }
            // A grid route of a few cells with a corner: the minimum-jerk curve through 0.1 m
            // pieces exceeds the limits even after the time scaling (seen on turtlebot3_world and
            // on every UAV start of the nearest-frontier baseline on fence). Then the route
            // pulled taut through flyable cells, and last its first straight leg alone: the UAV
            // replans at the corner.
            if (!trajectory && grid_route.size() >= 2) {
                const std::vector<Vec2> taut = shortcut_path(grid_route, [&](Vec2 a, Vec2 b) {
                    return segment_clear(g, a, b, [&](int k) { return uav_planner_.flyable(belief_, k); });
                });
                for (const std::vector<Vec2>& legs : {every_metre(taut), every_metre({taut[0], taut[1]})}) {
                    const MinimumJerkResult s = plan_minimum_jerk(legs, uav_.v, uav_.a, mp);
                    if (s.ok && uav_trajectory_flyable(s.trajectory)) {
                        trajectory = s.trajectory;
                        waypoints = legs;
                        break;
                    }
                }
            }
        }
        uav_.last_plan_s = now;
        result_.uav.planning.ms.push_back(ms_since(t0));
        ++result_.uav.replans;
        const std::string uav_failure = waypoints.size() < 2 ? "no target" : "trajectory not feasible or not flyable";
        PlanEvent event{now, "uav", uav_.p, o_.planner == PlannerKind::Paper ? (global ? "global" : "primitive") : "nearest", "failed",
                        waypoints.empty() ? uav_.p : waypoints.back(), trajectory ? trajectory->duration() : 0.0,
                        result_.uav.planning.ms.back(), trajectory ? "" : uav_failure};
        if (!trajectory) {
            result_.plans.push_back(event);
            ++result_.uav.failure_reasons[uav_failure];
            ++result_.uav.plan_failures;
            uav_.next_attempt_s = now + kRetryAfterFailure;
            return;
        }
        // Consistency: still heading for the same global target, keep the trajectory flown.
        const bool same_global = global && uav_.moving && uav_.global_target &&
                                 std::hypot(waypoints.back().x - uav_.target.x, waypoints.back().y - uav_.target.y) < 0.5;
        event.outcome = same_global ? "kept" : "followed";
        result_.plans.push_back(event);
        if (same_global) return;
        uav_.global_target = global;
        uav_.target = waypoints.back();
        uav_.follow(*trajectory, now);
    }

    bool uav_trajectory_flyable(const PiecewisePolynomial& t) const {
        const GridGeometry& g = belief_.geometry();
        for (double s = 0; s <= t.duration(); s += 0.05) {
            const Cell c = g.cell_at(t.evaluate(s));
            if (!g.contains(c) || !uav_planner_.flyable(belief_, g.index(c))) return false;
        }
        return true;
    }

    const World& world_;
    const RunOptions& o_;
    SimConfig c_;
    BeliefMap belief_;
    FrontierMap frontiers_;
    LaserScanner laser_;
    DepthCamera camera_;
    UgvPlanner ugv_planner_;
    BernsteinWarmStart ugv_ladder_;  // the UGV's last feasible stretch level
    UavPlanner uav_planner_;
    MovingVehicle ugv_, uav_;
    std::vector<std::uint8_t> counted_;
    std::vector<int> changed_;
    static constexpr int kHopelessAfter = 5;           // camera frames over an unknown cell before giving up on it
    static constexpr int kPreviewRays = 240;  // of the laser preview: 1.5 degrees apart
    static constexpr double kMinReplanInterval = 0.5;  // [s] between UGV replans unless unsafe
    static constexpr double kRetryAfterFailure = 2.0;  // [s] before a vehicle at rest tries again
    std::vector<int> footprint_;
    std::vector<std::uint16_t> camera_misses_;
    std::vector<std::uint8_t> hopeless_;
    std::vector<std::uint8_t> ugv_ignored_;
    std::vector<std::uint8_t> ugv_claimed_;  ///< ugv_ignored_ plus the UAV's claim, per plan
    std::vector<std::uint8_t> uav_drivable_;  ///< where the UGV may drive, unknown cells included, per UAV plan
    std::vector<float> far_weights_;          ///< far_from_ugv_weights, per UAV plan
    std::vector<std::uint8_t> uav_left_to_ugv_;  ///< frontier-A cells the UGV can drive to and its laser preview, per UAV plan
    double explorable_ = 1, known_ = 0, known_ugv_ = 0, known_uav_ = 0;
    double field_iterations_ = 0, field_cg_iterations_ = 0, field_solves_ = 0;
    double stalled_since_ = -1;
    RunResult result_;
};

}  // namespace

RunResult run_exploration(const World& world, const RunOptions& options) { return Exploration(world, options).run(); }

bool ugv_body_collides(const World& world, Vec2 p, double radius_m) { return ugv_collides(world, p, radius_m); }

}  // namespace coex
