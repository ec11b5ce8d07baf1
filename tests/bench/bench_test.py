#!/usr/bin/python3
"""`mpm bench` end to end: its logs parse with ompl_benchmark_statistics into one row per
planner per task per run with our extra columns; two shards merge into exactly the runs of
one unsharded run; bad input fails with exit code 2 and a clear message."""
import os
import sqlite3
import subprocess
import sys
import tempfile
import unittest

MPM = os.environ["MPM_EXECUTABLE"]
PLANNERS = "lattice-astar,lattice-lazy-astar,rrtconnect"


def mpm(*args):
    return subprocess.run([MPM, *args], capture_output=True, text=True)


def runs(db):
    con = sqlite3.connect(db)
    rows = con.execute(
        "SELECT e.name, p.name, r.solved, r.lattice_cost, r.simplified_lattice_cost "
        "FROM runs r JOIN experiments e ON r.experimentid = e.id "
        "JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
    cols = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
    exp_cols = {row[1] for row in con.execute("PRAGMA table_info(experiments)")}
    con.close()
    return rows, cols, exp_cols


class Bench(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.tasks = os.path.join(cls.tmp.name, "tasks.json")
        r = mpm("tasks", "--kind", "cfg", "--count", "3", "--seed", "4", "--solvable",
                "--out", cls.tasks)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def bench(self, out, *extra):
        return mpm("bench", "--tasks", self.tasks, "--planners", PLANNERS, "--time-limit", "10",
                   "--runs", "2", "--out", out, *extra)

    def test_database_has_one_row_per_planner_task_and_run(self):
        out = os.path.join(self.tmp.name, "full")
        r = self.bench(out, "--no-report")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(out)), ["task_0.log", "task_1.log", "task_2.log"])
        r = mpm("report", out, "--no-pdf")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("geometric_lattice-astar", r.stdout)
        rows, cols, exp_cols = runs(os.path.join(out, "results.db"))
        self.assertEqual(len(rows), 3 * 3 * 2)
        for c in ("lattice_cost", "simplified_lattice_cost", "expansions", "lattice_exhausted",
                  "time", "solved", "valid_segment_fraction"):
            self.assertIn(c, cols)
        for c in ("task_id", "task_kind", "units", "checks_per_step", "optimal_cost"):
            self.assertIn(c, exp_cols)
        con = sqlite3.connect(os.path.join(out, "results.db"))
        # The lattice planners solve every task at its optimum (in lattice units).
        for name, cost, optimal in con.execute(
                "SELECT p.name, r.lattice_cost, e.optimal_cost FROM runs r "
                "JOIN experiments e ON r.experimentid = e.id "
                "JOIN plannerConfigs p ON r.plannerid = p.id WHERE p.name LIKE '%lattice%'"):
            self.assertAlmostEqual(cost, optimal, places=3, msg=name)
        con.close()
        for png in ("time_distribution.png", "solved_vs_time.png", "cost_vs_time.png"):
            self.assertTrue(os.path.exists(os.path.join(out, png)), png)

    def test_shards_merge_into_the_unsharded_runs(self):
        whole = os.path.join(self.tmp.name, "whole")
        self.assertEqual(self.bench(whole, "--no-report").returncode, 0)
        parts = os.path.join(self.tmp.name, "parts")
        for i in (0, 1):
            r = self.bench(parts, "--shard", "%d/2" % i, "--no-report")
            self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(parts)), sorted(os.listdir(whole)))
        for d in (whole, parts):
            self.assertEqual(mpm("report", d, "--no-pdf").returncode, 0)
        key = lambda rows: sorted((e, p) for e, p, *_ in rows)
        self.assertEqual(key(runs(os.path.join(parts, "results.db"))[0]),
                         key(runs(os.path.join(whole, "results.db"))[0]))

    def test_every_planner_runs_at_the_resolution_and_checker_asked(self):
        # Like for like: the lattice planners plan at --checks-per-step as the OMPL planners'
        # motion validator checks at it, and every run names the same checker.
        for checks in (1, 2, 8):
            for checker in ("native", "mujoco"):
                out = os.path.join(self.tmp.name, "c%d_%s" % (checks, checker))
                r = mpm("bench", "--tasks", self.tasks, "--first", "1",
                        "--planners", "lattice-astar,lattice-wastar,rrtconnect",
                        "--time-limit", "10", "--checks-per-step", str(checks),
                        "--checker", checker, "--out", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                con = sqlite3.connect(os.path.join(out, "results.db"))
                rows = con.execute(
                    "SELECT p.name, p.settings, r.checks_per_step, r.checker, e.checks_per_step, "
                    "e.checker FROM runs r JOIN experiments e ON r.experimentid = e.id "
                    "JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
                con.close()
                self.assertEqual(len(rows), 3)
                for name, settings, run_checks, run_checker, exp_checks, exp_checker in rows:
                    self.assertEqual(run_checks, checks, name)
                    self.assertEqual(exp_checks, checks, name)
                    self.assertEqual(run_checker, checker, name)
                    self.assertEqual(exp_checker, checker, name)
                    if "lattice" in name:
                        self.assertIn("checks_per_step = %d" % checks, settings, name)
        r = mpm("bench", "--tasks", self.tasks, "--planners", "rrtconnect", "--time-limit", "1",
                "--checker", "fcl", "--out", os.path.join(self.tmp.name, "fcl"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("--checker: unknown collision checker 'fcl'", r.stderr)

    def test_progress_is_sampled_at_the_period_asked(self):
        # Best cost over time at a finer grid than OMPL's 0.05 s, the same for every planner.
        times = {}
        for period in ("0.05", "0.01"):
            out = os.path.join(self.tmp.name, "progress_" + period)
            r = mpm("bench", "--tasks", self.tasks, "--first", "1", "--planners", "rrtstar",
                    "--time-limit", "0.5", "--progress-period", period, "--out", out,
                    "--no-report")
            self.assertEqual(r.returncode, 0, r.stderr)
            r = mpm("report", out, "--no-pdf")
            self.assertEqual(r.returncode, 0, r.stderr)
            con = sqlite3.connect(os.path.join(out, "results.db"))
            times[period] = [t for (t,) in con.execute(
                "SELECT time FROM progress ORDER BY time")]
            con.close()
            gaps = [b - a for a, b in zip(times[period], times[period][1:])]
            self.assertTrue(gaps, period)
            self.assertGreaterEqual(min(gaps), 0.9 * float(period), period)
        self.assertGreater(len(times["0.01"]), len(times["0.05"]))

    def test_bad_input(self):
        out = os.path.join(self.tmp.name, "bad")
        other = os.path.join(self.tmp.name, "other.json")
        self.assertEqual(mpm("tasks", "--robot", os.environ["MPM_SCENES_DIR"] + "/robots/arm3.xml",
                             "--kind", "cfg", "--count", "1", "--out", other).returncode, 0)
        broken = os.path.join(self.tmp.name, "broken.json")
        with open(broken, "w") as f:
            f.write('{"format": "mpm-task-set", "version": 1, "scene": {"joints": 2')
        cases = [
            (["--planners", "lattice-astar,warp-drive"], "unknown planner 'warp-drive'"),
            (["--planners", "rrtconnect:speed=3"], "has no parameter 'speed'"),
            (["--planners", "lattice-astar:weight=0.5"], "rejects weight=0.5"),
            (["--time-limit", "0"], "--time-limit"),
            (["--time-limit", "-1"], "--time-limit"),
            (["--tasks", broken], "not valid JSON"),
            (["--tasks", other, "--scene", os.environ["MPM_SCENES_DIR"] + "/default.xml"],
             "the tasks are for an arm of 3 joints"),
            (["--tasks", "/nonexistent.json"], "cannot be read"),
            (["--shard", "2/2"], "--shard"),
            (["--progress-period", "0"], "--progress-period"),
            (["--progress-period", "nan"], "--progress-period"),
        ]
        for extra, message in cases:
            args = {"--tasks": self.tasks, "--planners": "lattice-astar", "--time-limit": "5",
                    "--out": out}
            for k, v in zip(extra[::2], extra[1::2]):
                args[k] = v
            flat = [x for kv in args.items() for x in kv]
            r = mpm("bench", *flat)
            self.assertEqual(r.returncode, 2, "%s: %s" % (extra, r.stderr))
            self.assertIn(message, r.stderr, extra)
            self.assertFalse(os.path.exists(out) and os.listdir(out), extra)

    def test_lattice_planners_are_skipped_where_the_lattice_cannot_hold_the_scene(self):
        # Joint 2's range holds no lattice value at 256 units (a unit is 0.0245 rad): the
        # lattice cannot be built, whatever its key holds, and the tasks need their radians.
        scene = os.path.join(self.tmp.name, "narrow.xml")
        with open(scene, "w") as f:
            f.write('<mujoco><compiler angle="radian"/><worldbody><body name="a">'
                    '<joint name="j1" type="hinge" axis="0 0 1" limited="false"/>'
                    '<geom name="g1" type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>'
                    '<body name="b" pos="1 0 0"><joint name="j2" type="hinge" axis="0 0 1" '
                    'limited="true" range="0.001 0.002"/><geom name="g2" type="capsule" '
                    'fromto="0 0 0 1 0 0" size="0.05"/><site name="ee" pos="1 0 0"/></body>'
                    '</body></worldbody></mujoco>')

        def task_file(name, radians):
            path = os.path.join(self.tmp.name, name)
            exact = ',"start_radians":[0,0.0015],"goal_radians":[1,0.0015]' if radians else ""
            with open(path, "w") as f:
                f.write('{"format":"mpm-task-set","version":1,"scene":{"scene":"%s","joints":2,'
                        '"units":256},"tasks":[{"id":0,"kind":"cfg","start":[0,0],'
                        '"goal":[41,0]%s}]}' % (scene, exact))
            return path
        tasks = task_file("narrow.json", True)
        out = os.path.join(self.tmp.name, "narrow")
        r = mpm("bench", "--tasks", tasks, "--planners", "lattice-astar,rrtconnect",
                "--time-limit", "5", "--out", out, "--no-report")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("mpm bench: skipped lattice-astar: joint 1 'j2': range [0.001, 0.002] holds "
                      "no lattice value at 256 units per turn", r.stderr)
        self.assertEqual(mpm("report", out, "--no-pdf").returncode, 0)
        con = sqlite3.connect(os.path.join(out, "results.db"))
        self.assertEqual([row[0] for row in con.execute("SELECT name FROM plannerConfigs")],
                         ["geometric_RRTConnect"])
        self.assertEqual(con.execute("SELECT skipped_planners FROM experiments").fetchall(),
                         [("lattice-astar: joint 1 'j2': range [0.001, 0.002] holds no lattice "
                           "value at 256 units per turn",)])
        con.close()
        # Only lattice planners: nothing to run. No radians: the lattice values cannot be read.
        for tasks, planners, message in [
                (tasks, "lattice-astar,lattice-wastar", "every planner is a lattice planner"),
                (task_file("lattice_only.json", False), "rrtconnect",
                 "lattice_only.json: tasks[0].start_radians: missing")]:
            r = mpm("bench", "--tasks", tasks, "--planners", planners, "--time-limit", "5",
                    "--out", os.path.join(self.tmp.name, "none"))
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(message, r.stderr)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    print("%d passed, %d failed" % (result.testsRun - len(result.failures) - len(result.errors),
                                    len(result.failures) + len(result.errors)))
    sys.exit(0 if result.wasSuccessful() else 1)
