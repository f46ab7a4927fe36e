#include "coexplore/report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "coexplore/report/map_render.hpp"
#include "coexplore/util/atomic_file.hpp"
#include "coexplore/util/error.hpp"

namespace coex {

nlohmann::json timing_stats(const std::vector<double>& ms) {
    if (ms.empty()) return {{"mean", nullptr}, {"median", nullptr}, {"p95", nullptr}, {"max", nullptr}, {"count", 0}};
    std::vector<double> v = ms;
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v) sum += x;
    auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5)))]; };
    return {{"mean", sum / static_cast<double>(v.size())}, {"median", at(0.5)}, {"p95", at(0.95)}, {"max", v.back()}, {"count", v.size()}};
}

nlohmann::json run_summary_json(const RunResult& r, TeamMode mode, PlannerKind planner, std::uint64_t seed) {
    nlohmann::json collisions = nlohmann::json::array();
    for (const Collision& c : r.collisions)
        collisions.push_back({{"t_s", c.t_s},
                              {"vehicle", r.vehicles[c.vehicle].name},
                              {"with", c.other < 0 ? std::string("obstacle") : r.vehicles[c.other].name},
                              {"position", {c.position.x, c.position.y}}});
    nlohmann::json planning = nlohmann::json::object(), length = nlohmann::json::object(), events = nlohmann::json::object();
    nlohmann::json start = nlohmann::json::object();
    for (const VehicleLog& v : r.vehicles) {
        start[v.name] = {v.start.x, v.start.y};
        planning[v.name] = timing_stats(v.planning.ms);
        length[v.name] = v.path_length_m;
        nlohmann::json reasons = nlohmann::json::object();
        for (const auto& [failure, count] : v.failure_reasons) reasons[to_string(failure)] = count;
        events[v.name] = {{"replans", v.replans},
                          {"plan_failures", v.plan_failures},
                          {"emergency_stops", v.emergency_stops},
                          {"failure_reasons", reasons}};
    }
    nlohmann::json out = {{"mode", to_string(mode)},
            {"planner", to_string(planner)},
            {"world", r.world},
            {"seed", seed},
            {"t95_s", r.t95_s ? nlohmann::json(*r.t95_s) : nlohmann::json()},
            {"final_progress", r.final_progress},
            {"observable", observable_json(r)},
            {"coverage", coverage_json(r)},
            {"sim_time_s", r.sim_time_s},
            {"end_reason", to_string(r.end_reason)},
            {"team", {{"ugvs", r.count(VehicleKind::Ground)}, {"uavs", r.count(VehicleKind::Aerial)}}},
            {"start", start},
            {"collisions", r.collisions.size()},
            {"collision_events", collisions},
            {"planning_ms", planning},
            {"decision_ms", timing_stats(r.decision_ms)},
            {"observable_ms", r.observable.ms},
            {"path_length_m", length},
            {"planner_events", events},
            {"field_iterations_mean", r.field_iterations_mean},
            {"field_cg_iterations_mean", r.field_cg_iterations_mean}};
    if (r.end_reason == EndReason::Exhausted) out["blocked"] = blocked_json(r);
    return out;
}

nlohmann::json observable_json(const RunResult& r) {
    nlohmann::json out = {{"team", r.observable.team}};
    if (r.count(VehicleKind::Ground) > 0) out["ugv"] = r.observable.ugv;
    if (r.count(VehicleKind::Aerial) > 0) out["uav"] = r.observable.uav;
    return out;
}

nlohmann::json coverage_json(const RunResult& r) {
    const ProgressSample last = r.progress.empty() ? ProgressSample{} : r.progress.back();
    nlohmann::json out = {{"team", last.coverage}};
    if (r.count(VehicleKind::Ground) > 0) out["ugv"] = last.coverage_ugv;
    if (r.count(VehicleKind::Aerial) > 0) out["uav"] = last.coverage_uav;
    return out;
}

nlohmann::json blocked_json(const RunResult& r) {
    nlohmann::json out = nlohmann::json::object();
    for (std::size_t k = 0; k < r.vehicles.size(); ++k) {
        const PlanEvent* last = nullptr;
        for (const PlanEvent& e : r.plans)
            if (e.vehicle_index == static_cast<int>(k)) last = &e;
        nlohmann::json v = {{"failure", last ? to_string(last->failure) : "never planned"}};
        if (last) {
            v["t_s"] = last->t_s;
            v["position"] = {last->position.x, last->position.y};
        }
        out[r.vehicles[k].name] = v;
    }
    return out;
}

