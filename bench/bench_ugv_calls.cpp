// The UGV's whole planning call on recorded real calls (ugv/ugv_call_log.hpp): every call of a
// run replayed in order on one planner, so warm starts are as in the run. Prints mean, p95 and
// max per stage and per file; --plans FILE writes what each call decided (target, path length,
// trajectory duration, QP attempts, failed ones, stretch level) to compare two builds' decisions.
// --threads 2 (the default, as `run` with team.parallel_planning) factorises the field's two
// halves and solves the trajectory's two axes at once on a second thread; 1: on this one.
//
//   bench_ugv_calls [--repeat K] [--plans FILE] [--solver auto|direct|multigrid|sor] [--threads 1|2] CALLS.bin...
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "coexplore/frontier/frontier_map.hpp"
#include "coexplore/traj/bernstein_trajectory.hpp"
#include "coexplore/ugv/ugv_call_log.hpp"
#include "coexplore/ugv/ugv_planner.hpp"
#include "coexplore/util/error.hpp"

using namespace coex;

namespace {

struct Stages {
    std::vector<double> setup, field, path, traj, total;
};

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
    return v[std::min(k, v.size() - 1)];
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
    int repeat = 1, threads = 2;
    std::string plans_path, solver = "direct";
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--plans") && i + 1 < argc) plans_path = argv[++i];
        else if (!std::strcmp(argv[i], "--solver") && i + 1 < argc) solver = argv[++i];
        else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
        else files.push_back(argv[i]);
    }
    if (files.empty() || (threads != 1 && threads != 2)) {
        std::fprintf(stderr, "usage: bench_ugv_calls [--repeat K] [--plans FILE] [--solver auto|direct|multigrid|sor] [--threads 1|2] CALLS.bin...\n");
        return 2;
    }
    FieldSolver field_solver = FieldSolver::Direct;
    try {
        field_solver = parse_field_solver(solver);  // before any output
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_ugv_calls: --solver: %s\n", e.what());
        return 3;
    }
#ifdef COEX_HAS_TRAJECTORY_WORKER
    std::unique_ptr<WorkerThread> worker;
    if (threads == 2) worker = std::make_unique<WorkerThread>();
#endif
    std::ofstream plans_out;
    if (!plans_path.empty()) plans_out.open(plans_path);
    std::printf("%-28s %6s | %-22s | %-22s | %-22s | %-22s | %-22s | %5s %5s %6s %6s\n", "calls (mean / p95 / max ms)", "n", "setup", "field",
                "path+corridor", "trajectory", "total", "ok", "traj", "qp/cal", "it/cal");
    try {
        for (const std::string& file : files) {
            Stages st;
            int n = 0, reached = 0, traj_ok = 0;
            long long qp_attempts = 0, qp_iterations = 0;
            for (int rep = 0; rep < repeat; ++rep) {
                UgvCallReader reader(file);
                UgvPlannerParams pp;
                pp.radius_m = reader.params().planning_radius_m;
                pp.solver = field_solver;
                UgvPlanner planner(pp);
#ifdef COEX_HAS_UGV_PLANNER_WORKER
                planner.use_worker(worker.get());
#endif
                BernsteinParams bp;
                bp.max_speed_mps = reader.params().max_speed_mps;
                bp.max_accel_mps2 = reader.params().max_accel_mps2;
                bp.allocation_fraction = reader.params().allocation_fraction;
                bp.max_piece_duration_s = reader.params().max_piece_duration_s;
                UgvCall call;
                FrontierMap frontiers;
#ifdef COEX_HAS_BERNSTEIN_WARM_START
                BernsteinWarmStart ladder;
#endif
                while (reader.next(call)) {
                    frontiers.recompute(call.belief);  // the simulator keeps frontiers up to date outside the call
                    const auto t0 = std::chrono::steady_clock::now();
                    const std::vector<std::uint8_t>* leave_out = call.claimed ? &*call.claimed : &call.ignored;
                    UgvPlan plan = planner.plan(call.belief, frontiers, call.p, leave_out);
                    double setup = plan.stats.ms_setup, field = plan.stats.ms_field, path = plan.stats.ms_path + plan.stats.ms_corridor;
                    if (!plan.reached_frontier && call.claimed) {
                        plan = planner.plan(call.belief, frontiers, call.p, &call.ignored);
                        setup += plan.stats.ms_setup;
                        field += plan.stats.ms_field;
                        path += plan.stats.ms_path + plan.stats.ms_corridor;
                    }
                    double traj_ms = 0, duration = 0, level = -1;
                    int attempts = 0, failed = 0;
                    bool ok = false;
                    if (plan.reached_frontier && !plan.corridor.empty()) {
#ifdef COEX_HAS_BERNSTEIN_WARM_START
#ifdef COEX_HAS_TRAJECTORY_WORKER
                        const BernsteinResult r = plan_bernstein_trajectory(plan.corridor, call.p, call.v, call.a, plan.path.back(), bp, &ladder,
                                                                            worker.get());
#else
                        const BernsteinResult r = plan_bernstein_trajectory(plan.corridor, call.p, call.v, call.a, plan.path.back(), bp, &ladder);
#endif
#else
                        const BernsteinResult r = plan_bernstein_trajectory(plan.corridor, call.p, call.v, call.a, plan.path.back(), bp);
#endif
                        traj_ms = r.solve_ms;
                        ok = r.ok;
                        attempts = r.attempts - r.skipped;
                        failed = r.retries - r.skipped;
                        level = r.stretch_level;
                        if (ok) duration = r.trajectory.duration();
                        qp_attempts += r.retries - r.skipped + (ok ? 1 : 0);
                        qp_iterations += r.qp_iterations;
                    }
                    const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                    st.setup.push_back(setup);
                    st.field.push_back(field);
                    st.path.push_back(path);
                    st.traj.push_back(traj_ms);
                    st.total.push_back(total);
                    ++n;
                    reached += plan.reached_frontier;
                    traj_ok += ok;
                    if (rep == 0 && plans_out)
                        plans_out << file << ' ' << call.t_s << ' ' << plan.reached_frontier << ' ' << plan.target.x << ' ' << plan.target.y << ' '
                                  << plan.path_length_m << ' ' << plan.descent_path.size() << ' ' << ok << ' ' << duration << ' ' << to_string(plan.stats.solver) << ' '
                                  << plan.stats.direct.unknowns << ' ' << plan.stats.direct.factor_nonzeros << ' ' << field << ' ' << traj_ms << ' ' << attempts << ' ' << failed
                                  << ' ' << level << '\n';
                }
            }
            auto col = [](const std::vector<double>& v) {
                char b[64];
                std::snprintf(b, sizeof b, "%6.2f / %6.2f / %6.1f", mean(v), percentile(v, 0.95), v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()));
                return std::string(b);
            };
            std::string name = file.substr(file.find_last_of('/') + 1);
            std::printf("%-28s %6d | %s | %s | %s | %s | %s | %5d %5d %6.2f %6.1f\n", name.c_str(), n / repeat, col(st.setup).c_str(), col(st.field).c_str(),
                        col(st.path).c_str(), col(st.traj).c_str(), col(st.total).c_str(), reached / repeat, traj_ok / repeat,
                        n ? static_cast<double>(qp_attempts) / n : 0.0, n ? static_cast<double>(qp_iterations) / n : 0.0);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_ugv_calls: %s\n", e.what());
        return 3;
    }
    return 0;
}
