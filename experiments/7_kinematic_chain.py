#!/usr/bin/python3
"""Experiment 7 (new): OMPL's KinematicChain "horn" benchmark on MuJoCo, issue 23.

`mpm bench` on scenes/tasks/hornN.json (scenes/horn/hornN.xml, written by
scripts/generate_maps.py from OMPL 1.5.2's demos/KinematicChain.h): the demo's five planners
(STRIDE, EST, KPIECE1, RRT, PRM) at OMPL's defaults, RRTConnect and BIT*, and the lattice
planners (WA*, ARA*), all with the same state space, collision checker and motion validator
at 8 checks per lattice step and 256 units. The demo asks for 60 s, 1024 MB and 20 runs a
planner; the defaults here are smaller (said in the README). The lattice planners run where
the lattice holds the chain's joints; elsewhere mpm bench skips them and the table says why.
Path length is joint travel: the L1 sum of every joint's motion along the path, in radians
(SO2 joints the short way), of the raw path and of OMPL's simplified one.
"""
import os
import shutil

import common as c

NAME = "7_kinematic_chain"
# The demo's five, then RRTConnect; PRM before BIT*, which leaves its objective in the
# task's problem definition (docs/BENCHMARK.md). ARA* starts at WA*'s weight 5 (from its
# default 3 it finds nothing on the 5-link horn within 10 s) and runs on to a proven optimum
# or the limit. BIT* runs in processes of its own (OMPL
# 1.5.2's BIT* sometimes segfaults in publishSolution).
PLANNERS = ("lattice-wastar:weight=5,lattice-arastar:initial_weight=5,stride,est,kpiece,rrt,prm,"
            "rrtconnect,bitstar")
FRAGILE = {"bitstar"}
SIZES = "5,10,15,20"
UNITS = 256


def travel(cost):
    """Lattice units (L1 joint travel over delta, as mpm bench logs it) to radians."""
    return None if cost is None else cost * 2.0 * c.math.pi / UNITS


