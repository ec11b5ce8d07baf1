#!/usr/bin/python3
"""Experiment 6 (new): the lattice planners against OMPL's sampling planners.

`mpm bench` on the committed task sets: every planner gets the same state space, the same
collision checker (`--checker`: native, the default, or mujoco) and the same motion validator
at 8 checks per lattice step. Solved
share, OMPL Benchmark's wall-clock time per run, and path cost in lattice units (L1 joint
travel over delta) before and after OMPL's simplification, over the optimum where the task
set records one, else over the best raw path any planner found for the task.
"""
import os
import shutil

import common as c

NAME = "6_sampling_planners"
PLANNERS = ("lattice-astar,lattice-wastar:weight=2,lattice-lazy-astar,"
            "rrtconnect,rrt,prm,lazyprm,rrtstar,bitstar")
# PRM and LazyPRM before RRT* and BIT*, which leave their objective in the task's problem
# definition (docs/BENCHMARK.md).
# (set, tasks, seconds a run): RRT* and BIT* use every run's whole time limit, so tasks x limit
# sets the duration; this default is ~30 minutes on a 2-core machine.
# BIT*'s set-up draws goal states until the goal's maxSampleCount(), 2^32 - 1 for an xy
# goal region, so it never starts on xy tasks (docs/BENCHMARK.md).
NOT_FOR_XY = {"bitstar"}
SETS = "arm2_cfg_hard:30:2,arm2_xy_hard:30:2,arm3_cfg:20:5,arm4_cfg:10:10"
# OMPL 1.5.2's BIT* sometimes segfaults in publishSolution: it runs in processes of its own,
# so that a crash loses its run only, not the other planners' runs of that task.
FRAGILE = {"bitstar"}


