"""What every experiment script shares: its command line, running our apps (`mpm plan --json`,
`mpm replay`, `mpm bench` + `mpm report`), reading task sets, recording the machine and the
commit, and writing tables (Markdown + CSV) and plots.

The scripts run with Debian's /usr/bin/python3: the standard library and python3-matplotlib
only. Times come from the apps (the search's own wall clock, or OMPL Benchmark's); the
scripts never time anything themselves.
"""
import argparse
import csv
import datetime
import json
import math
import os
import platform
import shlex
import sqlite3
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TASKS_DIR = os.path.join(REPO, "scenes", "tasks")
PAPER_DATA = os.path.normpath(os.path.join(REPO, "..", "..", "shared", "paper-data"))
if not os.path.isdir(PAPER_DATA):
    PAPER_DATA = "/work/shared/paper-data"
# The geometry of the paper's own task files: cylinder links on its "first map".
PAPER_SCENE = ["--robot", os.path.join(REPO, "scenes", "robots", "arm2_cylinder.xml"),
               "--map", os.path.join(REPO, "scenes", "maps", "experiment_first.xml")]

# `mpm plan` exit codes (apps/cli/exit_codes.h) that are outcomes, not errors.
PLAN_OUTCOMES = {0, 3, 4, 5, 6, 7, 8}


# ----------------------------------------------------------------------------------------------
# Command line and output folder

def parser(description):
    """The options every script takes; a script adds its own and calls start()."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--quick", action="store_true",
                   help="a small slice (under 2 minutes); writes to BUILD/experiments/, "
                        "not docs/results/")
    p.add_argument("--build", default="build", help="the build folder (default: build)")
    p.add_argument("--out", default=None,
                   help="output folder (default: docs/results/NAME, or BUILD/experiments/NAME "
                        "with --quick)")
    p.add_argument("--resume", action="store_true",
                   help="keep the runs already in OUT/runs.csv and do only the missing ones")
    return p


class Context:
    """One run of one experiment: where the apps are, where the output goes, and the record
    of the machine, the commit and the load."""

    def __init__(self, name, args):
        self.name = name
        self.args = args
        self.build = os.path.abspath(os.path.join(REPO, args.build)
                                     if not os.path.isabs(args.build) else args.build)
        self.mpm = os.path.join(self.build, "bin", "mpm")
        if not os.access(self.mpm, os.X_OK):
            sys.exit("%s: no %s: build first (cmake --preset release && cmake --build "
                     "--preset release) or give --build DIR" % (name, self.mpm))
        if args.out:
            self.out = os.path.abspath(args.out)
        elif args.quick:
            self.out = os.path.join(self.build, "experiments", name)
        else:
            self.out = os.path.join(REPO, "docs", "results", name)
        os.makedirs(self.out, exist_ok=True)
        self.scratch = tempfile.TemporaryDirectory(prefix="mpm-%s-" % name)
        self.began = time.time()
        self.meta = {
            "experiment": name,
            "command": " ".join(shlex.quote(a) for a in
                                ["experiments/" + os.path.basename(sys.argv[0])] + sys.argv[1:]),
            "quick": bool(args.quick),
            "date": datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
            "commit": commit(),
            "machine": machine(),
            "build": build_type(self.build),
            "load_at_start": load(),
        }
        self.notes = []

    def path(self, *parts):
        return os.path.join(self.out, *parts)

    def tmp(self, *parts):
        p = os.path.join(self.scratch.name, *parts)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        return p

    def note(self, text):
        """A line for the run's README (what was chosen and why)."""
        self.notes.append(text)

    def finish(self, tables, plots):
        """Writes OUT/README.md: the command, the machine, the commit, the load before and
        after, and links to the tables and plots."""
        self.meta["load_at_end"] = load()
        self.meta["duration_s"] = round(time.time() - self.began, 1)
        with open(self.path("meta.json"), "w") as f:
            json.dump(self.meta, f, indent=1)
            f.write("\n")
        m = self.meta
        lines = ["# %s" % self.name, "",
                 "- Command: `%s`" % m["command"],
                 "- Date: %s; commit %s; %s build" % (m["date"], m["commit"], m["build"]),
                 "- Machine: %s" % m["machine"],
                 "- Load (`uptime`) at start: %s; at end: %s" % (m["load_at_start"],
                                                                 m["load_at_end"]),
                 "- Duration: %.0f s (one process at a time; the machine is shared, so the times "
                 "are upper bounds)" % m["duration_s"]]
        lines += ["- " + n for n in self.notes]
        lines.append("")
        for t in tables:
            lines += ["## %s" % os.path.splitext(os.path.basename(t))[0], ""]
            with open(t) as f:
                lines.append(f.read().rstrip("\n"))
            lines.append("")
        for p in plots:
            lines.append("![%s](%s)" % (os.path.basename(p), os.path.relpath(p, self.out)))
        with open(self.path("README.md"), "w") as f:
            f.write("\n".join(lines).rstrip("\n") + "\n")
        print("%s: wrote %s (%.0f s)" % (self.name, self.out, m["duration_s"]))
        self.scratch.cleanup()