def main():
    p = c.parser(__doc__.splitlines()[0])
    p.add_argument("--planners", default=PLANNERS, help="`mpm bench --planners` (default %s)"
                   % PLANNERS)
    p.add_argument("--sizes", default=SIZES, help="link counts n (default %s)" % SIZES)
    p.add_argument("--runs", type=int, default=3, help="runs a planner and n (default 3; the "
                   "demo's 20)")
    p.add_argument("--time-limit", type=float, default=20.0,
                   help="seconds a run (default 20; the demo's 60)")
    p.add_argument("--memory-limit", type=int, default=1024, help="MB a run (default 1024, "
                   "the demo's)")
    p.add_argument("--checker", default="mujoco", choices=("native", "mujoco"),
                   help="every planner's collision checker (default mujoco; native answers "
                        "the same, tests/mujoco/horn_test.cpp)")
    p.add_argument("--bench-dir", default=None,
                   help="where the OMPL logs and results.db go (default BUILD/experiments/%s/"
                        "bench)" % NAME)
    args = p.parse_args()
    planners = args.planners.split(",")
    sizes = [int(x) for x in args.sizes.split(",")]
    runs, limit = args.runs, args.time_limit
    if args.quick:
        # The lattice planner where it runs today (n = 5) and where it may not (n = 10).
        planners = ["lattice-wastar:weight=5", "kpiece", "rrtconnect"]
        sizes, runs, limit = [5, 10], 1, 1.0
    ctx = c.start(NAME, args)
    bench_dir = c.bench_folder(ctx, args.bench_dir, planners, "%d run(s) each" % runs)
    ctx.note("Request: %d run(s) a planner and n, %g s, %d MB (OMPL's demo: 20 runs, 60 s, "
             "1024 MB); checker `%s` for every planner, 8 checks per step, %d units" % (
                 runs, limit, args.memory_limit, args.checker, UNITS))
    ctx.note("Start (0, pi/n, ..., pi/n), goal (pi - 0.001, 0, ..., 0), both off the lattice: "
             "the lattice planners join them to their nearest lattice configurations with "
             "checked straight motions (scenes/README.md)")

    table_runs = c.Runs(ctx, ["n", "planner", "run"])
    skipped_rows = c.Runs(ctx, ["n", "planner"], "skipped.csv")
    for n in sizes:
        if any(r["n"] == n for r in table_runs.rows + skipped_rows.rows):
            continue
        tasks = c.task_set("horn%d" % n)
        groups = [[x for x in planners if x.split(":")[0] not in FRAGILE]]
        groups += [[x] for x in planners if x.split(":")[0] in FRAGILE]
        rows, skipped, refused = [], {}, []
        for k, group in enumerate(g for g in groups if g):
            out = os.path.join(bench_dir, "horn%d" % n, str(k))
            if os.path.isdir(out):
                shutil.rmtree(out)  # old logs would be merged into the database
            got, crashed = c.bench(ctx, tasks, group, limit, out, checker=args.checker,
                                   memory_limit=args.memory_limit, runs=runs, skipped=skipped,
                                   refused=refused)
            if refused:  # the scene itself: no planner runs on it
                for planner in planners:
                    skipped[planner] = refused[0]
                break
            rows += got
            name = got[0]["planner"] if got and len(group) == 1 else ",".join(group)
            rows += [{"planner": name, "task": t, "time_s": None, "solved": False,
                      "status": "crashed"} for _ in range(runs) for t in crashed]
            if crashed:
                ctx.note("n = %d, %s: the bench process crashed on every try (3): those runs "
                         "are missing" % (n, ",".join(group)))
        counts = {}
        for r in rows:
            r["n"] = n
            r["run"] = counts[r["planner"]] = counts.get(r["planner"], 0) + 1
            r["limit_s"] = limit
            table_runs.add(r)
        for planner, why in skipped.items():
            skipped_rows.add({"n": n, "planner": planner, "why": why})
        print("%s: n = %d done (%.0f s so far)" % (NAME, n, c.time.time() - ctx.began), flush=True)

    table = []
    for n in sizes:
        rs = [r for r in table_runs.rows if r["n"] == n]
        for name in dict.fromkeys(r["planner"] for r in rs):
            mine = [r for r in rs if r["planner"] == name]
            solved = [r for r in mine if r["solved"]]
            table.append({
                "n": n, "planner": name, "runs": len(mine),
                "solved": 100.0 * len(solved) / len(mine) if mine else None,
                "median_s": c.median([r["time_s"] for r in mine]),
                "median_solved_s": c.median([r["time_s"] for r in solved]),
                "travel": c.median([travel(r["cost"]) for r in solved]),
                "simplified": c.median([travel(r["simplified_cost"]) for r in solved]),
                "note": ""})
        for r in skipped_rows.rows:
            if r["n"] == n:
                table.append({"n": n, "planner": r["planner"], "runs": 0, "solved": None,
                              "note": "skipped: " + r["why"]})
    md = c.write_table(ctx, "horn", [
        ("n", "n"), ("planner", "planner"), ("runs", "runs"), ("solved %", "solved"),
        ("median s", "median_s"), ("median s (solved)", "median_solved_s"),
        ("raw travel rad", "travel"), ("simplified travel rad", "simplified"), ("note", "note")],
        table, digits={"median_s": 3, "median_solved_s": 3, "travel": 2, "simplified": 2})

    plt = c.pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.5))
    names = list(dict.fromkeys(t["planner"] for t in table if t["runs"]))
    for name in names:
        mine = [t for t in table if t["planner"] == name and t["runs"]]
        xs = [t["n"] for t in mine]
        axes[0].plot(xs, [t["solved"] for t in mine], "o-", label=name)
        axes[1].plot(xs, [t["median_s"] for t in mine], "o-", label=name)
        axes[2].plot(xs, [t["simplified"] for t in mine], "o-", label=name)
    for ax, label in zip(axes, ("solved [%]", "median time [s] (unsolved: the limit)",
                                "median simplified joint travel [rad]")):
        ax.set_xlabel("links n")
        ax.set_ylabel(label)
        ax.set_xticks(sizes)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylim(-5, 105)
    axes[1].set_yscale("log")
    axes[0].legend(fontsize=7)
    fig.suptitle("horn, %d run(s), %g s, checker %s" % (runs, limit, args.checker))
    ctx.finish([md], [c.save(ctx, fig, "horn")])


if __name__ == "__main__":
    main()
