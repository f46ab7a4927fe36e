#include "coexplore/sim/team_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "coexplore/map/start_pose.hpp"
#include "coexplore/sim/observable_set.hpp"
#include "coexplore/team/planner_params.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/stopwatch.hpp"

namespace coex {

namespace {

// The body disk of radius r against the obstacle cells of the ground truth (and the border).
bool body_collides(const World& w, Vec2 p, double r) {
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

bool air_collides(const World& w, Vec2 p, double altitude) {
    const GridGeometry& g = w.geometry();
    const Cell c = g.cell_at(p);
    if (!g.contains(c)) return true;
    const int i = g.index(c);
    return w.is_obstacle(i) && w.height_m(i) >= altitude;
}

}  // namespace

bool ugv_body_collides(const World& world, Vec2 p, double radius_m) { return body_collides(world, p, radius_m); }
bool uav_body_collides(const World& world, Vec2 p, double altitude_m) { return air_collides(world, p, altitude_m); }

TeamSimulation::TeamSimulation(const World& world, const RunOptions& o)
    : world_(world), o_(o), c_(o.config), belief_(BeliefMap::for_world(world)), counted_(static_cast<std::size_t>(world.geometry().size()), 0) {
    validate(c_, "configuration");
    explorable_ = world.explorable_count();
    result_.world = world.name();
    const int ugvs = o.mode == TeamMode::UavOnly ? 0 : o.ugvs, uavs = o.mode == TeamMode::UgvOnly ? 0 : o.uavs;
    if (ugvs < 0 || uavs < 0 || ugvs + uavs < 1) throw InputError("--ugvs/--uavs", 0, "the team needs at least one vehicle");
    place_team(ugvs, uavs);
    for (const Member& m : team_) kinds_.push_back(m.kind);
    observations_.resize(team_.size());
    compute_observable();
}

// The reference of issue 18 (observable_set.hpp) from the vehicles' starts.
void TeamSimulation::compute_observable() {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Vec2> ugvs, uavs;
    for (const Member& m : team_) (m.kind == VehicleKind::Ground ? ugvs : uavs).push_back(m.vehicle.p);
    const std::size_t n = static_cast<std::size_t>(world_.geometry().size());
    observable_ugv_.assign(n, 0);
    observable_uav_.assign(n, 0);
    if (!ugvs.empty())
        observable_ugv_ = ugv_observable(world_, ugvs, UgvReach{c_.ugv.planning_radius_m(), laser_.params(), UgvReach{}.pose_spacing_m});
    if (!uavs.empty()) {
        const UavConfig u = aerial_config(c_.uav, c_.team, 0);
        observable_uav_ = uav_observable(world_, uavs, UavReach{CameraParams{u.altitude_m, u.fov_x_deg, u.fov_y_deg}, UavPlannerParams{}.no_fly_margin_m});
    }
    observable_team_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) observable_team_[i] = observable_ugv_[i] | observable_uav_[i];
    seen_ugv_.assign(n, 0);
    seen_uav_.assign(n, 0);
    result_.observable = {count_set(observable_ugv_), count_set(observable_uav_), count_set(observable_team_), ms_since(t0)};
    result_.observable_cells = observable_team_;
}

int TeamSimulation::steps_per_frame() const {
    return std::max(1, static_cast<int>(std::lround(1.0 / (c_.sim.sensor_rate_hz * c_.sim.time_step_s))));
}

// The team in the coordinator's order (UGVs, then UAVs), at its starts.
void TeamSimulation::place_team(int ugvs, int uavs) {
    auto xy = [](Vec2 p) { return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; };
    std::vector<Vec2> ugv_starts = o_.ugv_starts, uav_starts = o_.uav_starts;
    const Vec2 first = ugv_starts.empty() ? world_.start() : ugv_starts.front();
    if (static_cast<int>(ugv_starts.size()) < ugvs) {
        const std::vector<Vec2> spread = spread_starts(world_, first, ugvs, c_.ugv.planning_radius_m(), 2 * c_.ugv.planning_radius_m() + 0.2);
        for (std::size_t k = ugv_starts.size(); k < spread.size(); ++k) ugv_starts.push_back(spread[k]);
        if (static_cast<int>(ugv_starts.size()) < ugvs)
            throw InputError("world", 0, "no room for " + std::to_string(ugvs) + " UGVs beside the start " + xy(first));
    }
    for (int k = 0; k < ugvs; ++k) {
        const Vec2 p = ugv_starts[k];
        if (body_collides(world_, p, c_.ugv.radius_m))
            throw InputError(o_.ugv_starts.size() > static_cast<std::size_t>(k) ? o_.ugv_start_source : "world", 0,
                             "the UGV's start " + xy(p) + " leaves no room for its body (radius " + std::to_string(c_.ugv.radius_m) +
                                 " m): an obstacle, an unknown cell of the map or the map's edge is too close");
        for (int j = 0; j < k; ++j)
            if (std::hypot(p.x - ugv_starts[j].x, p.y - ugv_starts[j].y) < 2 * c_.ugv.radius_m)
                throw InputError("--ugv-start", 0, "the UGVs' starts " + xy(ugv_starts[j]) + " and " + xy(p) + " are closer than their bodies allow (" +
                                                      std::to_string(2 * c_.ugv.radius_m) + " m)");
        add(VehicleKind::Ground, k, ugvs, p);
    }
    for (int k = 0; k < uavs; ++k) {
        const Vec2 p = k < static_cast<int>(uav_starts.size()) ? uav_starts[k] : (k < ugvs ? ugv_starts[k] : first);
        if (air_collides(world_, p, aerial_config(c_.uav, c_.team, k).altitude_m))
            throw InputError(o_.uav_starts.size() > static_cast<std::size_t>(k) ? "--uav-start" : "world", 0,
                             "the UAV's start " + xy(p) + " is outside the map or in an obstacle taller than its altitude");
        add(VehicleKind::Aerial, k, uavs, p);
    }
}

void TeamSimulation::add(VehicleKind kind, int k, int of_kind, Vec2 start) {
    Member m{kind, {}, c_.ugv.radius_m, 0.0, std::nullopt};
    m.vehicle.p = start;
    if (kind == VehicleKind::Aerial) {
        const UavConfig u = aerial_config(c_.uav, c_.team, k);
        m.altitude_m = u.altitude_m;
        m.camera.emplace(CameraParams{u.altitude_m, u.fov_x_deg, u.fov_y_deg});
    }
    team_.push_back(std::move(m));
    VehicleLog log;
    log.kind = kind;
    log.name = std::string(to_string(kind)) + (of_kind > 1 ? std::to_string(k + 1) : "");
    log.start = start;
    result_.vehicles.push_back(log);
}

std::vector<VehicleState> TeamSimulation::states() const {
    std::vector<VehicleState> out;
    for (const Member& m : team_) {
        const MovingVehicle& v = m.vehicle;
        out.push_back({m.kind, v.p, v.v, v.a, v.moving ? &v.trajectory : nullptr, v.trajectory_start_s});
    }
    return out;
}

void TeamSimulation::integrate(int k, Observation obs, Observer who) {
    const std::vector<int> changed = belief_.integrate(obs, who);
    for (int i : changed) {
        if (counted_[i] || !belief_.is_known(i)) continue;
        counted_[i] = 1;
        ++known_;
        (belief_.first_observer(i) == Observer::Ugv ? known_ugv_ : known_uav_) += 1;
        covered_team_ += observable_team_[i];
    }
    std::vector<std::uint8_t>& seen = who == Observer::Ugv ? seen_ugv_ : seen_uav_;
    const std::vector<std::uint8_t>& observable = who == Observer::Ugv ? observable_ugv_ : observable_uav_;
    double& covered = who == Observer::Ugv ? covered_ugv_ : covered_uav_;
    for (const CellObservation& o : obs) {
        if (seen[o.index]) continue;
        seen[o.index] = 1;
        covered += observable[o.index];
    }
    changed_.insert(changed_.end(), changed.begin(), changed.end());
    observations_[k] = std::move(obs);
}

const std::vector<int>& TeamSimulation::sense(double now) {
    changed_.clear();
    // The cameras capture on this thread while the worker begins on the first laser scan (both
    // read the ground truth only); the observations are integrated in the team's order, lasers
    // first, as one thread would.
    std::vector<Observation> captures(team_.size());
    const std::function<void()> capture = [&] {
        for (std::size_t k = 0; k < team_.size(); ++k)
            if (team_[k].kind == VehicleKind::Aerial) captures[k] = team_[k].camera->capture(world_, team_[k].vehicle.p);
    };
    bool captured = false;
    for (std::size_t k = 0; k < team_.size(); ++k)
        if (team_[k].kind == VehicleKind::Ground) {
            integrate(static_cast<int>(k), laser_.scan(world_, team_[k].vehicle.p, worker_, captured ? std::function<void()>{} : capture), Observer::Ugv);
            captured = true;
        }
    if (!captured) capture();
    for (std::size_t k = 0; k < team_.size(); ++k)
        if (team_[k].kind == VehicleKind::Aerial) integrate(static_cast<int>(k), std::move(captures[k]), Observer::Uav);
    const ObservableCounts& n = result_.observable;
    result_.progress.push_back({now, known_ / explorable_, known_ugv_ / explorable_, known_uav_ / explorable_, coverage(),
                                n.ugv > 0 ? covered_ugv_ / n.ugv : 0.0, n.uav > 0 ? covered_uav_ / n.uav : 0.0});
    return changed_;
}

void TeamSimulation::follow(int k, PiecewisePolynomial t, double now) { team_[k].vehicle.follow(std::move(t), now); }

void TeamSimulation::follow(int k, SampledTrajectory t) { team_[k].vehicle.follow(std::move(t)); }

void TeamSimulation::stop(int k) {
    MovingVehicle& vehicle = team_[k].vehicle;
    if (vehicle.moving) ++result_.vehicles[k].emergency_stops;
    vehicle.stop();
}

void TeamSimulation::record_plan(int k, const PlanEvent& e) {
    VehicleLog& log = result_.vehicles[k];
    result_.plans.push_back(e);
    log.planning.ms.push_back(e.ms);
    ++log.replans;
    if (e.outcome == Outcome::Failed) {
        ++log.failure_reasons[e.failure];
        ++log.plan_failures;
    }
}

void TeamSimulation::apply(std::vector<Decision> decisions, double now) {
    for (std::size_t k = 0; k < decisions.size(); ++k) {
        Decision& d = decisions[k];
        const int i = static_cast<int>(k);
        if (d.plan) record_plan(i, *d.plan);
        if (d.action == Action::Follow) follow(i, std::move(d.trajectory), now);
        if (d.action == Action::Stop) stop(i);
    }
}

// Advances every vehicle to time `next` and checks where it is against the ground truth, and
// each pair of UGVs against each other (closer than the sum of their radii).
void TeamSimulation::move(double next, bool track) {
    for (std::size_t k = 0; k < team_.size(); ++k) {
        Member& m = team_[k];
        MovingVehicle& vehicle = m.vehicle;
        const Vec2 before = vehicle.p;
        vehicle.advance(next);
        result_.vehicles[k].path_length_m += std::hypot(vehicle.p.x - before.x, vehicle.p.y - before.y);
        const bool contact = m.kind == VehicleKind::Ground ? body_collides(world_, vehicle.p, m.radius_m) : air_collides(world_, vehicle.p, m.altitude_m);
        if (contact && !m.in_contact) result_.collisions.push_back({next, static_cast<int>(k), -1, vehicle.p});
        m.in_contact = contact;
        if (track) result_.vehicles[k].track.push_back(vehicle.p);
    }
    for (std::size_t i = 0; i < team_.size(); ++i)
        for (std::size_t j = i + 1; j < team_.size(); ++j) {
            if (team_[i].kind != VehicleKind::Ground || team_[j].kind != VehicleKind::Ground) continue;
            const Vec2 a = team_[i].vehicle.p, b = team_[j].vehicle.p;
            const bool contact = std::hypot(a.x - b.x, a.y - b.y) < team_[i].radius_m + team_[j].radius_m;
            const std::size_t key = i * team_.size() + j;
            const bool was = pair_contact_.count(key) != 0;
            if (contact && !was) result_.collisions.push_back({next, static_cast<int>(i), static_cast<int>(j), a});
            if (contact) pair_contact_.insert(key);
            else pair_contact_.erase(key);
        }
}

}  // namespace coex