def start(name, args):
    return Context(name, args)


def commit():
    def git(*a):
        return subprocess.run(["git", "-C", REPO, *a], capture_output=True, text=True).stdout
    head = git("rev-parse", "--short", "HEAD").strip() or "unknown"
    # Documentation does not count: a full run writes into docs/results while it runs, and
    # docs/RESULTS.md is written beside it.
    dirty = git("status", "--porcelain", "--", ".", ":!docs").strip()
    return head + (" (plus uncommitted changes)" if dirty else "")


def machine():
    cpu = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores (`nproc`), %s" % (cpu, os.cpu_count() or 0, platform.platform())


def load():
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def build_type(build):
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                if line.startswith("CMAKE_BUILD_TYPE:"):
                    return line.split("=", 1)[1].strip() or "no build type"
    except OSError:
        pass
    return "unknown"


# ----------------------------------------------------------------------------------------------
# Task sets

class Task:
    def __init__(self, id, kind, start, goal=None, goal_xy=None, tolerance=None, optimal=None):
        self.id, self.kind, self.start = id, kind, start
        self.goal, self.goal_xy, self.tolerance, self.optimal = goal, goal_xy, tolerance, optimal


class TaskSet:
    """A task set (`mpm tasks` JSON) or one of the paper's .scen files, with the scene options
    that load its scene."""

    def __init__(self, path, tasks, scene_args, units, label):
        self.path, self.tasks, self.scene_args, self.units, self.label = (
            path, tasks, scene_args, units, label)

    def first(self, n):
        return TaskSet(self.path, self.tasks[:n] if n else self.tasks, self.scene_args,
                       self.units, self.label)


def task_set(name):
    """A committed set by name (`arm2_cfg_hard`) or a path to a .json or .scen file."""
    path = name if os.path.sep in name or name.endswith((".json", ".scen")) else \
        os.path.join(TASKS_DIR, name + ".json")
    if path.endswith(".scen"):
        return paper_tasks(path)
    with open(path) as f:
        data = json.load(f)
    scene = data["scene"]
    scene_args = []
    for key in ("scene", "robot", "map"):
        if scene.get(key):
            scene_args += ["--" + key, os.path.join(REPO, scene[key])]
    tasks = []
    for t in data["tasks"]:
        tasks.append(Task(t["id"], t["kind"], t["start"], goal=t.get("goal"),
                          goal_xy=t.get("goal_xy"), tolerance=t.get("tolerance"),
                          optimal=t.get("optimal_cost")))
    return TaskSet(path, tasks, scene_args, scene["units"],
                   os.path.splitext(os.path.basename(path))[0])


def paper_tasks(path):
    """A paper .scen file (format: /work/shared/paper-data/README.md), on the paper's geometry.
    Its cost column is the optimum in the 2-link cfg files only."""
    with open(path) as f:
        lines = [line.split() for line in f.read().splitlines() if line.strip()]
    n = int(lines[0][0])
    tasks = []
    for i, v in enumerate(lines[1:]):
        if len(v) == 2 * n + 1:
            cost = float(v[-1])
            tasks.append(Task(i, "cfg", [int(x) for x in v[:n]], goal=[int(x) for x in v[n:2 * n]],
                              optimal=cost if (n == 2 and cost > 0) else None))
        elif len(v) == n + 3:
            tasks.append(Task(i, "xy", [int(x) for x in v[:n]],
                              goal_xy=[float(v[n]), float(v[n + 1])], tolerance=0.05))
        else:
            sys.exit("%s: line %d has %d values, expected %d or %d" % (path, i + 2, len(v),
                                                                      2 * n + 1, n + 3))
    return TaskSet(path, tasks, list(PAPER_SCENE), 256, os.path.basename(path))


def radians(units_values, units):
    return ",".join(repr(u * 2.0 * math.pi / units) for u in units_values)


# ----------------------------------------------------------------------------------------------
# Running the apps

def run(cmd, ok=(0,)):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in ok:
        sys.exit("command failed (exit %d): %s\n%s" % (r.returncode, " ".join(
            shlex.quote(c) for c in cmd), r.stderr.strip()))
    return r


