#!/usr/bin/env python3
"""Team, UGV-alone and UAV-alone runs over several seeds: T95 means and the mean eta_col.

eta_col varies a lot from seed to seed (0.65 to 1.5), so judge a change on 6 seeds or more,
always against alone runs of the same code:

    scripts/eta_experiment.py --out /tmp/base                       # seeds 1-6, all environments
    scripts/eta_experiment.py --out /tmp/try --config my.yaml --modes collab --alone-from /tmp/base

Seeds are --first-seed .. --first-seed + --seeds - 1 (default 1-6). Uses build/coexplore (run
`make build` first), or the binary named by the environment variable COEX_TOOL (copy the build
there to keep a long batch on one version while you rebuild); writes DIR/<env>_<seed>_<mode>/
and DIR/t95.json.
"""
import argparse, itertools, json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor

ENVS = ["maze", "fence", "random", "outdoor"]
TOOL = os.environ.get("COEX_TOOL", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "coexplore"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--envs", default=",".join(ENVS))
    ap.add_argument("--modes", default="collab,ugv,uav")
    ap.add_argument("--config")
    ap.add_argument("--alone-from", help="a previous --out whose ugv and uav runs to compare with")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    envs, modes, seeds = a.envs.split(","), a.modes.split(","), range(a.first_seed, a.first_seed + a.seeds)

    def run(job):
        env, seed, mode = job
        out = os.path.join(a.out, f"{env}_{seed}_{mode}")
        cmd = [TOOL, "run", "--env", env, "--seed", str(seed), "--mode", mode, "--out", out]
        if a.config:
            cmd += ["--config", a.config]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(os.path.join(out, "summary.json")) as f:
            return f"{env}_{seed}_{mode}", json.load(f)["t95_s"]

    with ThreadPoolExecutor(a.jobs) as pool:
        t95 = dict(pool.map(run, itertools.product(envs, seeds, modes)))
    with open(os.path.join(a.out, "t95.json"), "w") as f:
        json.dump(t95, f, indent=1)
    alone = t95
    if a.alone_from:
        with open(os.path.join(a.alone_from, "t95.json")) as f:
            alone = json.load(f)
    print("| environment | T95 team | T95 UGV | T95 UAV | eta_col (mean of seeds) |\n|---|---|---|---|---|")
    for env in envs:
        team, ugv, uav, eta = [], [], [], []
        for s in seeds:
            t, u, v = t95.get(f"{env}_{s}_collab"), alone.get(f"{env}_{s}_ugv"), alone.get(f"{env}_{s}_uav")
            if t is None or u is None or v is None:
                continue  # a run that never reached 95 %
            team.append(t), ugv.append(u), uav.append(v), eta.append((1 / t) / (1 / u + 1 / v))
        if eta:
            mean = lambda xs: sum(xs) / len(xs)
            print(f"| {env} | {mean(team):.1f} | {mean(ugv):.1f} | {mean(uav):.1f} | {mean(eta):.3f} ({len(eta)} seeds) |")
        else:
            print(f"| {env} | - | - | - | no seed with all three T95 |")


if __name__ == "__main__":
    sys.exit(main())
