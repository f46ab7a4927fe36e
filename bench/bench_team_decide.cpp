// The coordinator's per-frame work for a team (team/coordinator.hpp) on whole simulated runs of
// the generated worlds: every sensor frame's Coordinator::observe and Coordinator::decide,
// timed as the simulator calls them (sim/simulator.cpp). For each world it prints the median,
// p95 and max of
//   observe     the frame's update (frontiers, hopeless cells, the UAVs' kept components);
//   decide      the decision of the whole team, planning calls included;
//   planning    decisions in which at least one vehicle made a planning call;
//   coordinate  decide minus the wall-clock of its planning calls (PlanEvent::ms): the
//               coordinator's own work (claims, owners, triggers, consistency rules).
// The runs are those of `coexplore run --env E --seed S --ugvs N --uavs M` (the library's
// defaults, or --config FILE), cut at --time-limit.
//
//   bench_team_decide [--worlds maze,fence,random,outdoor] [--seeds 100,101,102] [--ugvs 2] [--uavs 2]
//                     [--time-limit 120] [--config FILE]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "coexplore/map/world_generators.hpp"
#include "coexplore/report/run_report.hpp"
#include "coexplore/sim/sim_config.hpp"
#include "coexplore/sim/simulator.hpp"

using namespace coex;

namespace {

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

// A whole-string number, or a one-line error naming the option.
double number(const char* option, const std::string& text) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size()) throw std::invalid_argument(std::string(option) + ": not a number: '" + text + "'");
    return v;
}

int whole(const char* option, const std::string& text) {
    const double v = number(option, text);
    if (v != std::floor(v) || v < 0 || v > 1e6) throw std::invalid_argument(std::string(option) + ": not a whole number from 0 to 10^6: '" + text + "'");
    return static_cast<int>(v);
}

struct Samples {
    std::vector<double> observe, decide, planning, coordinate;
    int plans = 0;
    double wall_s = 0;
};

std::string cell(const std::vector<double>& v) {
    const nlohmann::json s = timing_stats(v);
    if (v.empty()) return "             -";
    char b[64];
    std::snprintf(b, sizeof b, "%6.3f / %6.2f / %6.1f", s["median"].get<double>(), s["p95"].get<double>(), s["max"].get<double>());
    return b;
}

void print(const std::string& name, const Samples& s) {
    std::printf("%-10s %6zu %6d %6.1f | %s | %s | %s | %s\n", name.c_str(), s.decide.size(), s.plans, s.wall_s, cell(s.observe).c_str(), cell(s.decide).c_str(),
                cell(s.planning).c_str(), cell(s.coordinate).c_str());
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> worlds{"maze", "fence", "random", "outdoor"};
    std::vector<std::uint64_t> seeds{100, 101, 102};
    int ugvs = 2, uavs = 2;
    double time_limit = 120;
    std::string config_path;
    try {
        for (int i = 1; i < argc; ++i) {
            const bool has_value = i + 1 < argc;
            if (!std::strcmp(argv[i], "--worlds") && has_value) worlds = split(argv[++i]);
            else if (!std::strcmp(argv[i], "--seeds") && has_value) {
                seeds.clear();
                for (const std::string& s : split(argv[++i])) seeds.push_back(static_cast<std::uint64_t>(whole("--seeds", s)));
            } else if (!std::strcmp(argv[i], "--ugvs") && has_value) ugvs = whole("--ugvs", argv[++i]);
            else if (!std::strcmp(argv[i], "--uavs") && has_value) uavs = whole("--uavs", argv[++i]);
            else if (!std::strcmp(argv[i], "--time-limit") && has_value) time_limit = number("--time-limit", argv[++i]);
            else if (!std::strcmp(argv[i], "--config") && has_value) config_path = argv[++i];
            else {
                std::fprintf(stderr,
                             "usage: bench_team_decide [--worlds maze,fence,random,outdoor] [--seeds 100,101,102] [--ugvs N] [--uavs M] [--time-limit S] [--config FILE]\n");
                return 2;
            }
        }
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "bench_team_decide: %s\n", e.what());
        return 2;
    }
    if (ugvs < 0 || uavs < 0 || ugvs + uavs == 0 || !(time_limit > 0) || seeds.empty() || worlds.empty()) {
        std::fprintf(stderr, "bench_team_decide: need a team (--ugvs, --uavs >= 0, not both 0), seeds, worlds and a positive --time-limit\n");
        return 2;
    }
    for (const std::string& w : worlds)
        if (std::find(environment_names().begin(), environment_names().end(), w) == environment_names().end()) {
            std::fprintf(stderr, "bench_team_decide: --worlds: unknown world '%s' (expected maze, fence, random or outdoor)\n", w.c_str());
            return 2;
        }
    try {
        const SimConfig base = config_path.empty() ? SimConfig{} : load_sim_config(config_path);
        std::printf("team %d+%d, seeds", ugvs, uavs);
        for (std::uint64_t s : seeds) std::printf(" %llu", static_cast<unsigned long long>(s));
        std::printf(", %.0f s of simulated time at most; ms per sensor frame: median / p95 / max\n", time_limit);
        std::printf("%-10s %6s %6s %6s | %-22s | %-22s | %-22s | %-22s\n", "world", "frames", "plans", "wall s", "observe", "decide", "decide with plans",
                    "coordinate (no plans)");
        Samples all;
        for (const std::string& world_name : worlds) {
            Samples w;
            for (std::uint64_t seed : seeds) {
                RunOptions o;
                o.config = base.for_world(world_name);
                o.config.sim.time_limit_s = time_limit;
                o.ugvs = ugvs;
                o.uavs = uavs;
                o.mode = ugvs == 0 ? TeamMode::UavOnly : (uavs == 0 ? TeamMode::UgvOnly : TeamMode::Collab);
                o.on_frame = [&](const FrameRecord& f) {
                    const double decide = f.result.decision_ms.back();
                    double planning = 0;
                    int plans = 0;
                    for (const Decision& d : f.decisions)
                        if (d.plan) {
                            planning += d.plan->ms;
                            ++plans;
                        }
                    w.decide.push_back(decide);
                    w.coordinate.push_back(std::max(0.0, decide - planning));
                    if (plans > 0) w.planning.push_back(decide);
                    w.plans += plans;
                };
                const World world = generate_world(world_name, seed);
                const auto t0 = std::chrono::steady_clock::now();
                const RunResult r = run_exploration(world, o);
                w.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                w.observe.insert(w.observe.end(), r.observe_ms.begin(), r.observe_ms.end());
            }
            print(world_name, w);
            all.observe.insert(all.observe.end(), w.observe.begin(), w.observe.end());
            all.decide.insert(all.decide.end(), w.decide.begin(), w.decide.end());
            all.planning.insert(all.planning.end(), w.planning.begin(), w.planning.end());
            all.coordinate.insert(all.coordinate.end(), w.coordinate.begin(), w.coordinate.end());
            all.plans += w.plans;
            all.wall_s += w.wall_s;
        }
        if (worlds.size() > 1) print("all", all);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_team_decide: %s\n", e.what());
        return 3;
    }
    return 0;
}