def planner_args(planner, weight):
    """`mpm plan`'s planner options for A*/WA* (lazy False) or Lazy A*/WA* (lazy True).
    WA* paths as the search found them (--no-shortcut): the paper's experiments measure the
    search, and mpm plan would otherwise shortcut them (docs/PERFORMANCE.md)."""
    if planner == "lazy-astar":
        return ["--planner", "lazy-astar"] + (
            ["--weight", repr(weight), "--no-shortcut"] if weight != 1 else [])
    if weight == 1:
        return ["--planner", "astar"]
    return ["--planner", "wastar", "--weight", repr(weight), "--no-shortcut"]


def plan(ctx, tasks, task, planner="astar", weight=1.0, checks=8, time_limit=60.0,
         memory_limit=None, path_out=None):
    """One `mpm plan --json` run: a flat row of the task, the outcome and the statistics."""
    cmd = [ctx.mpm, "plan", *tasks.scene_args, "--units", str(tasks.units),
           "--start", radians(task.start, tasks.units), *planner_args(planner, weight),
           "--checks-per-step", str(checks), "--time-limit", repr(time_limit), "--json"]
    if task.kind == "cfg":
        cmd += ["--goal", radians(task.goal, tasks.units)]
    else:
        cmd += ["--goal-xy", "%r,%r" % tuple(task.goal_xy), "--goal-tolerance",
                repr(task.tolerance)]
    if memory_limit:
        cmd += ["--memory-limit", str(memory_limit)]
    if path_out:
        cmd += ["--path-out", path_out]
    r = run(cmd, ok=PLAN_OUTCOMES)
    j = json.loads(r.stdout)
    s = j["stats"]
    return {"task": task.id, "planner": planner, "weight": weight, "checks": checks,
            "status": j["status"], "cost": j["cost"], "optimal": task.optimal,
            "time_ms": s["time_ms"], "time_collision_ms": s["time_collision_ms"],
            "expansions": s["expansions"], "generated": s["generated"],
            "edge_evaluations": s["edge_evaluations"], "collision_checks": s["collision_checks"],
            "memory_bytes": s["memory_bytes"]}


def replay(ctx, tasks, plan_file, substeps=64):
    """`mpm replay --json`: the number of contacts and of distinct steps with a contact."""
    r = run([ctx.mpm, "replay", *tasks.scene_args, "--path", plan_file, "--substeps",
             str(substeps), "--json"], ok=(0, 1))
    j = json.loads(r.stdout)
    return {"clean": bool(j["clean"]), "contacts": len(j["contacts"]),
            "steps_in_contact": len({c["step"] for c in j["contacts"]}),
            "max_depth": max([c["depth"] for c in j["contacts"]] or [0.0])}


def bench(ctx, tasks, planners, time_limit, out, first=None, checks=8, memory_limit=None,
          retries=2, checker="native", runs=1, skipped=None, refused=None):
    """`mpm bench --no-report`, one process per task (`--shard i/N`), then `mpm report
    --no-pdf` into `out`. Returns the runs of out/results.db as dicts (planner, task, time,
    solved, costs, ...) and the tasks whose process crashed on every try: one OMPL planner
    crash (BIT* 1.5.2 sometimes dies in publishSolution) then costs one task, not the set.
    `skipped`, a dict, gets the planners mpm bench left out (a lattice planner on a scene the
    lattice cannot hold) and why. With `refused`, a list, a task set whose scene mpm refuses
    (exit code 1, e.g. more hinges than it plans for) appends mpm's message there and
    returns no runs, instead of ending the script."""
    n = min(first or len(tasks.tasks), len(tasks.tasks))
    cmd = [ctx.mpm, "bench", "--tasks", tasks.path, "--planners", ",".join(planners),
           "--time-limit", repr(time_limit), "--checks-per-step", str(checks), "--no-report",
           "--out", out, "--first", str(n), "--checker", checker, "--runs", str(runs)]
    if tasks.path.endswith(".scen"):
        cmd += tasks.scene_args
    if memory_limit:
        cmd += ["--memory-limit", str(memory_limit)]
    crashed = []
    for i in range(n):
        for attempt in range(retries + 1):
            r = subprocess.run(cmd + ["--shard", "%d/%d" % (i, n)], capture_output=True, text=True)
            if r.returncode == 0:
                for line in r.stderr.splitlines():
                    if line.startswith("mpm bench: skipped ") and skipped is not None:
                        planner, _, why = line[len("mpm bench: skipped "):].partition(": ")
                        skipped[planner] = why
                break
            if r.returncode == 1 and refused is not None:
                refused.append(r.stderr.strip().splitlines()[-1] if r.stderr.strip() else
                               "mpm bench exit 1")
                return [], []
            if r.returncode > 0:
                sys.exit("command failed (exit %d): %s\n%s" % (r.returncode, " ".join(
                    shlex.quote(x) for x in cmd), r.stderr.strip()))
        else:
            crashed.append(tasks.tasks[i].id)
        progress(ctx, i + 1, n, "tasks of " + tasks.label)
    run([ctx.mpm, "report", out, "--no-pdf"])
    return bench_runs(os.path.join(out, "results.db")), crashed