void draw_trajectories(const World& world, const RunResult& r, const std::string& png, const std::string& title) {
    const GridGeometry& g = world.geometry();
    Canvas canvas(g, default_pixels_per_cell(g), 30);
    for (int i = 0; i < g.size(); ++i)
        if (r.final_belief.state(i) == CellState::Unknown) {
            // Orange: the team could have observed it (the observable reference) but did not.
            const bool missed = i < static_cast<int>(r.observable_cells.size()) && r.observable_cells[i];
            canvas.cell(i, missed ? Rgb{1.0, 0.6, 0.2} : Rgb{0.85, 0.85, 0.88});
        }
    paint_world(canvas, world, 0.25);
    paint_belief(canvas, r.final_belief);
    // One colour per vehicle (UGVs blues, UAVs reds), a legend under the title when there are more than two.
    int ugv_k = 0, uav_k = 0;
    double legend_x = 30;
    for (const VehicleLog& v : r.vehicles) {
        const bool ground = v.kind == VehicleKind::Ground;
        const int k = ground ? ugv_k++ : uav_k++;
        const Rgb c = vehicle_colour(v.kind, k);
        canvas.polyline(v.track, c, ground ? 2.5 : 2.0, ground ? 1.0 : 0.85);
        if (r.vehicles.size() > 2) {
            canvas.circle(v.start, 0.15, c, 1.0, true);
            canvas.text(legend_x, 40, v.name, 13, c);
            legend_x += 12.0 * static_cast<double>(v.name.size()) + 10;
        }
    }
    canvas.circle(world.start(), 0.25, {0, 0, 0}, 1.0, true);
    canvas.text(30, 20, title, 15);
    canvas.write_png(png);
}

void write_run_outputs(const std::string& dir, const World& world, const RunResult& r, TeamMode mode, PlannerKind planner,
                       std::uint64_t seed) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir, 0, "cannot create the output folder: " + ec.message());
    write_file_atomically(dir + "/summary.json", run_summary_json(r, mode, planner, seed).dump(2) + "\n");
    std::ostringstream csv;
    csv << "time_s,progress,progress_ugv,progress_uav,coverage,coverage_ugv,coverage_uav\n";
    for (const ProgressSample& p : r.progress)
        csv << p.t_s << "," << p.total << "," << p.ugv << "," << p.uav << "," << p.coverage << "," << p.coverage_ugv << "," << p.coverage_uav << "\n";
    write_file_atomically(dir + "/progress.csv", csv.str());
    std::ostringstream plans;
    plans << "time_s,vehicle,x,y,selector,outcome,target_x,target_y,duration_s,ms,failure\n";
    for (const PlanEvent& e : r.plans)
        plans << e.t_s << "," << r.vehicles[e.vehicle_index].name << "," << e.position.x << "," << e.position.y << "," << to_string(e.selector) << ","
              << to_string(e.outcome) << "," << e.target.x << "," << e.target.y << "," << e.duration_s << "," << e.ms << ",\"" << to_string(e.failure)
              << "\"\n";
    write_file_atomically(dir + "/plans.csv", plans.str());
    std::ostringstream title;
    title.precision(4);
    title << r.world << " " << to_string(mode) << " (" << to_string(planner) << "): T95 = ";
    if (r.t95_s) title << *r.t95_s << " s"; else title << "not reached";
    if (!r.progress.empty()) title << ", coverage " << r.progress.back().coverage;
    title << (r.vehicles.size() > 2 ? ", UGVs blue, UAVs red" : ", UGV blue, UAV red");
    draw_trajectories(world, r, dir + "/trajectories.png", title.str());
    const GridGeometry& g = world.geometry();
    Canvas canvas(g, default_pixels_per_cell(g));
    for (int i = 0; i < g.size(); ++i)
        if (r.final_belief.state(i) == CellState::Unknown) {
            // Orange: the team could have observed it (the observable reference) but did not.
            const bool missed = i < static_cast<int>(r.observable_cells.size()) && r.observable_cells[i];
            canvas.cell(i, missed ? Rgb{1.0, 0.6, 0.2} : Rgb{0.85, 0.85, 0.88});
        }
    paint_belief(canvas, r.final_belief);
    canvas.write_png(dir + "/final_map.png");
}

}  // namespace coex
