#!/usr/bin/env python3
"""Teams of several vehicles: T95 against team size, the paper's planner and the nearest-frontier
baseline of the same size, on generated worlds of a chosen size.

    scripts/teams.py --out DIR                                  # 40 m x 40 m maze, fence, random;
                                                                # teams 1+1, 2+2, 3+3; seeds 1-3
    scripts/teams.py --out DIR --teams 1+0,0+1,1+1,2+1,1+2,2+2,3+3 --size 20,20 --envs maze,fence,random,outdoor
    scripts/teams.py --out DIR --from-tsv                        # no runs: table and plot from DIR/teams.tsv

A team N+M is N UGVs and M UAVs (`run --ugvs N --uavs M`). Uses build/coexplore, or the binary
named by COEX_TOOL. Writes DIR/<env>_<size>_<team>_<planner>_<seed>/ (each run's outputs),
DIR/teams.tsv (one line per run), DIR/teams.md (mean T95 per world and team, its ratio to
the 1+1 team of the same planner, the paper's planner against the baseline, collisions) and
DIR/teams.svg (the plot of mean T95 against team size: one panel per world, one line per
planner, the teams in the order given, the run-to-run range as a bar).
A run that does not reach 95 % counts at its simulated time and is marked.
"""
import argparse, json, math, os, subprocess, sys
from xml.sax.saxutils import escape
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


def team_size(team):
    ugvs, uavs = team.split("+")
    return int(ugvs) + int(uavs)


