#!/usr/bin/python3
"""How well the time limit holds on the hardest 4-link tasks (issue 9: within 50 ms).

For each task (default: tasks 18 and 19 of scenes/tasks/arm4_cfg.json, the two that took WA*
at w = 2 longest in experiment 3: 95 s and 11 million expansions each) and each lattice
planner:

- `mpm plan --time-limit L`: the process's wall clock minus that of the same command with
  `--time-limit 0` (start-up, scene load, checker construction: the deadline is set before
  the checker is built, so this difference is an upper bound of the search's share), minus L.
- `mpm bench --time-limit L`: OMPL Benchmark's `time REAL` of each run (solve() alone), minus L.

Prints a Markdown table of the median and largest overrun per planner, command and limit.
Usage: scripts/time_limits.py [--build build] [--runs 5] [--limits 0.2,1,10] [--tasks 18,19]
                              [--commands plan,bench] [--log FILE]
"""
import argparse
import json
import math
import os
import sqlite3
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LOG = None  # --log: one line per `mpm plan` run
TASK_SET = os.path.join(REPO, "scenes", "tasks", "arm4_cfg.json")
PLANNERS = {  # mpm plan's --planner (and --weight), mpm bench's name
    "A*": (["--planner", "astar"], "lattice-astar"),
    "Lazy A*": (["--planner", "lazy-astar"], "lattice-lazy-astar"),
    "WA* w = 2": (["--planner", "wastar", "--weight", "2"], "lattice-wastar"),
}


def radians(units, values):
    return ",".join(repr(v * 2 * math.pi / units) for v in values)


def wall(cmd):
    began = time.monotonic()
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    elapsed = time.monotonic() - began
    if done.returncode not in (0, 3, 4, 5, 6, 7, 8):  # outcomes (docs/CLI.md), not errors
        sys.exit("%s: exit %d\n%s" % (" ".join(cmd), done.returncode, done.stderr))
    result = json.loads(done.stdout)
    if LOG:  # every run's own figures, to tell a slow search from a slow exit
        stats = result["stats"]
        LOG.write("%s\t%.1f ms wall\t%s\tsearch %.1f ms\t%d expansions\t%.0f MB\n" % (
            " ".join(cmd[cmd.index("--planner"):]), 1000 * elapsed, result["status"],
            stats["time_ms"], stats["expansions"], stats["memory_bytes"] / 1e6))
        LOG.flush()
    return elapsed, result["status"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", default="build")
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--limits", default="0.2,1,10")
    p.add_argument("--tasks", default="18,19")
    p.add_argument("--commands", default="plan,bench", help="plan, bench or both")
    p.add_argument("--log", help="also write each `mpm plan` run's status, search time, "
                   "expansions and memory to this file")
    args = p.parse_args()
    global LOG
    LOG = open(args.log, "w") if args.log else None
    mpm = os.path.join(REPO, args.build, "bin", "mpm")
    task_set = json.load(open(TASK_SET))
    units = task_set["scene"]["units"]
    scene = os.path.join(REPO, task_set["scene"]["scene"])
    limits = [float(x) for x in args.limits.split(",")]
    with open("/proc/loadavg") as f:
        print("load before: %s" % " ".join(f.read().split()[:3]))
    print("| task | planner | command | limit s | runs | status | median overrun ms | "
          "largest overrun ms |")
    print("|---|---|---|---|---|---|---|---|")
    for index in (int(x) for x in args.tasks.split(",")):
        task = task_set["tasks"][index]
        plan = [mpm, "plan", "--scene", scene, "--units", str(units), "--json",
                "--start", radians(units, task["start"]), "--goal", radians(units, task["goal"])]
        for label, (plan_args, bench_name) in PLANNERS.items():
            commands = args.commands.split(",")
            if "plan" in commands:
                base = statistics.median(wall(plan + plan_args + ["--time-limit", "0"])[0]
                                         for _ in range(args.runs))
            for limit in limits:
                if "plan" in commands:
                    runs = [wall(plan + plan_args + ["--time-limit", str(limit)])
                            for _ in range(args.runs)]
                    over = [1000 * (t - base - limit) for t, _ in runs]
                    print("| %d | %s | plan | %g | %d | %s | %.0f | %.0f |" % (
                        index, label, limit, args.runs, "/".join(sorted({s for _, s in runs})),
                        statistics.median(over), max(over)), flush=True)
                if "bench" not in commands:
                    continue
                with tempfile.TemporaryDirectory() as out:
                    subprocess.run([mpm, "bench", "--tasks", TASK_SET, "--shard",
                                    "%d/%d" % (index, len(task_set["tasks"])), "--planners",
                                    bench_name, "--time-limit", str(limit), "--runs",
                                    str(args.runs), "--no-report", "--out", out],
                                   check=True, stdout=subprocess.DEVNULL)
                    logs = [os.path.join(out, f) for f in os.listdir(out) if f.endswith(".log")]
                    times = real_times(logs[0])
                over = [1000 * (t - limit) for t in times]
                print("| %d | %s | bench | %g | %d | time REAL | %.0f | %.0f |" % (
                    index, label, limit, len(times), statistics.median(over), max(over)),
                      flush=True)
    with open("/proc/loadavg") as f:
        print("load after: %s" % " ".join(f.read().split()[:3]))


def real_times(log):
    """The `time REAL` of every run in an OMPL Benchmark log."""
    lines = open(log).read().splitlines()
    at = next(i for i, line in enumerate(lines) if line.endswith(" planners"))
    at += 2  # the planner's name
    at += int(lines[at].split()[0]) + 1  # its common properties
    properties = int(lines[at].split()[0])
    names = [lines[at + 1 + k].rsplit(" ", 1)[0] for k in range(properties)]
    column = names.index("time")
    runs = int(lines[at + 1 + properties].split()[0])
    rows = lines[at + 2 + properties:at + 2 + properties + runs]
    return [float(row.split(";")[column]) for row in rows]


if __name__ == "__main__":
    main()
