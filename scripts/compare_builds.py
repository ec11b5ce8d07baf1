#!/usr/bin/python3
"""Whether two builds plan alike: `mpm plan` of each on the same tasks, compared exactly.

For a change meant to leave the planner's answers alone (a faster container, a smaller
record): status, cost, expansions, generated states and the path of every task must be
identical. Runs are capped by expansions, not time, so the comparison is deterministic.

Usage: scripts/compare_builds.py BEFORE_BUILD AFTER_BUILD [--tasks scenes/tasks/arm4_cfg.json]
           [--first 30] [--planner astar] [--max-expansions 1200000]
Exits 1 if any task differs.
"""
import argparse
import json
import math
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("before")
    p.add_argument("after")
    p.add_argument("--tasks", default=os.path.join(REPO, "scenes", "tasks", "arm4_cfg.json"))
    p.add_argument("--first", type=int, default=30)
    p.add_argument("--planner", default="astar")
    p.add_argument("--max-expansions", type=int, default=1200000)
    args = p.parse_args()
    task_set = json.load(open(args.tasks))
    units = task_set["scene"]["units"]
    scene = os.path.join(REPO, task_set["scene"]["scene"])

    def radians(values):
        return ",".join(repr(v * 2 * math.pi / units) for v in values)

    def plan(build, task):
        done = subprocess.run(
            [os.path.join(build, "bin", "mpm"), "plan", "--scene", scene, "--units", str(units),
             "--json", "--start", radians(task["start"]), "--goal", radians(task["goal"]),
             "--planner", args.planner, "--max-expansions", str(args.max_expansions),
             "--time-limit", "3600"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if done.returncode not in (0, 3, 4, 5, 6, 7, 8):  # outcomes (docs/CLI.md), not errors
            sys.exit("%s: exit %d\n%s" % (build, done.returncode, done.stderr))
        j = json.loads(done.stdout)
        return (j["status"], j["cost"], j["stats"]["expansions"], j["stats"]["generated"],
                j["path_units"])

    differ = 0
    for index, task in enumerate(task_set["tasks"][:args.first]):
        a, b = plan(args.before, task), plan(args.after, task)
        differ += a != b
        print("%d %s: %s, cost %s, %d expansions, %d generated%s" % (
            index, "same" if a == b else "DIFFERENT", a[0], a[1], a[2], a[3],
            "" if a == b else "; after: %s, cost %s, %d expansions" % b[:3]), flush=True)
    print("%d of %d tasks differ" % (differ, min(args.first, len(task_set["tasks"]))))
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
