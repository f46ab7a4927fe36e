#!/usr/bin/env python3
"""Teams of several vehicles: T95 against team size, the paper's planner and the nearest-frontier
baseline of the same size, on generated worlds of a chosen size.

    scripts/teams.py --out DIR                                  # 40 m x 40 m maze, fence, random;
                                                                # teams 1+1, 2+2, 3+3; seeds 1-3
    scripts/teams.py --out DIR --teams 1+0,0+1,1+1,2+1,1+2,2+2,3+3 --size 20,20 --envs maze,fence,random,outdoor

A team N+M is N UGVs and M UAVs (`run --ugvs N --uavs M`). Uses build/coexplore, or the binary
named by COEX_TOOL. Writes DIR/<env>_<size>_<team>_<planner>_<seed>/ (each run's outputs),
DIR/teams.tsv (one line per run) and DIR/teams.md (mean T95 per world and team, its ratio to
the 1+1 team of the same planner, the paper's planner against the baseline, collisions).
A run that does not reach 95 % counts at its simulated time and is marked.
"""
import argparse, json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

TOOL = os.environ.get("COEX_TOOL", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "coexplore"))


def run(job):
    env, size, team, planner, seed, out = job
    ugvs, uavs = team.split("+")
    mode = "collab" if int(ugvs) and int(uavs) else ("ugv" if int(ugvs) else "uav")
    args = [TOOL, "run", "--env", env, "--seed", str(seed), "--ugvs", ugvs, "--uavs", uavs, "--mode", mode, "--planner", planner, "--out", out]
    if size:
        args += ["--size", size]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"teams.py: {' '.join(args)} failed: {r.stderr.strip()}")
    return json.load(open(os.path.join(out, "summary.json")))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--envs", default="maze,fence,random")
    ap.add_argument("--size", default="40,40", help="W,H [m]; empty: the paper's")
    ap.add_argument("--teams", default="1+1,2+2,3+3")
    ap.add_argument("--planners", default="paper,nearest")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    tag = a.size.replace(",", "x") if a.size else "paper"
    jobs = [(e, a.size, t, p, s, os.path.join(a.out, f"{e}_{tag}_{t}_{p}_{s}"))
            for e in a.envs.split(",") for t in a.teams.split(",") for p in a.planners.split(",")
            for s in range(a.first_seed, a.first_seed + a.seeds)]
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(run, jobs))
    rows = []
    with open(os.path.join(a.out, "teams.tsv"), "w") as f:
        f.write("env\tsize\tteam\tplanner\tseed\tt95_s\tfinal_progress\tsim_time_s\tcollisions\n")
        for (e, size, t, p, s, _), j in zip(jobs, results):
            t95 = j["t95_s"]
            rows.append((e, t, p, s, t95 if t95 is not None else j["sim_time_s"], t95 is None, j["collisions"]))
            f.write(f"{e}\t{tag}\t{t}\t{p}\t{s}\t{t95}\t{j['final_progress']}\t{j['sim_time_s']}\t{j['collisions']}\n")
    mean = lambda v: sum(v) / len(v) if v else float("nan")
    lines = [f"T95 [s], mean over seeds {a.first_seed}-{a.first_seed + a.seeds - 1}, worlds {tag} "
             "(* some runs did not reach 95 %: counted at their simulated time); ratio: to the 1+1 team of the same planner.", "",
             "| world | team | paper T95 | ratio | nearest T95 | ratio | paper vs nearest | collisions |", "|---|---|---|---|---|---|---|---|"]
    for e in a.envs.split(","):
        base = {p: mean([r[4] for r in rows if r[0] == e and r[1] == "1+1" and r[2] == p]) for p in a.planners.split(",")}
        for t in a.teams.split(","):
            cell = {}
            for p in a.planners.split(","):
                sel = [r for r in rows if r[0] == e and r[1] == t and r[2] == p]
                m = mean([r[4] for r in sel])
                cell[p] = (m, any(r[5] for r in sel), m / base[p] if base.get(p) == base.get(p) and base[p] else float("nan"))
            coll = sum(r[6] for r in rows if r[0] == e and r[1] == t)
            fmt = lambda p: (f"{cell[p][0]:.1f}{'*' if cell[p][1] else ''} | {cell[p][2]:.2f}" if p in cell else "- | -")
            vs = f"{100 * (1 - cell['paper'][0] / cell['nearest'][0]):.1f} % faster" if "paper" in cell and "nearest" in cell else "-"
            lines.append(f"| {e} | {t} | {fmt('paper')} | {fmt('nearest')} | {vs} | {coll} |")
    open(os.path.join(a.out, "teams.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
