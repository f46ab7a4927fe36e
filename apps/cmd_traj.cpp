// coexplore traj (--corridor FILE.json | --waypoints FILE.json) [--start-vel VX,VY]
//                [--max-speed V] [--max-accel A] --json OUT.json [--png FILE]
#include <algorithm>
#include <chrono>
#include <cmath>

#include "cli_common.hpp"
#include "commands.hpp"
#include "coexplore/report/canvas.hpp"
#include "coexplore/report/map_render.hpp"
#include "coexplore/team/planner_params.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/traj/minimum_jerk.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex::cli {

namespace {

Vec2 json_xy(const nlohmann::json& j, const std::string& path, const std::string& what) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        throw InputError(path, 0, what + ": expected [x, y] numbers");
    const Vec2 p{j[0].get<double>(), j[1].get<double>()};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError(path, 0, what + ": expected finite numbers");
    return p;
}

void draw(const std::vector<Box>& boxes, const std::vector<Vec2>& waypoints, const PiecewisePolynomial& t, const std::string& path) {
    double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
    auto extend = [&](Vec2 p) {
        xmin = std::min(xmin, p.x), ymin = std::min(ymin, p.y), xmax = std::max(xmax, p.x), ymax = std::max(ymax, p.y);
    };
    for (const Box& b : boxes) extend({b.xmin, b.ymin}), extend({b.xmax, b.ymax});
    for (const Vec2& p : waypoints) extend(p);
    for (double s = 0; s <= t.duration(); s += 0.05) extend(t.evaluate(s));
    const double margin = 0.5, span = std::max(xmax - xmin, ymax - ymin) + 2 * margin;
    const double res = span / 700.0;
    const GridGeometry g{static_cast<int>((xmax - xmin + 2 * margin) / res) + 1, static_cast<int>((ymax - ymin + 2 * margin) / res) + 1, res,
                         xmin - margin, ymin - margin};
    Canvas canvas(g, 1);
    for (const Box& b : boxes) canvas.box({b.xmin, b.ymin}, {b.xmax, b.ymax}, colours::kCorridor, 1.5, 0.8);
    for (const Vec2& p : waypoints) canvas.circle(p, 4 * res, {0.2, 0.2, 0.2}, 1.0, true);
    // The trajectory coloured by speed (blue slow, red fast).
    double vmax = 1e-9;
    for (double s = 0; s <= t.duration(); s += 0.02) vmax = std::max(vmax, std::hypot(t.evaluate(s, 1).x, t.evaluate(s, 1).y));
    for (double s = 0; s + 0.02 <= t.duration(); s += 0.02) {
        const Vec2 v = t.evaluate(s, 1);
        const double f = std::hypot(v.x, v.y) / vmax;
        canvas.segment(t.evaluate(s), t.evaluate(s + 0.02), {f, 0.2, 1.0 - f}, 2.5);
    }
    canvas.text(10, 20, "duration " + std::to_string(t.duration()).substr(0, 5) + " s, colour = speed (blue 0, red " +
                            std::to_string(vmax).substr(0, 4) + " m/s)", 14);
    canvas.write_png(path);
}

}  // namespace

nlohmann::json read_json_file(const std::string& path) {
    const std::string text = read_file(path);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
        throw InputError(path, line, "JSON syntax error");
    } catch (const nlohmann::json::out_of_range&) {
        // The parser's only other error (406): a number beyond the range of a double ("1e400").
        throw InputError(path, 0, "bad JSON: a number is not a finite double");
    }
}