def main():
    p = c.parser(__doc__.splitlines()[0])
    p.add_argument("--planners", default=PLANNERS, help="`mpm bench --planners` (default %s)"
                   % PLANNERS)
    p.add_argument("--sets", default=SETS,
                   help="comma-separated SET:TASKS:SECONDS (default %s)" % SETS)
    p.add_argument("--bench-dir", default=None,
                   help="where the OMPL logs and results.db go (default BUILD/experiments/%s/bench)"
                        % NAME)
    p.add_argument("--checker", default="native", choices=("native", "mujoco"),
                   help="every planner's collision checker (`mpm bench --checker`; default "
                        "native); mujoco writes into %s_mujoco" % NAME)
    args = p.parse_args()
    name = NAME if args.checker == "native" else NAME + "_mujoco"
    planners = args.planners.split(",")
    sets = [(s, int(n), float(t)) for s, n, t in (x.split(":") for x in args.sets.split(","))]
    if args.quick:
        # Not BIT*: the quick run is CTest's check of this script, and BIT*'s crashes in
        # OMPL (FRAGILE) end an ASan build's process with exit code 1, like a real failure.
        planners = ["lattice-astar", "rrtconnect", "prm", "rrtstar"]
        sets = [("arm2_cfg_hard", 2, 2.0), ("arm2_xy_hard", 1, 2.0)]
    ctx = c.start(name, args)
    bench_dir = c.bench_folder(ctx, args.bench_dir, planners)
    ctx.note("Checker: `%s` for every planner (`mpm bench --checker %s`)" % (
        args.checker, args.checker))
    ctx.note("Sets: " + "; ".join("%d tasks of `%s`, %g s a run" % (n, s, t) for s, n, t in sets))

    runs = c.Runs(ctx, ["set", "planner", "task"])
    for s, n, limit in sets:
        if any(r["set"] == s for r in runs.rows):
            continue
        tasks = c.task_set(s)
        mine = planners
        if any(t.kind == "xy" for t in tasks.tasks):
            mine = [x for x in planners if x.split(":")[0] not in NOT_FOR_XY]
            if mine != planners:
                ctx.note("%s: without %s (xy goals)" % (s, ", ".join(
                    x for x in planners if x not in mine)))
        groups = [[x for x in mine if x.split(":")[0] not in FRAGILE]]
        groups += [[x] for x in mine if x.split(":")[0] in FRAGILE]
        rows = []
        for k, group in enumerate(g for g in groups if g):
            out = os.path.join(bench_dir, s, str(k))
            if os.path.isdir(out):
                shutil.rmtree(out)  # old logs would be merged into the database
            got, crashed = c.bench(ctx, tasks, group, limit, out, first=n,
                                   checker=args.checker)
            rows += got
            # A crashed run counts as unsolved, under the name its planner logs with.
            name = got[0]["planner"] if got and len(group) == 1 else ",".join(group)
            rows += [{"planner": name, "task": t, "time_s": None, "solved": False,
                      "status": "crashed"} for t in crashed]
            if crashed:
                ctx.note("%s, %s: the bench process crashed on every try (3) on tasks %s: "
                         "those runs are missing" % (s, ",".join(group), ", ".join(
                             str(t) for t in crashed)))
        for r in rows:
            r["set"] = s
            r["limit_s"] = limit
            runs.add(r)
        print("%s: %s done (%.0f s so far)" % (NAME, s, c.time.time() - ctx.began), flush=True)

    table = []
    plt = c.pyplot()
    fig, axes = plt.subplots(1, len(sets), figsize=(5.5 * len(sets), 4.5), squeeze=False)
    fig2, axes2 = plt.subplots(1, len(sets), figsize=(5.5 * len(sets), 4.5), squeeze=False)
    for k, (s, n, limit) in enumerate(sets):
        rs = [r for r in runs.rows if r["set"] == s]
        # The reference cost of a task: its optimum, else the best raw path of any planner.
        best = {}
        for r in rs:
            if r["solved"] and r["cost"] is not None:
                best[r["task"]] = min(best.get(r["task"], r["cost"]), r["cost"])
        # As logged: a lattice planner or one with parameters under its list item, the
        # others under OMPL's own name ("RRTConnect").
        names = list(dict.fromkeys(r["planner"] for r in rs))
        for name in names:
            mine = [r for r in rs if r["planner"] == name]
            solved = [r for r in mine if r["solved"]]

            def rel(key):
                return c.mean([c.ratio(r[key], r.get("optimal") or best.get(r["task"]))
                               for r in solved])
            table.append({
                "set": s, "planner": name, "runs": len(mine),
                "crashed": sum(1 for r in mine if r.get("status") == "crashed"),
                "solved": 100.0 * len(solved) / len(mine) if mine else None,
                "median_s": c.median([r["time_s"] for r in mine]),
                "mean_s": c.mean([r["time_s"] for r in mine]),
                "p90_s": c.percentile([r["time_s"] for r in mine], 0.9),
                "cost": c.mean([r["cost"] for r in solved]),
                "simplified": c.mean([r["simplified_cost"] for r in solved]),
                "cost_ratio": rel("cost"), "simplified_ratio": rel("simplified_cost"),
                "reference": "optimum" if any(r.get("optimal") for r in mine) else "best found",
                "limit": limit})
            c.solved_curve(axes[0][k], [r["time_s"] for r in solved], len(mine), limit, name)
        axes[0][k].set_title("%s: %d tasks, %g s a run" % (s, n, limit))
        axes[0][k].legend(fontsize=7)
        ax = axes2[0][k]
        rows = [t for t in table if t["set"] == s]
        x = list(range(len(rows)))
        ax.bar([i - 0.2 for i in x], [t["cost_ratio"] for t in rows], 0.4, label="raw")
        ax.bar([i + 0.2 for i in x], [t["simplified_ratio"] for t in rows], 0.4,
               label="simplified")
        ax.set_xticks(x)
        ax.set_xticklabels([t["planner"] for t in rows], rotation=40, ha="right", fontsize=7)
        ax.axhline(1.0, color="gray", lw=0.5)
        ax.set_ylabel("path cost / %s" % (rows[0]["reference"] if rows else "optimum"))
        ax.set_title(s)
        ax.legend(fontsize=7)
    md = c.write_table(ctx, "planners", [
        ("set", "set"), ("planner", "planner"), ("runs", "runs"), ("crashed", "crashed"),
        ("solved %", "solved"),
        ("median s", "median_s"), ("mean s", "mean_s"), ("p90 s", "p90_s"),
        ("raw cost", "cost"), ("simplified cost", "simplified"),
        ("raw / reference", "cost_ratio"), ("simplified / reference", "simplified_ratio"),
        ("reference", "reference")],
        table, digits={"median_s": 4, "mean_s": 4, "p90_s": 4, "cost_ratio": 3,
                       "simplified_ratio": 3})
    ctx.finish([md], [c.save(ctx, fig, "solved_within_budget"), c.save(ctx, fig2, "path_cost")])


if __name__ == "__main__":
    main()
