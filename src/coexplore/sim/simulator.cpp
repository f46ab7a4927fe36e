#include "coexplore/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "coexplore/map/start_pose.hpp"
#include "coexplore/sensing/depth_camera.hpp"
#include "coexplore/sensing/laser_scanner.hpp"
#include "coexplore/sim/moving_vehicle.hpp"
#include "coexplore/team/coordinator.hpp"
#include "coexplore/team/planner_params.hpp"
#include "coexplore/util/error.hpp"
#include "coexplore/util/stopwatch.hpp"

namespace coex {

TeamMode parse_team_mode(const std::string& s) {
    if (s == "collab") return TeamMode::Collab;
    if (s == "ugv") return TeamMode::UgvOnly;
    if (s == "uav") return TeamMode::UavOnly;
    throw InputError("--mode", 0, "expected collab, ugv or uav, got '" + s + "'");
}

const char* to_string(TeamMode m) { return m == TeamMode::Collab ? "collab" : (m == TeamMode::UgvOnly ? "ugv" : "uav"); }

const char* to_string(EndReason r) {
    switch (r) {
        case EndReason::StopProgress: return "stop_progress reached";
        case EndReason::NoFrontierLeft: return "no frontier left";
        case EndReason::Exhausted: return "no frontier reachable by any vehicle";
        case EndReason::TimeLimit: return "time limit";
    }
    return "unknown";
}

namespace {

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
        : world_(world), o_(o), c_(o.config), belief_(BeliefMap::for_world(world)), counted_(static_cast<std::size_t>(world.geometry().size()), 0) {
        validate(c_, "configuration");
        explorable_ = world.explorable_count();
        result_.world = world.name();
        const int ugvs = o.mode == TeamMode::UavOnly ? 0 : o.ugvs, uavs = o.mode == TeamMode::UgvOnly ? 0 : o.uavs;
        if (ugvs < 0 || uavs < 0 || ugvs + uavs < 1) throw InputError("--ugvs/--uavs", 0, "the team needs at least one vehicle");
        place_team(ugvs, uavs);
        std::vector<VehicleKind> kinds;
        for (const Member& m : team_) kinds.push_back(m.kind);
        coordinator_.emplace(belief_, kinds, CoordinatorParams{c_.ugv, c_.uav, c_.team, o.planner, world.airspace_free(), o.record_ugv_calls});
    }

    RunResult run() {
        const double dt = c_.sim.time_step_s;
        const int sensor_every = std::max(1, static_cast<int>(std::lround(1.0 / (c_.sim.sensor_rate_hz * dt))));
        const int track_every = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
        double t = 0;
        for (int step = 0;; ++step) {
            t = step * dt;
            if (step % sensor_every == 0) {
                sense(t);
                const double progress = known_ / explorable_;
                if (o_.on_progress) o_.on_progress(t, progress);
                if (!result_.t95_s && progress >= 0.95) result_.t95_s = t;
                if (const std::optional<EndReason> end = ended(progress, t)) {
                    result_.end_reason = *end;
                    break;
                }
                const auto t0 = std::chrono::steady_clock::now();
                std::vector<Decision> decisions = coordinator_->decide(belief_, states(), t);
                result_.decision_ms.push_back(ms_since(t0));
                apply(std::move(decisions), t);
            }
            if (t >= c_.sim.time_limit_s - 1e-9) {
                result_.end_reason = EndReason::TimeLimit;
                break;
            }
            move((step + 1) * dt, (step + 1) % track_every == 0);
        }
        result_.sim_time_s = t;
        result_.final_progress = known_ / explorable_;
        result_.field_iterations_mean = coordinator_->field_iterations_mean();
        result_.field_cg_iterations_mean = coordinator_->field_cg_iterations_mean();
        result_.final_belief = belief_;
        return std::move(result_);
    }

private:
    struct Member {
        VehicleKind kind;
        MovingVehicle vehicle;
        double radius_m = 0;    // UGV: body radius
        double altitude_m = 0;  // UAV: its flight altitude
        std::optional<DepthCamera> camera;
        bool in_contact = false;  // touching an obstacle at the last step
    };

    // The team in the coordinator's order (UGVs, then UAVs), at its starts.
    void place_team(int ugvs, int uavs) {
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
            if (ugv_collides(world_, p, c_.ugv.radius_m))
                throw InputError(o_.ugv_starts.size() > static_cast<std::size_t>(k) ? "--ugv-start" : "world", 0,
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
            if (uav_collides(world_, p, aerial_config(c_.uav, c_.team, k).altitude_m))
                throw InputError(o_.uav_starts.size() > static_cast<std::size_t>(k) ? "--uav-start" : "world", 0,
                                 "the UAV's start " + xy(p) + " is outside the map or in an obstacle taller than its altitude");
            add(VehicleKind::Aerial, k, uavs, p);
        }
    }

