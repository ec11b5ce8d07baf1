#!/usr/bin/python3
"""scripts/bench_report.py's anytime part on a hand-made database with known progress rows:
the best-cost step functions, the reference cost of each task, the quantiles and the table
of times to reach 1.05 x and 1.0 x, exactly."""
import importlib.util
import math
import os
import sqlite3
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "bench_report.py")
spec = importlib.util.spec_from_file_location("bench_report", SCRIPT)
report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(report)

UNITS = 64
RADIANS = 2.0 * math.pi / UNITS  # one lattice unit

# Three tasks of one task set: task 1 knows its optimum (100); task 2 does not, and the best
# any planner reached there is 200; no run solved task 3.
EXPERIMENTS = [(1, "task 1", 10.0, 100.0), (2, "task 2", 10.0, None), (3, "task 3", 10.0, None)]
PLANNERS = [(1, "geometric_lattice-arastar"), (2, "geometric_RRTstar"),
            (3, "geometric_lattice-astar")]
# id, experiment, planner, time, solved, lattice_cost, expansions (the lattice planners')
RUNS = [
    (1, 1, 1, 0.2, 1, 100.0, 50),  # improved after its last sample
    (2, 1, 2, 10.0, 1, 104.9999, None),  # its last sample, rounded to 6 digits
    (3, 1, 3, 0.003, 1, 100.0, 40),  # done before the first sample: no progress rows
    (4, 2, 1, 0.01, 1, 200.0, 10),
    (5, 2, 2, 10.0, 0, None, None),
    (6, 2, 3, 0.02, 1, 210.0, 12),
    (7, 3, 1, 10.0, 0, None, 99),
]
# runid, time, best_cost (lattice units for the lattice planners, radians for RRT*; NULL
# is OMPL's "inf")
PROGRESS = [
    (1, 0.05, 120.0), (1, 0.1, 104.0),
    (2, 0.05, None), (2, 0.1, 130.0 * RADIANS), (2, 1.0, 105.0 * RADIANS),
    (2, 5.0, 105.0 * RADIANS),
    (4, 0.05, 200.0),
    (5, 0.05, None), (5, 5.0, None),
    (7, 0.05, None),
]


def make_database(path):
    con = sqlite3.connect(path)
    con.executescript("""
        CREATE TABLE experiments (id INTEGER PRIMARY KEY, name VARCHAR(512), timelimit REAL,
                                  optimal_cost REAL, units INTEGER, tasks_file VARCHAR(512));
        CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY, name VARCHAR(512), settings TEXT);
        CREATE TABLE runs (id INTEGER PRIMARY KEY, experimentid INTEGER, plannerid INTEGER,
                           time REAL, solved INTEGER, lattice_cost REAL,
                           simplified_lattice_cost REAL, expansions INTEGER);
        CREATE TABLE progress (runid INTEGER, time REAL, best_cost REAL, current_weight REAL,
                               PRIMARY KEY (runid, time));""")
    con.executemany("INSERT INTO experiments VALUES (?, ?, ?, ?, %d, 'sets/hard.json')" % UNITS,
                    EXPERIMENTS)
    con.executemany("INSERT INTO plannerConfigs VALUES (?, ?, '')", PLANNERS)
    con.executemany("INSERT INTO runs VALUES (?, ?, ?, ?, ?, ?, NULL, ?)", RUNS)
    con.executemany("INSERT INTO progress (runid, time, best_cost) VALUES (?, ?, ?)", PROGRESS)
    con.commit()
    con.close()


def altered_database(path, sql):
    """The hand-made database with one statement applied."""
    make_database(path)
    con = sqlite3.connect(path)
    con.execute(sql)
    con.commit()
    con.close()


class AnytimeReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.db = os.path.join(cls.tmp.name, "results.db")
        make_database(cls.db)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_steps_are_relative_to_the_reference_and_end_at_the_final_cost(self):
        groups = report.load_anytime(self.db)
        self.assertEqual(len(groups), 1)
        g = groups[0]
        self.assertEqual(g["name"], "sets/hard.json")
        self.assertEqual(g["planners"], [p for _, p in PLANNERS])
        self.assertEqual(g["tasks"], {1, 2, 3})
        self.assertEqual(g["with_optimum"], {1})
        self.assertEqual(g["without_reference"], {3})
        self.assertEqual(g["limit"], 10.0)
        steps = lambda planner: [r["steps"] for r in g["runs"][planner]]
        # Task 1 against its optimum 100, task 2 against the best reached there, 200; task 3's
        # run is left out. A solved run's final cost counts from its final time, so the run
        # that ended before the first sample has one step and ARA*'s last improvement counts.
        self.assertEqual(steps("geometric_lattice-arastar"),
                         [[(0.05, 1.2), (0.1, 1.04), (0.2, 1.0)], [(0.01, 1.0)]])
        self.assertEqual(steps("geometric_lattice-astar"), [[(0.003, 1.0)], [(0.02, 1.05)]])
        rrt = steps("geometric_RRTstar")
        self.assertEqual(rrt[1], [])  # never solved: infinite throughout
        # Radians back in lattice units; the final cost is the last sample's, to 6 digits.
        self.assertEqual([t for t, _ in rrt[0]], [0.1, 1.0])
        self.assertAlmostEqual(rrt[0][0][1], 1.3, places=12)
        self.assertAlmostEqual(rrt[0][1][1], 1.05, places=12)

    def test_a_lattice_run_steps_at_the_paths_it_published(self):
        # published_solutions, exact times, replaces the progress grid's samples of the run.
        path = os.path.join(self.tmp.name, "published.db")
        make_database(path)
        con = sqlite3.connect(path)
        con.execute("ALTER TABLE runs ADD COLUMN published_solutions VARCHAR(512)")
        con.execute("UPDATE runs SET published_solutions = '0.012:130;0.031:104;0.19:100' "
                    "WHERE id = 1")
        con.commit()
        con.close()
        g = report.load_anytime(path)[0]
        runs = g["runs"]["geometric_lattice-arastar"]
        self.assertEqual(runs[0]["steps"], [(0.012, 1.3), (0.031, 1.04), (0.19, 1.0)])
        self.assertEqual(runs[1]["steps"], [(0.01, 1.0)])  # no log: samples and final cost
        self.assertEqual(report.published_steps("0.5:3;0.25:4"), [(0.25, 4.0), (0.5, 3.0)])

    def test_value_at_and_time_to_reach(self):
        steps = [(0.05, 1.2), (0.1, 1.04), (0.15, 1.0)]
        self.assertEqual(report.value_at(steps, 0.049), math.inf)
        self.assertEqual(report.value_at(steps, 0.05), 1.2)
        self.assertEqual(report.value_at(steps, 0.12), 1.04)
        self.assertEqual(report.value_at(steps, 10.0), 1.0)
        self.assertEqual(report.time_to_reach(steps, 1.05), 0.1)
        self.assertEqual(report.time_to_reach(steps, 1.0), 0.15)
        self.assertEqual(report.time_to_reach(steps, 0.99), math.inf)
        self.assertEqual(report.time_to_reach([], 1.05), math.inf)
        # An ulp above 1.05 x (radians converted back) still counts as reaching it.
        self.assertEqual(report.time_to_reach([(1.0, 105.0 * RADIANS / 100 / RADIANS)], 1.05),
                         1.0)

    def test_quartiles_count_a_run_without_a_solution_as_infinite(self):
        runs = [dict(steps=[(0.05, 1.2), (0.1, 1.04), (0.15, 1.0)]), dict(steps=[(0.01, 1.0)]),
                dict(steps=[(0.1, 1.1)])]
        times, (q25, q50, q75) = report.quartile_curves(runs, 10.0)
        self.assertEqual(times, [0.01, 0.05, 0.1, 0.15, 10.0])
        inf = math.inf
        self.assertEqual(q50, [inf, 1.2, 1.04, 1.0, 1.0])
        self.assertEqual(q25, [inf, 1.1, 1.02, 1.0, 1.0])
        self.assertEqual(q75, [inf, inf, 1.07, 1.05, 1.05])

    def test_script_prints_the_table_and_writes_the_plot(self):
        r = subprocess.run(["/usr/bin/python3", SCRIPT, self.db, "--out", self.tmp.name],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        start = lines.index("Time to reach the reference cost, hard.json, reference: the optimum "
                            "(1 of 3 tasks), else the best cost any planner reached; left out: "
                            "1 task(s) that no run solved")
        self.assertEqual(lines[start + 1].split(),
                         ["planner", "runs", "first", "med", "s", "(reached)", "reached",
                          "1.05x", "med", "s", "(reached)", "reached",
                          "1.00x", "med", "s", "(reached)", "reached"])
        rows = [line.split() for line in lines[start + 3:start + 6]]
        self.assertEqual(rows, [
            ["geometric_lattice-arastar", "2", "0.0300", "0.0300", "2/2", "0.0550", "0.0550",
             "2/2", "0.1050", "0.1050", "2/2"],
            ["geometric_RRTstar", "2", "inf", "0.1000", "1/2", "inf", "1.0000", "1/2", "inf", "-",
             "0/2"],
            ["geometric_lattice-astar", "2", "0.0115", "0.0115", "2/2", "0.0115", "0.0115", "2/2",
             "inf", "0.0030", "1/2"],
        ])
        self.assertTrue(os.path.exists(os.path.join(self.tmp.name, "best_cost_vs_time.png")))
        self.assertIn("plot: " + os.path.join(self.tmp.name, "best_cost_vs_time.png"), lines)

    def test_a_database_where_no_run_solved_still_reports(self):
        path = os.path.join(self.tmp.name, "unsolved.db")
        altered_database(path, "UPDATE runs SET solved = 0, lattice_cost = NULL")
        out = os.path.join(self.tmp.name, "unsolved")
        os.makedirs(out)
        r = subprocess.run(["/usr/bin/python3", SCRIPT, path, "--out", out], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("geometric_RRTstar", r.stdout)
        self.assertTrue(os.path.exists(os.path.join(out, "time_distribution.png")))

    def test_a_database_without_progress_has_no_anytime_part(self):
        path = os.path.join(self.tmp.name, "no_progress.db")
        altered_database(path, "DROP TABLE progress")
        self.assertEqual(report.load_anytime(path), [])
        r = subprocess.run(["/usr/bin/python3", SCRIPT, path, "--no-plots"], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("Time to reach", r.stdout)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    print("%d passed, %d failed" % (result.testsRun - len(result.failures) - len(result.errors),
                                    len(result.failures) + len(result.errors)))
    sys.exit(0 if result.wasSuccessful() else 1)
