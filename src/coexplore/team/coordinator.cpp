#include "coexplore/team/coordinator.hpp"

#include "coexplore/map/claim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "coexplore/map/box_fill.hpp"
#include "coexplore/map/inflation.hpp"
#include "coexplore/map/span_fill.hpp"
#include "coexplore/sensing/grid_ray.hpp"
#include "coexplore/sensing/laser_preview.hpp"
#include "coexplore/sensing/surface_heights.hpp"
#include "coexplore/team/far_from_ugv.hpp"
#include "coexplore/team/nearest_frontier.hpp"
#include "coexplore/team/view_fallback.hpp"
#include "coexplore/team/planner_params.hpp"
#include "coexplore/traj/minimum_jerk.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/stopwatch.hpp"

namespace coex {

namespace {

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

// The route with one waypoint about every step_m (its ends always kept).
std::vector<Vec2> thinned(const std::vector<Vec2>& route, double step_m) {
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
}

double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool has(const std::vector<VehicleKind>& team, VehicleKind kind) { return std::find(team.begin(), team.end(), kind) != team.end(); }

}  // namespace

Coordinator::Coordinator(const BeliefMap& belief, std::vector<VehicleKind> team, const CoordinatorParams& params)
    : team_(std::move(team)), c_(params), intent_(team_.size()) {
    const bool both_kinds = has(team_, VehicleKind::Ground) && has(team_, VehicleKind::Aerial);
    for (int k = 0; k < static_cast<int>(team_.size()); ++k) {
        if (team_[k] == VehicleKind::Ground) {
            ground_.push_back(Ground{k, UgvPlanner(ugv_planner_params(c_.ugv)), {}, {}, {}, false, {}, {}});
        } else {
            const UavConfig u = aerial_config(c_.uav, c_.team, static_cast<int>(aerial_.size()));
            aerial_.push_back(Aerial{k, u, UavPlanner(uav_planner_params(u, c_.team, both_kinds, c_.airspace_free)),
                                     DepthCamera(CameraParams{u.altitude_m, u.fov_x_deg, u.fov_y_deg})});
        }
    }
    // A UGV's trajectory solves its two axes at once; only the paper's UAV planner splits its
    // call (the nearest-frontier baseline's is one search).
    if (c_.team.parallel_planning && (!ground_.empty() || (!aerial_.empty() && c_.planner == PlannerKind::Paper))) {
        worker_ = std::make_unique<WorkerThread>();
        for (Ground& m : ground_) m.planner.use_worker(worker_.get());
        if (c_.planner == PlannerKind::Paper)
            for (Aerial& m : aerial_) m.planner.use_worker(worker_.get());
    }
    const auto n = static_cast<std::size_t>(belief.geometry().size());
    camera_misses_.assign(n, 0);
    hopeless_.assign(n, 0);
    raised_.assign(n, 0);
    ugv_view_missed_from_.assign(n, std::numeric_limits<float>::infinity());
    ugv_ignored_.assign(n, 0);
    frontiers_.recompute(belief);
}

const BeliefMap& Coordinator::planning_view(Ground& m, const BeliefMap& belief, const std::vector<int>& changed,
                                            const std::vector<VehicleState>& vehicles, std::vector<int>& view_changed) const {
    if (ground_.size() < 2) return belief;
    // The other UGVs' planning disks are obstacles: inflated by this UGV's planning radius, the
    // two keep the sum of their planning radii apart. The view differs from its last one in the
    // belief's changes and in the cells of the disks then and now.
    view_changed = changed;
    view_changed.insert(view_changed.end(), m.disk_cells.begin(), m.disk_cells.end());
    m.disk_cells.clear();
    m.view = belief;
    const GridGeometry& g = belief.geometry();
    const std::vector<Cell> disk = disk_offsets(c_.ugv.planning_radius_m(), g.resolution_m);
    for (const Ground& other : ground_) {
        if (other.index == m.index) continue;
        const Cell c = g.cell_at(vehicles[other.index].p);
        for (const Cell& d : disk)
            if (g.contains(c.x + d.x, c.y + d.y)) {
                const int i = g.index(c.x + d.x, c.y + d.y);
                m.view.set(i, CellState::Occupied);
                m.disk_cells.push_back(i);
            }
    }
    view_changed.insert(view_changed.end(), m.disk_cells.begin(), m.disk_cells.end());
    return m.view;
}


void Coordinator::observe(const BeliefMap& belief, const std::vector<int>& changed, const std::vector<VehicleState>& vehicles, double now) {
    require(vehicles.size() == team_.size(), "Coordinator::observe: one state per vehicle of the team");
    // A UAV plans in this frame's decide(): the worker is woken now, so that it is running by
    // the time the plan hands it work (WorkerThread::wake; a hint only).
    if (worker_ && c_.planner == PlannerKind::Paper)
        for (const Aerial& m : aerial_)
            if (uav_plan_due(m, vehicles[m.index], now)) {
                worker_->wake();
                break;
            }
    const GridGeometry& g = belief.geometry();
    for (const Aerial& m : aerial_) {
        // Unknown cells that stayed unknown under the camera's footprint were occluded, where
        // their expected surface was in view (sensing/surface_heights.hpp): a top z below the
        // camera is seen only within (altitude - z) tan(fov / 2), so a flat footprint's miss
        // beside a seen obstacle is no evidence (the inside of a box beside the UAV). A miss that
        // a known obstacle on the line of sight explains (a cell behind a wall, seen from its
        // other side) weighs 1 / kOccludedMissWeight: the cell may be seen from elsewhere, yet a
        // cell hidden from every pose must be given up in the end.
        const Vec2 p = vehicles[m.index].p;
        const double h = m.config.altitude_m;
        const auto unseen = static_cast<float>(m.config.unseen_obstacle_height_m);
        m.camera.footprint_cells(g, p, footprint_);
        for (int i : footprint_) {
            if (belief.state(i) != CellState::Unknown || hopeless_[i]) continue;
            const float z = expected_surface_height(belief, i, unseen);
            if (!m.camera.predicted_in_view(p, g.center(i), z)) continue;
            // A known obstacle (one seen only by the laser counts as `unseen` tall) explains it.
            const auto known_top = [&](int j) {
                if (belief.state(j) != CellState::Occupied) return -std::numeric_limits<double>::infinity();
                return static_cast<double>(belief.height_m(j) >= 0 ? belief.height_m(j) : unseen);
            };
            const bool occluded = sight_line_blocked(g, p, h, i, z, known_top);
            // A miss counts in full only where even an unseen top of `unseen` would have been in
            // view: farther out it may be such a top (a wall the camera has not yet been over,
            // seen only within (altitude - z) tan(fov / 2)), and it counts as an occluded one.
            const bool top_in_view = m.camera.predicted_in_view(p, g.center(i), std::max(z, unseen));
            // A miss where the ground was in view but an unseen top was not: the cell is expected to
            // be such a top (a wall's, seen only from nearer), which says nothing about whether it
            // can be seen; the planner now predicts it at that height (uav.raise_missed_tops).
            if (m.config.raise_missed_tops && !occluded && !top_in_view) {
                raised_[i] = 1;
                any_raised_ = true;
                continue;
            }
            // A cell expected at its neighbours' top that was in view may be floor between them,
            // which a known obstacle hid (uav.hidden_floor_misses_occluded): the miss says it is
            // no top there, not that it cannot be seen from nearer.
            const bool floor_hidden = m.config.hidden_floor_misses_occluded && z > 0 && !occluded && sight_line_blocked(g, p, h, i, 0.0, known_top);
            if (camera_misses_[i] == 0) missed_.push_back(i);
            camera_misses_[i] = static_cast<std::uint16_t>(camera_misses_[i] + (occluded || floor_hidden || !top_in_view ? 1 : kOccludedMissWeight));
            if (camera_misses_[i] >= kHopelessAfter * kOccludedMissWeight) hopeless_[i] = 1;
        }
    }
    frontiers_.update(belief, changed);
    for (Aerial& m : aerial_) m.planner.note_changes(belief, changed);
    for (Ground& m : ground_) {
        // The planner's last view was the last frame's (its plans end on it too): it differs
        // from this one in the cells of changed (one UGV) or view_changed_ (several) only.
        const BeliefMap& view = planning_view(m, belief, changed, vehicles, view_changed_);
        const std::vector<int>& view_changes = ground_.size() < 2 ? changed : view_changed_;
        m.planner.update_configuration_space(view, view_changes);
        for (ViewGainCache& c : m.view_gains) c.note_changes(view_of(m, belief), view_changes);
    }
    const bool all_idle = std::none_of(vehicles.begin(), vehicles.end(), [](const VehicleState& v) { return v.moving(); });
    if (!all_idle) stalled_since_ = -1;
    else if (stalled_since_ < 0) stalled_since_ = now;
}

bool Coordinator::exhausted(double now) const { return now > 1.0 && stalled_since_ >= 0 && now - stalled_since_ > kGiveUpAfter; }

std::vector<Decision> Coordinator::decide(const BeliefMap& belief, const std::vector<VehicleState>& vehicles, double now) {
    require(vehicles.size() == team_.size(), "Coordinator::decide: one state per vehicle of the team");
    std::vector<Decision> out(vehicles.size());
    std::vector<VehicleState> state = vehicles;  // with the decisions made so far applied
    std::size_t next_ground = 0, next_aerial = 0;
    for (int k = 0; k < static_cast<int>(state.size()); ++k) {
        require(state[k].kind == team_[k], "Coordinator::decide: the vehicles' kinds differ from the team's");
        out[k] = team_[k] == VehicleKind::Ground ? decide_ugv(belief, ground_[next_ground++], state, now) : decide_uav(belief, aerial_[next_aerial++], state, now);
        if (out[k].action == Action::Follow) {
            state[k].trajectory = &out[k].trajectory;
            state[k].trajectory_start_s = now;
        } else if (out[k].action == Action::Stop) {
            state[k].trajectory = nullptr;
            state[k].v = state[k].a = {};
        }
    }
    return out;
}

// --- UGV -------------------------------------------------------------------------------------

bool Coordinator::ugv_trajectory_safe(const BeliefMap& belief, const Ground& m, const VehicleState& ugv, double now) const {
    if (!ugv.moving()) return true;
    const GridGeometry& g = belief.geometry();
    // The cell the trajectory starts in is exempt: a UGV that finds itself within the safety
    // margin of an obstacle seen late plans its way out of it (UgvPlanner::plan_along).
    const Cell start = g.cell_at(ugv.trajectory->evaluate(0.0));
    for (double s = now - ugv.trajectory_start_s; s < ugv.trajectory->duration(); s += 0.1) {
        const Cell c = g.cell_at(ugv.trajectory->evaluate(s));
        if (c == start) continue;
        if (!g.contains(c) || !m.planner.traversable(g.index(c))) return false;
    }
    return true;
}

void Coordinator::give_up_reached_target(const BeliefMap& belief, const VehicleState& ugv, Intent& me) {
    // Arrived, and the target is still a frontier: the laser cannot resolve it from where the
    // UGV can stand. Give up on the frontier cells around it. At a view: the promised cells
    // that stayed unknown cannot be seen from there; only a much nearer view counts them again
    // (ViewParams::retry_distance_factor).
    const GridGeometry& g = belief.geometry();
    if (me.view_target) {
        if (ugv.moving() || distance(ugv.p, me.target) >= 0.3) return;
        std::vector<int> missed;
        for (int i : me.promised)
            if (belief.state(i) == CellState::Unknown) {
                ugv_view_missed_from_[i] = std::min(ugv_view_missed_from_[i], static_cast<float>(distance(ugv.p, g.center(i))));
                missed.push_back(i);
            }
        for (Ground& m : ground_)
            for (ViewGainCache& c : m.view_gains) c.note_changes(view_of(m, belief), missed);
        me.promised.clear();
        me.view_target = me.has_target = false;
        return;
    }
    if (ugv.moving() || !me.has_target || distance(ugv.p, me.target) >= 0.3 || frontiers_.type(g.index(g.cell_at(me.target))) != FrontierType::A)
        return;
    for (int i : frontiers_.cells())
        if (distance(g.center(i), me.target) <= 0.5) ugv_ignored_[i] = 1;
    me.has_target = false;
}

UgvPlan Coordinator::solve_field(Ground& m, const BeliefMap& map, Vec2 p, const std::vector<std::uint8_t>* leave_out) {
    UgvPlan plan = m.planner.plan(map, frontiers_, p, leave_out);
    field_iterations_ += plan.stats.field.iterations;
    field_cg_iterations_ += plan.stats.field.multigrid_iterations;
    ++field_solves_;
    return plan;
}

UgvPlan Coordinator::ugv_behind_plan(const BeliefMap& belief, Ground& m, const VehicleState& ugv) {
    // In a maze, one UGV driving down a corridor cuts every other behind it off from the
    // frontiers beyond (its planning disk is an obstacle in their views), and they waited,
    // replanning every kRetryAfterFailure: on a 40 m maze, 2 + 2, half of one UGV's first 100 s.
    // Driving behind it instead keeps the follower at the next branch when the leader passes it.
    // The field runs on the shared belief (the others not in the way), with this UGV's leave-out
    // cells but no claims (the frontiers beyond the leader are what it can reach at all).
    const GridGeometry& g = belief.geometry();
    const UgvPlan free_way = solve_field(m, belief, ugv.p, &ugv_ignored_);
    // Back to the view's configuration space: the path is cut at its first cell outside it (in
    // another UGV's disk inflated by this one's planning radius), and the corridor is built in it.
    m.planner.update_configuration_space(m.view);
    if (!free_way.reached_frontier) return {};
    std::vector<int> cells;
    double length = 0.0;
    for (std::size_t k = 0; k < free_way.descent_path.size(); ++k) {
        const int i = g.index(g.cell_at(free_way.descent_path[k]));
        if (k > 0 && !m.planner.traversable(i)) break;
        if (!cells.empty() && i == cells.back()) continue;
        if (!cells.empty()) length += distance(g.center(cells.back()), g.center(i));
        cells.push_back(i);
    }
    if (length < kMinBehindPath) return {};
    return m.planner.plan_along(cells, ugv.p);
}

std::vector<Vec2> Coordinator::flying_uav_targets(const std::vector<VehicleState>& state) const {
    std::vector<Vec2> out;
    for (const Aerial& a : aerial_)
        if (state[a.index].moving()) out.push_back(intent_[a.index].target);
    return out;
}

UgvPlan Coordinator::ugv_field_plan(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, double now) {
    const GridGeometry& g = belief.geometry();
    const VehicleState& ugv = state[m.index];
    // The claims: frontier-A cells near where a UAV is flying to are left to it (its camera will
    // resolve them first), and those near another UGV's target to that UGV, unless that leaves
    // this UGV without a frontier.
    const std::vector<std::uint8_t>* ignored = &ugv_ignored_;
    auto claim = [&](Vec2 target, double radius_m) {
        if (radius_m <= 0) return;
        if (ignored != &ugv_claimed_) ugv_claimed_ = ugv_ignored_;
        ignored = &ugv_claimed_;
        mark_claim(g, target, radius_m, [&](int i) { return frontiers_.type(i) != FrontierType::None; }, ugv_claimed_);
    };
    for (const Vec2 target : flying_uav_targets(state)) claim(target, c_.ugv.uav_claim_radius_m);
    for (const Ground& o : ground_)
        if (o.index != m.index && state[o.index].moving()) claim(intent_[o.index].target, c_.team.same_kind_claim_radius_m);
    if (ground_.size() >= 2 && c_.team.ugv_partition) {
        // The geodesic Voronoi partition of the frontier among the UGVs (team.ugv_partition):
        // the other UGVs' cells are left out first, like claims.
        if (ignored != &ugv_claimed_) ugv_claimed_ = ugv_ignored_;
        ignored = &ugv_claimed_;
        const std::vector<int>& owner = frontier_owners(belief, state);
        for (int i : frontiers_.cells())
            if (frontiers_.type(i) == FrontierType::A && owner[i] >= 0 && owner[i] != m.index) ugv_claimed_[i] = 1;
    }
    if (c_.record_ugv_calls && m.index == ground_.front().index)
        c_.record_ugv_calls->add(now, ugv.p, ugv.v, ugv.a, belief, ugv_ignored_, ignored != &ugv_ignored_ ? ignored : nullptr);
    const BeliefMap& view = view_of(m, belief);
    UgvPlan plan;
    auto solve = [&](const std::vector<std::uint8_t>* leave_out) { plan = solve_field(m, view, ugv.p, leave_out); };
    solve(ignored);
    if (!plan.reached_frontier && ignored != &ugv_ignored_) solve(&ugv_ignored_);
    return plan;
}

UgvPlan Coordinator::ugv_paper_plan(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, double now, Selector& selector,
                                    std::vector<int>& promised) {
    // The field (Sec. 3.1); where it reaches no frontier, behind another UGV that closes the
    // way, then the view fallback.
    UgvPlan plan = ugv_field_plan(belief, m, state, now);
    selector = Selector::Field;
    if (plan.failure == UgvFailure::NoReachableFrontier && ground_.size() >= 2) {
        UgvPlan behind = ugv_behind_plan(belief, m, state[m.index]);
        if (behind.reached_frontier) {
            plan = std::move(behind);
            selector = Selector::Behind;
        }
    }
    if (plan.failure == UgvFailure::NoReachableFrontier) {
        UgvPlan view = ugv_view_plan(view_of(m, belief), m, state, promised);
        if (!view.descent_path.empty()) {
            plan = std::move(view);
            selector = Selector::View;
        }
    }
    return plan;
}

Decision Coordinator::decide_ugv(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, double now) {
    const GridGeometry& g = belief.geometry();
    const VehicleState& ugv = state[m.index];
    Intent& me = intent_[m.index];
    give_up_reached_target(belief, ugv, me);
    // Replan triggers: an unsafe trajectory (an obstacle seen on it), a lost target (no longer a
    // frontier), at rest, or the replanning period.
    const bool target_lost =
        ugv.moving() && !me.view_target && !me.behind_target && frontiers_.type(g.index(g.cell_at(me.target))) != FrontierType::A;
    const bool unsafe = !ugv_trajectory_safe(belief, m, ugv, now);
    const bool periodic = now - me.last_plan_s >= c_.ugv.replan_period_s;
    if (!(unsafe || target_lost || !ugv.moving() || periodic)) return {};
    if (!ugv.moving() && now < me.next_attempt_s) return {};
    if (!unsafe && now - me.last_plan_s < kMinReplanInterval) return {};
    const auto t0 = std::chrono::steady_clock::now();
    UgvPlan plan;
    PlanFailure failure = PlanFailure::None;
    Selector selector = c_.planner == PlannerKind::Paper ? Selector::Field : Selector::Nearest;
    std::vector<int> promised;
    if (c_.planner == PlannerKind::Paper) {
        plan = ugv_paper_plan(belief, m, state, now, selector, promised);
        failure = plan_failure(plan.failure);
    } else {
        const std::vector<int> cells = nearest_frontier_path(
            g, g.index(g.cell_at(ugv.p)), [&](int i) { return m.planner.traversable(i); },
            [&](int i) { return frontiers_.type(i) == FrontierType::A && !ugv_ignored_[i] && m.planner.traversable(i); });
        if (!cells.empty()) plan = m.planner.plan_along(cells, ugv.p);
        failure = cells.empty() ? PlanFailure::NoFrontierPath : plan_failure(plan.failure);
    }
    me.last_plan_s = now;
    m.no_frontier = plan.failure == UgvFailure::NoReachableFrontier;
    Decision d;
    bool ok = false;
    if (plan.reached_frontier && plan.corridor.empty()) failure = PlanFailure::NoCorridor;
    if (plan.reached_frontier && !plan.corridor.empty()) {
        BernsteinResult r = plan_bernstein_trajectory(plan.corridor, ugv.p, ugv.v, ugv.a, plan.path.back(), ugv_trajectory_params(c_.ugv), &m.ladder,
                                                     worker_.get());
        ok = r.ok;
        if (ok) d.trajectory = std::move(r.trajectory);
        else failure = plan_failure(r.status, r.qp_status);
    }
    d.detail.path = plan.descent_path.empty() ? plan.path : plan.descent_path;
    d.detail.corridor = plan.corridor;
    d.plan = PlanEvent{now, VehicleKind::Ground, m.index, ugv.p, selector, Outcome::Failed, plan.target, ok ? d.trajectory.duration() : 0.0, ms_since(t0), ok ? PlanFailure::None : failure};
    if (!ok) {
        me.next_attempt_s = now + kRetryAfterFailure;
        // A trajectory that is still safe is kept when only its target is lost and no new plan
        // came out (no QP solution from the current state in a narrow diagonal gap, say): it
        // still leads to where the frontier was, and stopping would cost a restart from rest and
        // kRetryAfterFailure of standing still.
        d.action = unsafe ? Action::Stop : Action::Keep;
        return d;
    }
    // Consistency: a periodic replan (the current trajectory is safe and its target still a
    // frontier) is accepted only when the new trajectory is clearly shorter than what remains
    // of the current one, whether it changes the target or only the way there: the descent
    // around an obstacle can flip sides from one replan to the next when both are nearly as
    // good, and following each flip turned the UGV back and forth.
    // Behind another UGV the way ahead grows as the other drives on: every new plan is taken.
    const bool keep = ugv.moving() && !unsafe && !target_lost && !me.behind_target && d.plan->duration_s > 0.8 * ugv.remaining_s(now);
    d.plan->outcome = keep ? Outcome::Kept : Outcome::Followed;
    if (keep) return d;
    me.target = plan.target;
    me.has_target = true;
    me.view_target = selector == Selector::View;
    me.behind_target = selector == Selector::Behind;
    me.promised = std::move(promised);
    d.action = Action::Follow;
    return d;
}

const std::vector<int>& Coordinator::frontier_owners(const BeliefMap& belief, const std::vector<VehicleState>& state) {
    // Multi-source breadth-first search from every UGV over known free cells (4-connected):
    // each cell gets the team index of the UGV that reaches it first, the UGVs in team order at
    // equal distance; -1 where none does.
    const GridGeometry& g = belief.geometry();
    owner_.assign(static_cast<std::size_t>(g.size()), -1);
    std::vector<int> queue;
    for (const Ground& u : ground_) {
        const Cell c = g.cell_at(state[u.index].p);
        if (!g.contains(c) || owner_[g.index(c)] >= 0) continue;
        owner_[g.index(c)] = u.index;
        queue.push_back(g.index(c));
    }
    for (std::size_t h = 0; h < queue.size(); ++h) {
        const Cell c = g.cell_of_index(queue[h]);
        for (int k = 0; k < 4; ++k) {
            const int nx = c.x + kDx4[k], ny = c.y + kDy4[k];
            if (!g.contains(nx, ny)) continue;
            const int j = g.index(nx, ny);
            if (owner_[j] >= 0 || belief.state(j) != CellState::Free) continue;
            owner_[j] = owner_[queue[h]];
            queue.push_back(j);
        }
    }
    return owner_;
}

UgvPlan Coordinator::ugv_view_plan(const BeliefMap& belief, Ground& m, const std::vector<VehicleState>& state, std::vector<int>& promised) {
    const VehicleState& ugv = state[m.index];
    // The next-best-view fallback (view_fallback.hpp) over the UGV's configuration space.
    const GridGeometry& g = belief.geometry();
    const Cell c = g.cell_at(ugv.p);
    if (!g.contains(c)) return {};
    passable_.resize(static_cast<std::size_t>(g.size()));
    for (int i = 0; i < g.size(); ++i) passable_[i] = m.planner.traversable(i) ? 1 : 0;
    ViewParams params;
    params.laser_range_m = c_.ugv.laser_range_m;
    params.every_cell_last = aerial_.empty();
    // The caches follow the changes of the UGV's view (observe): the belief's, and in a team of
    // several UGVs the others' disks then and now.
    // The unknown cells near a flying UAV's target are its claim, as its frontier cells are in
    // the field (ugv.uav_claim_radius_m): its camera sees them long before the UGV would drive
    // there, and a view of them drew the UGV across the map after the UAV. The caches are told
    // of the cells whose claim changed (the last call's and this one's).
    view_left_out_.resize(static_cast<std::size_t>(g.size()), 0);
    std::vector<int> claim;
    for (const Vec2 target : flying_uav_targets(state))
        mark_claim(g, target, c_.ugv.uav_claim_radius_m,
                   [&](int i) {
                       if (belief.state(i) != CellState::Unknown || view_left_out_[i]) return false;
                       claim.push_back(i);
                       return true;
                   },
                   view_left_out_);
    for (ViewGainCache& cache : m.view_gains) {
        cache.note_changes(belief, m.view_claim);
        cache.note_changes(belief, claim);
    }
    const int laser_rays = static_cast<int>(std::lround(360.0 / c_.ugv.laser_resolution_deg));  // LaserScanner::rays()
    ViewChoice v = best_view_coarse_then_dense(belief, g.index(c), passable_, ugv_view_missed_from_, params, laser_rays,
                                               c_.keep_view_gains ? &m.view_gains[0] : nullptr, c_.keep_view_gains ? &m.view_gains[1] : nullptr,
                                               &view_left_out_, worker_.get());
    for (int i : claim) view_left_out_[i] = 0;
    m.view_claim = std::move(claim);
    if (v.cells.empty()) return {};
    promised = std::move(v.promised);
    return m.planner.plan_along(v.cells, ugv.p);
}

// --- UAV -------------------------------------------------------------------------------------

std::vector<Vec2> Coordinator::ugv_preview_poses(const VehicleState& ugv, double now) const {
    // Where the UGV will be each second along its trajectory over the next team.laser_preview_m
    // at its top speed (held at the trajectory's end); none when it stands (what its laser sees
    // from where it is, it has seen: a UGV stuck in a strip must not keep cells from the UAV).
    std::vector<Vec2> poses;
    if (!ugv.moving()) return poses;
    const double horizon_s = c_.team.laser_preview_m / c_.ugv.max_speed_mps;
    for (double s = 1.0; s <= horizon_s + 1e-9; s += 1.0)
        poses.push_back(ugv.trajectory->evaluate(std::min(now - ugv.trajectory_start_s + s, ugv.trajectory->duration())));
    return poses;
}

const std::vector<std::uint8_t>* Coordinator::cells_left_to_others(const BeliefMap& belief, const Aerial& m, const std::vector<VehicleState>& state,
                                                                    double now, bool partition, const GridBox& window) {
    // Cells whose gain the UAV leaves to others:
    // - team.ground_frontiers_to_ugv, the paper's division of labour: ground frontiers a UGV can
    //   drive to are the UGVs'; the UAV takes obstacle tops, unknown space and the frontiers
    //   beyond their reach;
    // - the laser preview: what a UGV's laser will see soon;
    // - the UGVs' claims around their targets (frontier A and unknown cells), and the other UAVs'
    //   around theirs (everything) (mark_claim).
    const GridGeometry& g = belief.geometry();
    const bool preview = c_.team.laser_preview_m > 0;
    bool any = false;
    // Cleared inside the window only: the marks below may fall outside it, but only the window
    // is read, and it is cleared again before the next plan reads it.
    left_to_others_.resize(static_cast<std::size_t>(g.size()));
    reached_.resize(static_cast<std::size_t>(g.size()));
    fill_box(g, window, std::uint8_t{0}, left_to_others_);
    if (!ground_.empty() && c_.team.ground_frontiers_to_ugv) {
        any = true;
        for (const Ground& u : ground_) {
            const Cell uc = g.cell_at(state[u.index].p);
            // A UGV whose field reached no frontier (and no view) cannot take any: leaving them
            // to it would leave the UAV without a target while the UGV has none (a deadlock).
            if (!g.contains(uc) || u.no_frontier) continue;
            // Its traversable component (from its own cell, whatever that is). Cells the UGVs
            // have given up on (one arrived and its laser could not resolve them) go back to the
            // UAV, else no one would take them. Traversable cells are known, so the component
            // lies in the window.
            const int start = g.index(uc);
            fill_box(g, window, std::uint8_t{0}, reached_);
            span_fill(
                g, start,
                [&](int i, int x, int y) { return window.contains(x, y) && !reached_[i] && (i == start || u.planner.traversable_at(x, y, i)); },
                [&](int i) {
                    reached_[i] = 1;
                    if (frontiers_.type(i) == FrontierType::A && !ugv_ignored_[i]) left_to_others_[i] = 1;
                },
                fill_stack_);
        }
    }
    if (!ground_.empty() && preview) {
        any = true;
        std::vector<Vec2> poses;
        for (const Ground& u : ground_)
            for (const Vec2& p : ugv_preview_poses(state[u.index], now)) poses.push_back(p);
        preview_laser_view(belief, poses, LaserPreviewParams{c_.ugv.laser_range_m, kPreviewRays, c_.team.laser_preview_unknown_m}, left_to_others_);
    }
    for (const Ground& u : ground_)
        if (state[u.index].moving()) {
            any = true;
            mark_claim(
                g, intent_[u.index].target, m.config.ugv_claim_radius_m,
                [&](int i) { return frontiers_.type(i) == FrontierType::A || belief.state(i) == CellState::Unknown; }, left_to_others_);
        }
    if (partition) {
        any = true;
        leave_cells_nearer_other_uavs(g, m, state, window);
    }
    const double r = c_.team.same_kind_claim_radius_m;
    for (const Aerial& o : aerial_) {
        if (o.index == m.index || !state[o.index].moving() || r <= 0) continue;
        any = true;
        mark_claim(g, intent_[o.index].target, r, [](int) { return true; }, left_to_others_);
    }
    return any ? &left_to_others_ : nullptr;
}

void Coordinator::leave_cells_nearer_other_uavs(const GridGeometry& g, const Aerial& m, const std::vector<VehicleState>& state, const GridBox& window) {
    // The airspace's Voronoi partition among the UAVs (team.uav_partition): a cell nearer to
    // another UAV is that one's.
    const Vec2 me = state[m.index].p;
    for (int y = window.y0; y < window.y1; ++y)
        for (int x = window.x0; x < window.x1; ++x) {
            const Vec2 c = g.center(Cell{x, y});
            const double d_me = (c.x - me.x) * (c.x - me.x) + (c.y - me.y) * (c.y - me.y);
            for (const Aerial& o : aerial_) {
                if (o.index == m.index) continue;
                const Vec2 q = state[o.index].p;
                if ((c.x - q.x) * (c.x - q.x) + (c.y - q.y) * (c.y - q.y) < d_me) {
                    left_to_others_[g.index(x, y)] = 1;
                    break;
                }
            }
        }
}

SparseWeights* Coordinator::far_from_ugv_gains(const BeliefMap& belief, const std::vector<VehicleState>& state) {
    // Each cell weighs by its driving distance from the nearest UGV (the weight grows with it).
    const GridGeometry& g = belief.geometry();
    if (c_.team.far_from_ugv_gain <= 0) return nullptr;
    ugv_far_.resize(ground_.size());
    std::vector<SparseWeights*> computed;
    const std::vector<CellState>& states = belief.states();
    for (std::size_t k = 0; k < ground_.size(); ++k) {
        const Ground& u = ground_[k];
        const Cell uc = g.cell_at(state[u.index].p);
        if (!g.contains(uc)) continue;
        // Where the UGV may drive, unknown cells included (asked only of cells of the grid, with
        // their coordinates).
        const auto drivable = [&](int x, int y, int i) {
            const CellState st = states[static_cast<std::size_t>(i)];
            return st == CellState::Unknown || (st == CellState::Free && u.planner.traversable_at(x, y, i));
        };
        far_from_ugv_weights(g, g.index(uc), drivable, frontiers_, FarFromUgvParams{c_.team.far_from_ugv_gain, c_.team.far_from_ugv_distance_m},
                             ugv_far_[k]);
        computed.push_back(&ugv_far_[k]);
    }
    if (computed.size() <= 1) return computed.empty() ? nullptr : computed.front();
    // Several UGVs: the minimum, which differs from the default only where some UGV's weight does.
    far_weights_.reset(static_cast<std::size_t>(g.size()), computed.front()->fill);
    for (const SparseWeights* w : computed)
        for (int i : w->changed) far_weights_.set(i, std::min(far_weights_.values[i], w->values[i]));
    return &far_weights_;
}

const std::vector<float>* Coordinator::discounted_by_misses(SparseWeights* weights) {
    // The expected gain of a cell falls with the evidence that it is hard to see: a cell the
    // camera missed m times (in full misses, kOccludedMissWeight units each) weighs
    // 1 / (1 + kMissDiscount m), until it is given up (kHopelessAfter). The UAV sees the easy
    // cells first and comes back for the hard ones, instead of hovering beside them.
    if (missed_.empty()) return weights ? &weights->values : nullptr;
    if (!weights) {
        ones_.reset(camera_misses_.size(), 1.0f);
        weights = &ones_;
    }
    for (int i : missed_) {
        const float w = weights->values[i];
        weights->set(i, static_cast<float>(w / (1.0 + kMissDiscount * camera_misses_[i] / kOccludedMissWeight)));
    }
    return &weights->values;
}

Coordinator::UavRoute Coordinator::uav_paper_route(const BeliefMap& belief, Aerial& m, const VehicleState& uav, const UavGainInputs& in,
                                                    UavTargets targets) {
    const UavPlan plan = m.planner.plan(belief, frontiers_, UavState{uav.p, uav.v}, nullptr, &hopeless_, in.left, in.weights, targets,
                                        any_raised_ ? &raised_ : nullptr);  // none raised: the same plan, without the passes
    UavRoute route;
    for (const TimedWaypoint& w : plan.path) route.waypoints.push_back(w.p);
    route.global = plan.selector == UavSelector::Global;
    for (const Primitive& q : plan.tree) route.primitives.emplace_back(q.start.p, q.end.p);
    if (route.global || plan.best < 0) return route;
    for (std::size_t k = 1; k < plan.path.size(); ++k) route.durations.push_back(plan.path[k].t - plan.path[k - 1].t);
    // The primitive ends moving; the trajectory must end at rest. A braking segment beyond its
    // end (at half the acceleration limit) keeps the primitive's speed profile; replanning every
    // period means the braking is rarely flown.
    const Vec2 v_end = plan.tree[plan.best].end.v;
    const double speed = std::hypot(v_end.x, v_end.y);
    if (speed > 0.05) {
        const double brake = 0.5 * m.config.max_accel_mps2, d = speed * speed / (2 * brake);
        const Vec2 last = route.waypoints.back();
        route.waypoints.push_back({last.x + v_end.x / speed * d, last.y + v_end.y / speed * d});
        route.durations.push_back(2 * d / speed);
        route.has_braking = true;
    }
    return route;
}

Coordinator::UavRoute Coordinator::uav_nearest_route(const BeliefMap& belief, const Aerial& m, const VehicleState& uav) const {
    const GridGeometry& g = belief.geometry();
    const std::vector<int> cells = nearest_frontier_path(
        g, g.index(g.cell_at(uav.p)), [&](int i) { return m.planner.flyable(belief, i); },
        [&](int i) { return frontiers_.type(i) != FrontierType::None; });
    UavRoute route;
    for (int i : cells) route.waypoints.push_back(g.center(i));
    if (!route.waypoints.empty()) route.waypoints.front() = uav.p;
    route.global = true;
    return route;
}

Coordinator::UavTrajectoryOver Coordinator::uav_trajectory_over(const BeliefMap& belief, const Aerial& m, const PiecewisePolynomial& t,
                                                                bool may_commit) const {
    // Committable: the UAV replans at commit_s, at most kCommitLate_s late, with what its camera
    // has seen ahead by then; should that plan fail, it brakes (braking_stop) from where it is.
    const GridGeometry& g = belief.geometry();
    const double commit = m.config.commit_s, late = commit + UavConfig::kCommitLate_s;
    bool flyable = true;
    for (double s = 0; s <= t.duration(); s += 0.05) {
        const Cell c = g.cell_at(t.evaluate(s));
        if (!g.contains(c)) return UavTrajectoryOver::Neither;
        const int i = g.index(c);
        if (m.planner.flyable(belief, i)) continue;
        if (!may_commit || s <= late + 1e-9 || !m.planner.flyable_once_seen(belief, i)) return UavTrajectoryOver::Neither;
        flyable = false;
    }
    if (flyable) return UavTrajectoryOver::Flyable;
    for (double s = 0; s <= t.duration() && s <= late + 1e-9; s += 0.05)
        if (s >= commit - 1e-9 && !m.planner.stop_flyable(belief, UavState{t.evaluate(s), t.evaluate(s, 1)}, m.config.max_accel_mps2))
            return UavTrajectoryOver::Neither;
    return UavTrajectoryOver::Committable;
}

std::optional<PiecewisePolynomial> Coordinator::uav_trajectory(const BeliefMap& belief, const Aerial& m, const VehicleState& uav, UavRoute& route) const {
    // Keep one waypoint about every metre of a long grid route (min-jerk through every cell
    // centre would be needlessly slow); the primitive path is kept as it is. Where the smooth
    // curve through the thinned route cuts a corner into no-fly cells (a narrow passage between
    // unknown cells of a map file), denser waypoints are tried below.
    std::vector<Vec2>& waypoints = route.waypoints;
    const std::vector<Vec2> grid_route = route.global ? waypoints : std::vector<Vec2>{};
    const bool thin_route = waypoints.size() > 12;
    const std::vector<Vec2> full = thin_route ? waypoints : std::vector<Vec2>{};
    if (thin_route) {
        waypoints = thinned(full, 1.0);
        route.durations.clear();
        route.has_braking = false;
    }
    if (route.global && waypoints.size() == 2) waypoints = every_metre(waypoints);  // a straight global route
    if (waypoints.size() < 2) return std::nullopt;
    const MinimumJerkParams mp = uav_trajectory_params(m.config);
    // A primitive route may go on over unknown cells after its commit (commit_s, the tree's rule).
    const bool may_commit = !route.global && m.planner.params().commit_s > 0;
    route.committed = false;
    auto fit = [&](const std::vector<Vec2>& w, const std::vector<double>& durations) -> std::optional<PiecewisePolynomial> {
        MinimumJerkResult r = plan_minimum_jerk(w, uav.v, uav.a, mp, durations);
        if (!r.ok) return std::nullopt;
        const UavTrajectoryOver over = uav_trajectory_over(belief, m, r.trajectory, may_commit);
        if (over == UavTrajectoryOver::Neither) return std::nullopt;
        route.committed = over == UavTrajectoryOver::Committable;
        return std::move(r.trajectory);
    };
    if (auto t = fit(waypoints, route.durations)) return t;
    // The braking segment may leave the map or the flyable cells: then stop at the primitive's
    // end instead.
    if (route.has_braking && waypoints.size() >= 3) {
        waypoints.pop_back();
        route.durations.pop_back();
        if (auto t = fit(waypoints, route.durations)) return t;
    }
    if (thin_route)
        for (const double step_m : {0.4, 0.0}) {
            waypoints = thinned(full, step_m);
            if (auto t = fit(waypoints, {})) return t;
        }
    // A grid route of a few cells with a corner: the minimum-jerk curve through 0.1 m pieces
    // exceeds the limits even after the time scaling (seen on turtlebot3_world and on every UAV
    // start of the nearest-frontier baseline on fence). Then the route pulled taut through
    // flyable cells, and last its first straight leg alone: the UAV replans at the corner.
    if (grid_route.size() < 2) return std::nullopt;
    const GridGeometry& g = belief.geometry();
    const std::vector<Vec2> taut = shortcut_path(
        grid_route, [&](Vec2 a, Vec2 b) { return segment_clear(g, a, b, [&](int k) { return m.planner.flyable(belief, k); }); });
    for (const std::vector<Vec2>& legs : {every_metre(taut), every_metre({taut[0], taut[1]})})
        if (auto t = fit(legs, {})) {
            waypoints = legs;
            return t;
        }
    return std::nullopt;
}

bool Coordinator::uav_plan_due(const Aerial& m, const VehicleState& uav, double now) const {
    // Periodic replanning also during a flight to a global target: the UGV's laser may resolve
    // the target first, or gain may show up on the way.
    const Intent& me = intent_[m.index];
    // On a trajectory that goes on over unknown cells: at its commit (uav_trajectory_over).
    if (uav.moving()) return now - me.last_plan_s >= (me.committed ? c_.uav.commit_s - 1e-9 : c_.uav.replan_period_s);
    return now >= me.next_attempt_s;
}

Decision Coordinator::decide_uav(const BeliefMap& belief, Aerial& m, const std::vector<VehicleState>& state, double now) {
    const VehicleState& uav = state[m.index];
    Intent& me = intent_[m.index];
    if (!uav_plan_due(m, uav, now)) return {};
    const auto t0 = std::chrono::steady_clock::now();
    const bool paper = c_.planner == PlannerKind::Paper;
    const bool partition = paper && c_.team.uav_partition && aerial_.size() >= 2;
    // The cells left to others and the gain weights, computed once per plan (the fallbacks
    // below reuse them).
    UavGainInputs in;
    UavRoute route;
    if (paper) {
        const GridBox window = m.planner.window(belief, UavState{uav.p, uav.v});
        // The cells left to others on the worker (when there is one) while this thread computes
        // the gain weights, the longer of the two (the worker starts later, woken): disjoint
        // state (left_to_others_, reached_ and fill_stack_ there; ugv_far_, far_weights_ and
        // ones_ here), both reading the belief, frontiers and planners only.
        run_both(
            worker_.get(), [&] { in.left = cells_left_to_others(belief, m, state, now, partition, window); },
            [&] { in.weights = discounted_by_misses(far_from_ugv_gains(belief, state)); });
        route = uav_paper_route(belief, m, uav, in, UavTargets::Any);
        if (partition && route.waypoints.size() < 2) {
            // Nothing to explore in its own part of the airspace: the whole map.
            in.left = cells_left_to_others(belief, m, state, now, false, window);
            route = uav_paper_route(belief, m, uav, in, UavTargets::Any);
        }
    } else {
        route = uav_nearest_route(belief, m, uav);
    }
    std::optional<PiecewisePolynomial> trajectory = uav_trajectory(belief, m, uav, route);
    // The best primitive's path gives no flyable trajectory (its smooth curve cuts a no-fly
    // corner): the global target instead, whose grid route has fallbacks of its own; else the
    // same primitive would fail at every attempt.
    if (!trajectory && paper && !route.global && route.waypoints.size() >= 2) {
        UavRoute global = uav_paper_route(belief, m, uav, in, UavTargets::GlobalOnly);
        if (std::optional<PiecewisePolynomial> t = uav_trajectory(belief, m, uav, global)) {
            route = std::move(global);
            trajectory = std::move(t);
        }
    }
    me.last_plan_s = now;
    const std::vector<Vec2>& waypoints = route.waypoints;
    const PlanFailure failure = waypoints.size() < 2 ? PlanFailure::NoTarget : PlanFailure::NotFlyable;
    const Selector selector = c_.planner == PlannerKind::Paper ? (route.global ? Selector::Global : Selector::Primitive) : Selector::Nearest;
    Decision d;
    d.detail.path = waypoints;
    d.detail.primitives = std::move(route.primitives);
    d.plan = PlanEvent{now,          VehicleKind::Aerial, m.index, uav.p, selector, Outcome::Failed, waypoints.empty() ? uav.p : waypoints.back(),
                       trajectory ? trajectory->duration() : 0.0, ms_since(t0), trajectory ? PlanFailure::None : failure};
    if (!trajectory) {
        me.next_attempt_s = now + kRetryAfterFailure;
        if (me.committed && uav.moving()) {
            // Its trajectory goes on over cells still unknown: brake, over the cells the stop
            // was checked on (uav_trajectory_over).
            me.committed = false;
            d.action = Action::Follow;
            d.trajectory = braking_stop(uav.p, uav.v, m.config.max_accel_mps2);
            if (d.trajectory.duration() == 0) d.action = Action::Stop;
        }
        return d;
    }
    // Consistency: still heading for the same global target, keep the trajectory flown.
    const bool same_global = route.global && uav.moving() && me.global_target && distance(waypoints.back(), me.target) < 0.5;
    d.plan->outcome = same_global ? Outcome::Kept : Outcome::Followed;
    if (same_global) return d;
    me.global_target = route.global;
    me.committed = route.committed;
    me.target = waypoints.back();
    d.action = Action::Follow;
    d.trajectory = std::move(*trajectory);
    return d;
}

}  // namespace coex