def plot_svg(rows, envs, teams, planners, title):
    """The plot of T95 against team size as an SVG document (a string).

    rows: (env, team, planner, seed, t95_s, reached_95_missing, collisions) as main() collects
    them. One panel per world; x: the teams in the order given (labelled N+M, with the team
    size); y: T95 [s] from 0, the mean over seeds as a point on the planner's line, the range
    over seeds as a vertical bar; a mean over runs of which some did not reach 95 % is an open
    circle. Teams without runs leave a gap in the line.
    """
    pw, ph, left, top, bottom, gap = 330, 260, 58, 46, 52, 56
    colours = {"paper": "#1f5fbf", "nearest": "#c2410c"}
    fallback = ["#15803d", "#7e22ce", "#a16207"]
    width = left + len(envs) * (pw + gap)
    height = top + ph + bottom + 22 * len(planners) + 20
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{width / 2}" y="20" text-anchor="middle" font-size="14">{escape(title)}</text>']
    cell = {}
    for e in envs:
        for t in teams:
            for p in planners:
                sel = [r for r in rows if r[0] == e and r[1] == t and r[2] == p]
                if sel:
                    v = [r[4] for r in sel]
                    cell[(e, t, p)] = (sum(v) / len(v), min(v), max(v), any(r[5] for r in sel))
    for k, e in enumerate(envs):
        x0 = left + k * (pw + gap)
        vals = [c[2] for (ee, _, _), c in cell.items() if ee == e]
        ymax = max(vals) if vals else 1.0
        step = 10 ** math.floor(math.log10(ymax)) if ymax > 0 else 1.0
        while ymax / step > 5:
            step *= 2
        top_value = step * math.ceil(ymax / step) if ymax > 0 else 1.0
        px = lambda i: x0 + pw * (i + 0.5) / len(teams)
        py = lambda v: top + ph * (1 - v / top_value)
        out.append(f'<rect x="{x0}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>')
        out.append(f'<text x="{x0 + pw / 2}" y="{top - 8}" text-anchor="middle">{escape(e)}</text>')
        v = 0.0
        while v <= top_value + 1e-9:
            out.append(f'<line x1="{x0}" y1="{py(v):.1f}" x2="{x0 + pw}" y2="{py(v):.1f}" stroke="#ddd"/>')
            out.append(f'<text x="{x0 - 6}" y="{py(v) + 4:.1f}" text-anchor="end">{v:g}</text>')  # each panel its own scale
            v += step
        for i, t in enumerate(teams):
            out.append(f'<text x="{px(i):.1f}" y="{top + ph + 16}" text-anchor="middle">{escape(t)}</text>')
            out.append(f'<text x="{px(i):.1f}" y="{top + ph + 30}" text-anchor="middle" fill="#666">{team_size(t)}</text>')
        for j, p in enumerate(planners):
            colour = colours.get(p, fallback[j % len(fallback)])
            segment = []
            for i, t in enumerate(teams + [None]):
                c = cell.get((e, t, p)) if t is not None else None
                if c is None:
                    if len(segment) > 1:
                        out.append(f'<polyline class="line" data-env="{escape(e)}" data-planner="{escape(p)}" fill="none" stroke="{colour}" stroke-width="2" points="'
                                   + " ".join(f"{x:.1f},{y:.1f}" for x, y in segment) + '"/>')
                    segment = []
                    continue
                x, y = px(i), py(c[0])
                segment.append((x, y))
                out.append(f'<line x1="{x:.1f}" y1="{py(c[1]):.1f}" x2="{x:.1f}" y2="{py(c[2]):.1f}" stroke="{colour}" stroke-width="1"/>')
                fill = "white" if c[3] else colour
                out.append(f'<circle class="mean" data-env="{escape(e)}" data-team="{escape(t)}" data-planner="{escape(p)}" data-t95="{c[0]:.3f}" '
                           f'cx="{x:.1f}" cy="{y:.1f}" r="4" fill="{fill}" stroke="{colour}"/>')
    out.append(f'<text x="{left - 44}" y="{top + ph / 2}" transform="rotate(-90 {left - 44} {top + ph / 2})" text-anchor="middle">T95 [s]</text>')
    out.append(f'<text x="{width / 2}" y="{top + ph + 46}" text-anchor="middle">team: UGVs+UAVs, and its size</text>')
    for j, p in enumerate(planners):
        colour = colours.get(p, fallback[j % len(fallback)])
        y = top + ph + bottom + 22 * j + 8
        out.append(f'<line x1="{left}" y1="{y}" x2="{left + 30}" y2="{y}" stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{left + 38}" y="{y + 4}">{escape(p)}</text>')
    out.append(f'<text x="{left}" y="{top + ph + bottom + 22 * len(planners) + 10}" fill="#444">'
               'point: mean over seeds; bar: their range; open circle: a run did not reach 95 % (counted at its simulated time)</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def read_tsv(path):
    """The rows of a teams.tsv that main() wrote, and its worlds, teams, planners (in the order
    of the file) and seeds. Exits with a one-line error naming the file (and line) if it is not
    one."""
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        sys.exit(f"teams.py: {path}: {e.strerror}")
    header = "env\tsize\tteam\tplanner\tseed\tt95_s\tfinal_progress\tsim_time_s\tcollisions"
    if not lines or lines[0] != header:
        sys.exit(f"teams.py: {path}:1: not a teams.tsv (expected the header {header!r})")
    rows, tags, order = [], set(), ([], [], [])
    for n, line in enumerate(lines[1:], start=2):
        f = line.split("\t")
        try:
            if len(f) != 9:
                raise ValueError(f"{len(f)} fields, expected 9")
            e, tag, t, p = f[0], f[1], f[2], f[3]
            team_size(t)
            seed, sim_time, collisions = int(f[4]), float(f[7]), int(f[8])
            t95 = None if f[5] == "None" else float(f[5])
        except ValueError as err:
            sys.exit(f"teams.py: {path}:{n}: {err}")
        tags.add(tag)
        for lst, v in zip(order, (e, t, p)):
            if v not in lst:
                lst.append(v)
        rows.append((e, t, p, seed, t95 if t95 is not None else sim_time, t95 is None, collisions))
    if not rows:
        sys.exit(f"teams.py: {path}: no runs")
    return rows, ",".join(sorted(tags)), order[0], order[1], order[2], sorted({r[3] for r in rows})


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
    ap.add_argument("--from-tsv", action="store_true", help="no runs: the table and the plot again from DIR/teams.tsv")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    tag = a.size.replace(",", "x") if a.size else "paper"
    jobs = [(e, a.size, t, p, s, os.path.join(a.out, f"{e}_{tag}_{t}_{p}_{s}"))
            for e in a.envs.split(",") for t in a.teams.split(",") for p in a.planners.split(",")
            for s in range(a.first_seed, a.first_seed + a.seeds)]
    rows = []
    if a.from_tsv:
        rows, tag, envs, team_list, planners, seeds = read_tsv(os.path.join(a.out, "teams.tsv"))
        a.envs, a.teams, a.planners = ",".join(envs), ",".join(team_list), ",".join(planners)
        a.first_seed, a.seeds = min(seeds), max(seeds) - min(seeds) + 1
    else:
        with ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(run, jobs))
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
    title = f"T95 against team size, worlds {tag}, mean over seeds {a.first_seed}-{a.first_seed + a.seeds - 1}"
    svg = plot_svg(rows, a.envs.split(","), a.teams.split(","), a.planners.split(","), title)
    open(os.path.join(a.out, "teams.svg"), "w").write(svg)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