def bench_folder(ctx, given, planners, runs="1 run each"):
    """Where `mpm bench` writes its OMPL logs and results.db (not committed): `given`, else
    BUILD/experiments/NAME[_quick]/bench; says so, and which planners run, in the README."""
    folder = given or os.path.join(ctx.build, "experiments", ctx.name + (
        "_quick" if ctx.args.quick else ""), "bench")
    ctx.note("Planners: `%s`, OMPL's default parameters and path simplification, %s, "
             "OMPL seed 1; OMPL logs and results.db in `%s` (not committed)" % (
                 ",".join(planners), runs, os.path.relpath(folder, REPO)))
    return folder


def bench_runs(db):
    con = sqlite3.connect(db)
    cols = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
    exp_cols = {row[1] for row in con.execute("PRAGMA table_info(experiments)")}

    def col(name, table="r"):
        return "%s.%s" % (table, name) if name in (cols if table == "r" else exp_cols) else "NULL"
    rows = con.execute(
        "SELECT p.name, e.task_id, r.time, r.solved, %s, %s, %s, %s, %s, %s "
        "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
        "JOIN experiments e ON r.experimentid = e.id ORDER BY p.id, e.id, r.id" % (
            col("status"), col("lattice_cost"), col("simplified_lattice_cost"),
            col("optimal_cost", "e"), col("expansions"), col("simplification_time"))).fetchall()
    con.close()
    out = []
    for (name, task, t, solved, status, cost, simp, opt, exp, simp_time) in rows:
        name = name[len("geometric_"):] if name.startswith("geometric_") else name
        out.append({"planner": name, "task": task, "time_s": t, "solved": bool(solved),
                    "status": status, "cost": cost, "simplified_cost": simp, "optimal": opt,
                    "expansions": exp, "simplification_time_s": simp_time})
    return out


# ----------------------------------------------------------------------------------------------
# Runs recorded as they finish (so a long run can be resumed with --resume)

class Runs:
    """OUT/runs.csv: one row per run, appended as it finishes. `key` picks the columns that
    identify a run; with --resume the rows already there are kept and not run again."""

    def __init__(self, ctx, key, filename="runs.csv"):
        self.file = ctx.path(filename)
        self.key = key
        self.rows = []
        self.columns = None
        if ctx.args.resume and os.path.exists(self.file):
            with open(self.file) as f:
                for row in csv.DictReader(f):
                    self.rows.append({k: parse(v) for k, v in row.items()})
            if self.rows:
                self.columns = list(self.rows[0].keys())
        elif os.path.exists(self.file):
            os.remove(self.file)
        self.done = {self._key(r) for r in self.rows}

    def _key(self, row):
        return tuple(str(row[k]) for k in self.key)

    def has(self, **key):
        return tuple(str(key[k]) for k in self.key) in self.done

    def get(self, **key):
        want = tuple(str(key[k]) for k in self.key)
        for r in self.rows:
            if self._key(r) == want:
                return r
        return None

    def add(self, row):
        new = not os.path.exists(self.file) or self.columns is None
        if self.columns is None:
            self.columns = list(row.keys())
        with open(self.file, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=self.columns, extrasaction="ignore")
            if new:
                w.writeheader()
            w.writerow(row)
        self.rows.append(row)
        self.done.add(self._key(row))
        return row


def parse(text):
    if text in ("", "None"):
        return None
    if text in ("True", "False"):
        return text == "True"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def progress(ctx, done, total, what):
    if sys.stderr.isatty():
        elapsed = time.time() - ctx.began
        left = elapsed / done * (total - done) if done else 0
        sys.stderr.write("\r%s: %d / %d %s, %.0f s, ~%.0f s left   " % (
            ctx.name, done, total, what, elapsed, left))
        if done == total:
            sys.stderr.write("\n")
        sys.stderr.flush()


# ----------------------------------------------------------------------------------------------
# Statistics

def mean(v):
    v = [x for x in v if x is not None]
    return sum(v) / len(v) if v else float("nan")