    void add(VehicleKind kind, int k, int of_kind, Vec2 start) {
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

    std::vector<VehicleState> states() const {
        std::vector<VehicleState> out;
        for (const Member& m : team_) {
            const MovingVehicle& v = m.vehicle;
            out.push_back({m.kind, v.p, v.v, v.a, v.moving ? &v.trajectory : nullptr, v.trajectory_start_s});
        }
        return out;
    }

    std::optional<EndReason> ended(double progress, double now) const {
        if (progress >= c_.sim.stop_progress - 1e-12) return EndReason::StopProgress;
        if (coordinator_->frontiers().cells().empty()) return EndReason::NoFrontierLeft;
        if (coordinator_->exhausted(now)) return EndReason::Exhausted;
        return std::nullopt;
    }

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
        for (const Member& m : team_)
            if (m.kind == VehicleKind::Ground) integrate(laser_.scan(world_, m.vehicle.p), Observer::Ugv);
        for (const Member& m : team_)
            if (m.kind == VehicleKind::Aerial) integrate(m.camera->capture(world_, m.vehicle.p), Observer::Uav);
        coordinator_->observe(belief_, changed_, states(), now);
        result_.progress.push_back({now, known_ / explorable_, known_ugv_ / explorable_, known_uav_ / explorable_});
    }

    void apply(std::vector<Decision> decisions, double now) {
        for (std::size_t k = 0; k < decisions.size(); ++k) {
            Decision& d = decisions[k];
            MovingVehicle& vehicle = team_[k].vehicle;
            VehicleLog& log = result_.vehicles[k];
            if (d.plan) {
                const PlanEvent& e = *d.plan;
                result_.plans.push_back(e);
                log.planning.ms.push_back(e.ms);
                ++log.replans;
                if (e.outcome == Outcome::Failed) {
                    ++log.failure_reasons[e.failure];
                    ++log.plan_failures;
                }
            }
            if (d.action == Action::Follow) vehicle.follow(std::move(d.trajectory), now);
            if (d.action == Action::Stop) {
                if (vehicle.moving) ++log.emergency_stops;
                vehicle.stop();
            }
        }
    }

    // Advances every vehicle to time `next` and checks where it is against the ground truth, and
    // each pair of UGVs against each other (closer than the sum of their radii).
    void move(double next, bool track) {
        for (std::size_t k = 0; k < team_.size(); ++k) {
            Member& m = team_[k];
            MovingVehicle& vehicle = m.vehicle;
            const Vec2 before = vehicle.p;
            vehicle.advance(next);
            result_.vehicles[k].path_length_m += std::hypot(vehicle.p.x - before.x, vehicle.p.y - before.y);
            const bool contact = m.kind == VehicleKind::Ground ? ugv_collides(world_, vehicle.p, m.radius_m) : uav_collides(world_, vehicle.p, m.altitude_m);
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

    const World& world_;
    const RunOptions& o_;
    SimConfig c_;
    BeliefMap belief_;
    LaserScanner laser_{LaserParams{c_.ugv.laser_range_m, c_.ugv.laser_resolution_deg}};
    std::vector<Member> team_;  // the coordinator's order: the UGVs, then the UAVs
    std::set<std::size_t> pair_contact_;  // pairs of UGVs in contact at the last step
    std::optional<Coordinator> coordinator_;
    std::vector<std::uint8_t> counted_;
    std::vector<int> changed_;
    double explorable_ = 1, known_ = 0, known_ugv_ = 0, known_uav_ = 0;
    RunResult result_;
};

}  // namespace

const VehicleLog* RunResult::first(VehicleKind kind) const {
    for (const VehicleLog& v : vehicles)
        if (v.kind == kind) return &v;
    return nullptr;
}

int RunResult::count(VehicleKind kind) const {
    return static_cast<int>(std::count_if(vehicles.begin(), vehicles.end(), [&](const VehicleLog& v) { return v.kind == kind; }));
}

RunResult run_exploration(const World& world, const RunOptions& options) { return Exploration(world, options).run(); }

bool ugv_body_collides(const World& world, Vec2 p, double radius_m) { return ugv_collides(world, p, radius_m); }

}  // namespace coex
