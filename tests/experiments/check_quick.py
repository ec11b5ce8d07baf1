#!/usr/bin/python3
"""Runs one experiment script with --quick and checks what it wrote: its table in Markdown
and CSV with a row per configuration of the quick slice, its plots, its README, and facts
that do not depend on timing (A* at w = 1 returns the recorded optimum; Lazy A* the same
cost as A*; every lattice planner solves the 2-link tasks).

    check_quick.py EXPERIMENT BUILD_DIR OUT_DIR
"""
import csv
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(os.path.dirname(os.path.dirname(HERE)), "experiments")
sys.path.insert(0, SCRIPTS)
from common import build_type  # noqa: E402  (the scripts' own module, found through SCRIPTS)

# experiment: (table, rows in the quick slice, plots, [(row filter, column, expected)])
EXPECT = {
    "1_collision_resolution": ("resolution", 4, ["time_by_checks", "contacts_by_checks"], [
        ({"C": "8"}, "solved", "5"), ({"C": "8"}, "cost / optimum", "1.0"),
        ({"C": "8"}, "plans in contact", "0")]),
    "2_heuristic_weight": ("weights", 3, ["weights"], [
        ({"w": "1.0"}, "solved", "10"), ({"w": "1.0"}, "mean cost / optimum", "1.0"),
        ({"w": "1.0"}, "max cost / optimum", "1.0")]),
    "3_link_count": ("budgets", 3, ["solved_within_budget"], [
        ({"set": "arm3_cfg", "w": "2.0"}, "tasks", "5"),
        ({"set": "arm4_cfg", "w": "10.0"}, "tasks", "2")]),
    "4_cfg_vs_xy": ("cfg_vs_xy", 3, ["cfg_vs_xy"], [
        ({"w": "1.0"}, "solved cfg, xy", "5/5, 5/5"), ({"w": "1.0"}, "cfg cost / opt", "1.0"),
        ({"w": "1.0"}, "xy cost / opt", "1.0")]),
    "5_lazy_astar": ("lazy_astar", 3, ["lazy_astar"], [
        ({"links": "2"}, "solved A*, Lazy", "5, 5"), ({"links": "2"}, "same cost", "5/5")]),
    "6_sampling_planners": ("planners", 8, ["solved_within_budget", "path_cost"], [
        ({"set": "arm2_cfg_hard", "planner": "lattice-astar"}, "solved %", "100.0"),
        ({"set": "arm2_cfg_hard", "planner": "lattice-astar"}, "raw / reference", "1.0"),
        ({"set": "arm2_xy_hard", "planner": "lattice-astar"}, "solved %", "100.0")]),
    # Three planners at n = 5 and 10; a planner that cannot run at n = 10 (the lattice, or
    # the scene loader, refuses 10 joints today) keeps its row, with the reason.
    "7_kinematic_chain": ("horn", 6, ["horn"], [
        ({"n": "5", "planner": "lattice-wastar:weight=5"}, "runs", "1"),
        ({"n": "5", "planner": "KPIECE1"}, "runs", "1"),
        ({"n": "5", "planner": "RRTConnect"}, "runs", "1")]),
}


class Quick(unittest.TestCase):
    def test_quick_run_writes_its_table(self):
        name, build, out = sys.argv[1:4]
        table, count, plots, facts = EXPECT[name]
        r = subprocess.run(["/usr/bin/python3", os.path.join(SCRIPTS, name + ".py"), "--quick",
                            "--build", build, "--out", out], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(os.path.join(out, table + ".csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), count, rows)
        with open(os.path.join(out, table + ".md")) as f:
            self.assertEqual(len(f.read().splitlines()), count + 2)
        for p in plots:
            self.assertGreater(os.path.getsize(os.path.join(out, p + ".png")), 1000, p)
        with open(os.path.join(out, "README.md")) as f:
            readme = f.read()
        # The build type of the build it ran (Release for the runs we publish; the sanitizer
        # suite runs the quick slices on its RelWithDebInfo build).
        self.assertIn(build_type(build), readme)
        self.assertIn("load average", readme)
        for where, column, value in facts:
            match = [row for row in rows if all(row[k] == v for k, v in where.items())]
            self.assertEqual(len(match), 1, (where, rows))
            self.assertEqual(match[0][column], value, (where, column, match[0]))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