void register_traj(CLI::App& app) {
    struct Opts {
        std::string corridor, waypoints, start_vel = "0,0", json, png, config;
        double max_speed = 0, max_accel = 0;
    };
    auto o = std::make_shared<Opts>();
    auto* cmd = app.add_subcommand("traj", "optimise a trajectory: Bernstein in a corridor (UGV) or minimum jerk through waypoints (UAV)");
    auto* corridor = cmd->add_option("--corridor", o->corridor, "JSON {\"boxes\": [[xmin, ymin, xmax, ymax], ...], \"start\": [x, y], \"goal\": [x, y]}");
    auto* waypoints = cmd->add_option("--waypoints", o->waypoints, "JSON {\"waypoints\": [[x, y], ...]} (the first is the start)");
    corridor->excludes(waypoints);
    cmd->add_option("--start-vel", o->start_vel, "start velocity VX,VY [m/s]")->capture_default_str();
    add_config_option(cmd, o->config);
    cmd->add_option("--max-speed", o->max_speed, "speed limit [m/s] (default: the configuration's ugv.max_speed_mps for a corridor, uav.max_speed_mps for waypoints)");
    cmd->add_option("--max-accel", o->max_accel, "acceleration limit [m/s^2] (default: ugv.max_accel_mps2, uav.max_accel_mps2)");
    cmd->add_option("--json", o->json, "output JSON")->required();
    cmd->add_option("--png", o->png, "picture of the trajectory");
    cmd->callback([o] {
        if (o->corridor.empty() == o->waypoints.empty()) throw InputError("command line", 0, "give exactly one of --corridor and --waypoints");
        const Vec2 v0 = parse_xy(o->start_vel, "--start-vel");
        const SimConfig config = scene_config(o->config, Scene{});
        auto limit = [](double given, double fallback, const char* name) {
            if (given == 0.0) return fallback;
            if (!(given > 0.0) || !std::isfinite(given)) throw InputError(name, 0, "must be positive");
            return given;
        };
        PiecewisePolynomial t;
        std::vector<Box> boxes;
        std::vector<Vec2> wp;
        double solve_ms = 0;
        if (!o->corridor.empty()) {
            const std::string& path = o->corridor;
            const nlohmann::json in = read_json_file(path);
            if (!in.is_object() || !in.contains("boxes") || !in["boxes"].is_array() || in["boxes"].empty())
                throw InputError(path, 0, "expected key 'boxes': a non-empty list of [xmin, ymin, xmax, ymax]");
            for (const auto& b : in["boxes"]) {
                if (!b.is_array() || b.size() != 4 || !std::all_of(b.begin(), b.end(), [](const auto& v) { return v.is_number(); }))
                    throw InputError(path, 0, "each box must be [xmin, ymin, xmax, ymax] numbers");
                Box box{b[0].get<double>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>()};
                if (!std::isfinite(box.xmin) || !std::isfinite(box.ymin) || !std::isfinite(box.xmax) || !std::isfinite(box.ymax))
                    throw InputError(path, 0, "a box has a coordinate that is not a finite number");
                if (!(box.xmin < box.xmax && box.ymin < box.ymax)) throw InputError(path, 0, "a box has xmin >= xmax or ymin >= ymax");
                boxes.push_back(box);
            }
            if (!in.contains("start") || !in.contains("goal")) throw InputError(path, 0, "expected keys 'start' and 'goal'");
            BernsteinParams p = ugv_trajectory_params(config.ugv);  // as `run` plans for the UGV
            p.max_speed_mps = limit(o->max_speed, p.max_speed_mps, "--max-speed");
            p.max_accel_mps2 = limit(o->max_accel, p.max_accel_mps2, "--max-accel");
            const BernsteinResult r = plan_bernstein_trajectory(boxes, json_xy(in["start"], path, "start"), v0, {0, 0},
                                                                json_xy(in["goal"], path, "goal"), p);
            if (!r.ok) throw InputError(path, 0, "no trajectory: " + r.failure);
            t = r.trajectory;
            solve_ms = r.solve_ms;
        } else {
            const std::string& path = o->waypoints;
            const nlohmann::json in = read_json_file(path);
            if (!in.is_object() || !in.contains("waypoints") || !in["waypoints"].is_array() || in["waypoints"].size() < 2)
                throw InputError(path, 0, "expected key 'waypoints': a list of at least two [x, y]");
            for (const auto& w : in["waypoints"]) wp.push_back(json_xy(w, path, "waypoint"));
            MinimumJerkParams p = uav_trajectory_params(config.uav);  // as `run` plans for the UAV
            p.max_speed_mps = limit(o->max_speed, p.max_speed_mps, "--max-speed");
            p.max_accel_mps2 = limit(o->max_accel, p.max_accel_mps2, "--max-accel");
            const auto t0 = std::chrono::steady_clock::now();
            const MinimumJerkResult r = plan_minimum_jerk(wp, v0, {0, 0}, p);
            solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            if (!r.ok) throw InputError(path, 0, "no trajectory: " + r.failure);
            t = r.trajectory;
        }
        nlohmann::json samples = nlohmann::json::array();
        double vmax = 0, amax = 0;
        bool inside = true;
        const int n = static_cast<int>(std::floor(t.duration() / 0.05 + 1e-9));
        for (int k = 0; k <= n + 1; ++k) {
            const double s = std::min(k * 0.05, t.duration());
            const Vec2 q = t.evaluate(s), v = t.evaluate(s, 1), a = t.evaluate(s, 2);
            samples.push_back({s, q.x, q.y, v.x, v.y});
            vmax = std::max(vmax, std::hypot(v.x, v.y));
            amax = std::max(amax, std::hypot(a.x, a.y));
            if (!boxes.empty()) inside = inside && std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) { return b.contains(q, 1e-6); });
            if (s >= t.duration()) break;
        }
        write_json(o->json, {{"duration_s", t.duration()},
                             {"pieces", t.pieces()},
                             {"max_speed_mps", vmax},
                             {"max_accel_mps2", amax},
                             {"jerk_cost", t.jerk_cost()},
                             {"solve_ms", solve_ms},
                             {"samples", samples},
                             {"inside_corridor", boxes.empty() ? nlohmann::json() : nlohmann::json(inside)}});
        if (!o->png.empty()) draw(boxes, wp, t, o->png);
    });
}

}  // namespace coex::cli