def percentile(v, p):
    v = sorted(x for x in v if x is not None)
    if not v:
        return float("nan")
    pos = p * (len(v) - 1)
    i = int(pos)
    return v[i] if i + 1 >= len(v) else v[i] + (pos - i) * (v[i + 1] - v[i])


def median(v):
    return percentile(v, 0.5)


def ratio(a, b):
    return a / b if (a is not None and b) else None


def share_within(times, budget, total):
    """Percent of `total` runs that solved within `budget` (times of solved runs)."""
    return 100.0 * sum(1 for t in times if t <= budget) / total if total else float("nan")


# ----------------------------------------------------------------------------------------------
# Tables and plots

def fmt(x, digits=1):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if isinstance(x, float):
        return "%.*f" % (digits, x)
    return str(x)


def write_table(ctx, name, columns, rows, digits=None):
    """OUT/name.md (a Markdown table) and OUT/name.csv (full precision). `columns` are
    (header, key) pairs; `digits` maps a key to its decimals in the Markdown table."""
    digits = digits or {}
    md = ctx.path(name + ".md")
    with open(md, "w") as f:
        f.write("| " + " | ".join(h for h, _ in columns) + " |\n")
        f.write("|" + "|".join("---" for _ in columns) + "|\n")
        for r in rows:
            f.write("| " + " | ".join(fmt(r.get(k), digits.get(k, 1)) for _, k in columns) +
                    " |\n")
    with open(ctx.path(name + ".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([h for h, _ in columns])
        for r in rows:
            w.writerow(["" if r.get(k) is None else r.get(k) for _, k in columns])
    return md


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(ctx, fig, name):
    path = ctx.path(name + ".png")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    pyplot().close(fig)
    return path


def solved_curve(ax, times, total, limit, label):
    """Share of `total` tasks solved within each budget up to `limit` (a cumulative curve on
    a log time axis), as in the paper's figures 17-18."""
    lo = min([t for t in times if t > 0] or [limit / 1000.0])
    lo = min(lo, limit / 1000.0)
    budgets = [lo * (limit / lo) ** (i / 199.0) for i in range(200)]
    ax.plot(budgets, [share_within(times, b, total) for b in budgets], label=label)
    ax.set_xscale("log")
    ax.set_xlabel("time budget [s]")
    ax.set_ylabel("solved [%]")
    ax.set_ylim(0, 105)
    ax.grid(True, alpha=0.3)


# ----------------------------------------------------------------------------------------------
# Weight sweeps (experiments 2, 3 and 4)

def sweep(ctx, runs, sets, weights, planner="astar", time_limit=60.0, memory_limit=None):
    """`mpm plan` on every task of every set at every weight, recorded in `runs` (keyed by
    set, weight, task). Task i of every set at every weight, then task i + 1: the load of
    the shared machine drifts over minutes, and this way it weighs on every weight and every
    set alike."""
    total = sum(len(s.tasks) for s in sets) * len(weights)
    done = 0
    for i in range(max(len(s.tasks) for s in sets)):
        for s in sets:
            if i >= len(s.tasks):
                continue
            t = s.tasks[i]
            for w in weights:
                done += 1
                if runs.has(set=s.label, weight=w, task=t.id):
                    continue
                row = {"set": s.label}
                row.update(plan(ctx, s, t, planner=planner, weight=w, time_limit=time_limit,
                                memory_limit=memory_limit))
                runs.add(row)
                progress(ctx, done, total, "plans")


def by_weight(rows, weights):
    """Per weight: solved, mean and median time, mean expansions, cost over the optimum."""
    out = []
    for w in weights:
        rs = [r for r in rows if r["weight"] == w]
        solved = [r for r in rs if r["status"] == "solved"]
        ratios = [ratio(r["cost"], r["optimal"]) for r in solved]
        out.append({"w": w, "tasks": len(rs), "solved": len(solved),
                    "mean_ms": mean([r["time_ms"] for r in rs]),
                    "median_ms": median([r["time_ms"] for r in rs]),
                    "expansions": mean([r["expansions"] for r in rs]),
                    "cost_ratio": mean(ratios),
                    "max_cost_ratio": max([x for x in ratios if x is not None] or [float("nan")])})
    return out


WEIGHT_DIGITS = {"mean_ms": 2, "median_ms": 2, "expansions": 0, "cost_ratio": 4,
                 "max_cost_ratio": 4}


def weight_plot(ax, rows_by_label, key, ylabel, title):
    for label, rows in rows_by_label.items():
        ax.plot([r["w"] for r in rows], [r[key] for r in rows], "o-", label=label)
    ax.set_xscale("log")
    ax.set_xlabel("heuristic weight w")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)


def floats(text):
    return [float(x) for x in text.split(",")]
