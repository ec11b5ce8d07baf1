#!/usr/bin/env python3
"""mpm from Python: the code to copy first (docs/PYTHON.md).

Plans one task on the default scene, checks a batch of configurations at once, plans the
first tasks of a committed task set and compares the costs with the optimal ones the set
records. Exits non-zero if anything disagrees. With --png FILE, also draws the plan.

Run from a build tree:  PYTHONPATH=build/python python3 examples/plan.py
"""
import argparse
import pathlib
import sys

import numpy as np

import mpm


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=str(pathlib.Path(mpm.scenes_dir) / "tasks" /
                                               "arm2_cfg_hard.json"))
    parser.add_argument("--first", type=int, default=10)
    parser.add_argument("--png", help="draw the first plan into this PNG file")
    args = parser.parse_args()

    # A scene: a complete MJCF file, robot + map (Scene.load(robot=..., map=...)), MJCF text
    # (Scene.from_string), or the default scene.
    scene = mpm.Scene.load()
    print(scene, scene.joint_names, "checker:", scene.checker())

    # One task, radians in, radians out; what `mpm plan --start 0,0 --goal-xy -1,1.2` does.
    plan = mpm.plan(scene, [0.0, 0.0], goal_xy=(-1.0, 1.2))
    print(plan, "expansions:", plan.stats["expansions"], "time:", plan.stats["time_ms"], "ms")
    if not plan.solved:
        return 1

    # Collision checks in bulk, on the planners' checker, the GIL released: the share of a
    # grid of configurations that collides.
    grid = np.stack(np.meshgrid(np.linspace(-np.pi, np.pi, 200, endpoint=False),
                                np.linspace(-np.pi, np.pi, 200, endpoint=False)), -1)
    colliding = scene.is_colliding(grid.reshape(-1, scene.dof))
    print(f"{colliding.mean():.1%} of a 200 x 200 grid collides")
    if scene.is_colliding(plan.path).any():
        return 1

    # A task set: each task planned as the benchmarks plan it, costs checked.
    tasks = mpm.TaskSet.load(args.tasks)
    task_scene = tasks.load_scene()
    total_ms = 0.0
    for task in tasks[:args.first]:
        p = mpm.plan(task_scene, task=task)
        total_ms += p.stats["time_ms"]
        if task.optimal_cost is not None and p.cost != task.optimal_cost:
            print(f"task {task.id}: cost {p.cost}, the set says {task.optimal_cost}")
            return 1
    print(f"{args.first} tasks of {args.tasks}: optimal costs, {total_ms:.0f} ms of search")

    if args.png:
        import matplotlib.image
        matplotlib.image.imsave(args.png, mpm.render(scene, plan, width=400, height=400))
        print("wrote", args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
