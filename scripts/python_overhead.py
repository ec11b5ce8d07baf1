#!/usr/bin/python3
"""What the Python module costs against the C++ tools (docs/PERFORMANCE.md, "Python").

mpm.plan on the first 30 tasks of scenes/tasks/arm2_cfg_hard.json (wall time per call, and
the search's own stats["time_ms"]), and Scene.is_colliding on 10^6 uniform random
configurations of the 2-link arm on the experiment map; compare with
  build/bin/mpm_lattice_benchmark --tasks scenes/tasks/arm2_cfg_hard.json --first 30 --planners astar
  build/bin/mujoco_tests --gtest_also_run_disabled_tests --gtest_filter='*CheckTiming*'
Usage: PYTHONPATH=build/python scripts/python_overhead.py
"""
import os
import statistics
import time

import numpy as np

import mpm

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    tasks = mpm.TaskSet.load(os.path.join(REPO, "scenes", "tasks", "arm2_cfg_hard.json"))
    scene = tasks.load_scene()
    first = list(tasks)[:30]
    for t in first[:3]:
        mpm.plan(scene, task=t)
    wall, search = [], []
    for t in first:
        begin = time.perf_counter()
        plan = mpm.plan(scene, task=t)
        wall.append(time.perf_counter() - begin)
        assert plan.status == "solved", plan.message
        search.append(plan.stats["time_ms"])
    print("mpm.plan, 30 tasks: total %.1f ms wall (median %.2f ms), search time_ms total %.1f ms"
          % (sum(wall) * 1e3, statistics.median(wall) * 1e3, sum(search)))

    arm = mpm.Scene.load(robot=os.path.join(REPO, "scenes", "robots", "arm2.xml"),
                         map=os.path.join(REPO, "scenes", "maps", "experiment.xml"))
    q = np.random.default_rng(99).uniform(-np.pi, np.pi, size=(10**6, arm.dof))
    arm.is_colliding(q[:1000])
    best = min(_timed(arm.is_colliding, q) for _ in range(3))
    print("is_colliding, 10^6 configurations: %.0f ns each (best of 3)" % (best / 1e6 * 1e9))


def _timed(f, *args):
    begin = time.perf_counter()
    f(*args)
    return time.perf_counter() - begin


if __name__ == "__main__":
    main()
