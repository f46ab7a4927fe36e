#!/usr/bin/env python3
"""Tests of scripts/teams.py: the plot of T95 against team size (plot_svg) and the reading of teams.tsv
(read_tsv), on hand-made rows and files."""
import importlib.util, os, unittest
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("teams", os.path.join(HERE, "..", "..", "scripts", "teams.py"))
teams = importlib.util.module_from_spec(spec)
spec.loader.exec_module(teams)
NS = "{http://www.w3.org/2000/svg}"


def row(env, team, planner, seed, t95, missed=False):
    return (env, team, planner, seed, t95, missed, 0)


def parse(svg):
    return ET.fromstring(svg)


class TeamsPlot(unittest.TestCase):
    def test_one_line_per_world_and_planner_one_point_per_team(self):
        rows = [row(e, t, p, s, 100.0 / teams.team_size(t) + s) for e in ("maze", "fence") for t in ("1+1", "2+2", "3+3")
                for p in ("paper", "nearest") for s in (1, 2)]
        root = parse(teams.plot_svg(rows, ["maze", "fence"], ["1+1", "2+2", "3+3"], ["paper", "nearest"], "t"))
        lines = [e for e in root.iter(NS + "polyline")]
        self.assertEqual(sorted((l.get("data-env"), l.get("data-planner")) for l in lines),
                         sorted((e, p) for e in ("maze", "fence") for p in ("paper", "nearest")))
        for l in lines:
            self.assertEqual(len(l.get("points").split()), 3)
        self.assertEqual(len(list(root.iter(NS + "circle"))), 12)

    def test_the_mean_over_seeds_is_plotted_and_a_longer_time_is_drawn_higher(self):
        rows = [row("maze", "1+1", "paper", 1, 300.0), row("maze", "1+1", "paper", 2, 200.0),
                row("maze", "2+2", "paper", 1, 100.0), row("maze", "2+2", "paper", 2, 120.0)]
        root = parse(teams.plot_svg(rows, ["maze"], ["1+1", "2+2"], ["paper"], "t"))
        means = {c.get("data-team"): c for c in root.iter(NS + "circle")}
        self.assertAlmostEqual(float(means["1+1"].get("data-t95")), 250.0)
        self.assertAlmostEqual(float(means["2+2"].get("data-t95")), 110.0)
        self.assertLess(float(means["1+1"].get("cy")), float(means["2+2"].get("cy")))  # SVG y grows downwards
        self.assertLess(float(means["1+1"].get("cx")), float(means["2+2"].get("cx")))  # the teams in the order given

    def test_a_team_without_runs_leaves_a_gap_and_a_missed_95_is_an_open_circle(self):
        rows = [row("random", t, "paper", 1, 50.0, missed=(t == "1+2")) for t in ("1+0", "0+1", "1+2")]
        root = parse(teams.plot_svg(rows, ["random"], ["1+0", "0+1", "1+1", "1+2"], ["paper"], "t"))
        lines = list(root.iter(NS + "polyline"))
        self.assertEqual(len(lines), 1)  # 1+0 and 0+1 joined; 1+2 alone after the gap at 1+1
        self.assertEqual(len(lines[0].get("points").split()), 2)
        fills = {c.get("data-team"): c.get("fill") for c in root.iter(NS + "circle")}
        self.assertEqual(set(fills), {"1+0", "0+1", "1+2"})
        self.assertEqual(fills["1+2"], "white")
        self.assertNotEqual(fills["1+0"], "white")

    def test_names_are_escaped(self):
        root = parse(teams.plot_svg([row("a<b", "1+1", "paper", 1, 10.0)], ["a<b"], ["1+1"], ["paper"], "x & y"))
        self.assertIn("x & y", "".join(root.itertext()))


class TeamsTsv(unittest.TestCase):
    HEADER = "env\tsize\tteam\tplanner\tseed\tt95_s\tfinal_progress\tsim_time_s\tcollisions\n"

    def write(self, text):
        import tempfile
        d = tempfile.mkdtemp()
        path = os.path.join(d, "teams.tsv")
        open(path, "w").write(text)
        return path

    def test_reads_the_rows_main_writes_with_a_missed_95_at_its_simulated_time(self):
        path = self.write(self.HEADER + "maze\t40x40\t2+2\tpaper\t3\t120.5\t0.99\t200.0\t0\n"
                          "maze\t40x40\t1+1\tnearest\t4\tNone\t0.93\t900.0\t1\n")
        rows, tag, envs, team_list, planners, seeds = teams.read_tsv(path)
        self.assertEqual(rows, [("maze", "2+2", "paper", 3, 120.5, False, 0), ("maze", "1+1", "nearest", 4, 900.0, True, 1)])
        self.assertEqual((tag, envs, team_list, planners, seeds), ("40x40", ["maze"], ["2+2", "1+1"], ["paper", "nearest"], [3, 4]))

    def test_a_bad_file_is_one_line_naming_the_file_and_line(self):
        for text, where in ((self.HEADER + "maze\t40x40\t2x2\tpaper\t3\t1\t1\t1\t0\n", ":2:"), ("env\n", ":1:"),
                            (self.HEADER + "maze\t40x40\t1+1\tpaper\n", ":2:"), (self.HEADER, "no runs")):
            path = self.write(text)
            with self.assertRaises(SystemExit) as e:
                teams.read_tsv(path)
            self.assertIn(path, str(e.exception.code))
            self.assertIn(where, str(e.exception.code))
            self.assertNotIn("\n", str(e.exception.code))


if __name__ == "__main__":
    unittest.main()
