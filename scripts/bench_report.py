#!/usr/bin/python3
"""Summary of an mpm benchmark database (made by ompl_benchmark_statistics from the logs of
`mpm bench`): a table per planner on stdout and PNG plots beside the database.

    bench_report.py DIR/results.db --out DIR

Times are wall-clock seconds per run as OMPL's Benchmark measured them; a run that did not
solve its task counts with the time it ran (the time limit, or less when it gave up). Costs
are L1 joint travel in lattice units (the lattice planners' cost), relative to the task's
optimum where the task set records one.
"""
import argparse
import math
import os
import sqlite3
import sys


def columns(cur, table):
    return {row[1] for row in cur.execute("PRAGMA table_info(%s)" % table)}


def percentile(values, p):
    if not values:
        return float("nan")
    v = sorted(values)
    pos = p * (len(v) - 1)
    i = int(pos)
    if i + 1 >= len(v) or pos == i:
        return v[i]
    if math.isinf(v[i + 1]):  # a quantile between a finite and an infinite value
        return math.inf
    return v[i] + (pos - i) * (v[i + 1] - v[i])


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def load(db):
    con = sqlite3.connect(db)
    cur = con.cursor()
    run_cols, exp_cols = columns(cur, "runs"), columns(cur, "experiments")
    opt = "e.optimal_cost" if "optimal_cost" in exp_cols else "NULL"
    raw = "r.lattice_cost" if "lattice_cost" in run_cols else "NULL"
    simp = "r.simplified_lattice_cost" if "simplified_lattice_cost" in run_cols else "NULL"
    rows = cur.execute(
        "SELECT p.name, e.id, e.timelimit, %s, r.time, r.solved, %s, %s "
        "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
        "JOIN experiments e ON r.experimentid = e.id ORDER BY p.id, e.id, r.id" % (opt, raw, simp)
    ).fetchall()
    planners = []
    data = {}
    for name, exp, limit, optimal, time, solved, cost, simplified in rows:
        if name not in data:
            planners.append(name)
            data[name] = []
        data[name].append(dict(exp=exp, limit=limit, optimal=optimal, time=time or 0.0,
                               solved=bool(solved), cost=cost, simplified=simplified))
    return planners, data


def table(planners, data, out):
    header = "%-34s %6s %8s %11s %11s %10s %10s" % (
        "planner", "runs", "solved", "median s", "p90 s", "cost/opt", "simp/opt")
    print(header, file=out)
    print("-" * len(header), file=out)
    for name in planners:
        runs = data[name]
        solved = [r for r in runs if r["solved"]]
        times = [r["time"] for r in runs]
        ratio = [r["cost"] / r["optimal"] for r in solved if r["optimal"] and r["cost"] is not None]
        sratio = [r["simplified"] / r["optimal"] for r in solved
                  if r["optimal"] and r["simplified"] is not None]
        fmt = lambda x: "-" if math.isnan(x) else "%.3f" % x
        print("%-34s %6d %7.1f%% %11.4f %11.4f %10s %10s" % (
            name[:34], len(runs), 100.0 * len(solved) / len(runs), percentile(times, 0.5),
            percentile(times, 0.9), fmt(mean(ratio)), fmt(mean(sratio))), file=out)


def plots(planners, data, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    # Time distribution of the solved runs.
    fig, ax = plt.subplots(figsize=(max(6, 1.1 * len(planners)), 4.5))
    ax.boxplot([[r["time"] for r in data[n] if r["solved"]] or [float("nan")] for n in planners])
    ax.set_xticks(range(1, len(planners) + 1))
    ax.set_xticklabels(planners, rotation=30, ha="right")
    # A log axis needs a positive time: where no run solved (OMPL's horn at a short limit),
    # the plot stays empty rather than failing the report.
    if any(r["solved"] and r["time"] > 0 for n in planners for r in data[n]):
        ax.set_yscale("log")
    ax.set_ylabel("time per solved run [s]")
    ax.set_title("Planning time")
    fig.tight_layout()
    path = os.path.join(outdir, "time_distribution.png")
    fig.savefig(path, dpi=110)
    written.append(path)
    plt.close(fig)

    # Share solved within a budget, as in the paper's figures 17, 18, 25, 26.
    limit = max(r["limit"] for n in planners for r in data[n])
    smallest = min([r["time"] for n in planners for r in data[n] if r["solved"] and r["time"] > 0]
                   or [limit / 1000])
    budgets = [smallest * (limit / smallest) ** (i / 199.0) for i in range(200)]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for n in planners:
        runs = data[n]
        ax.plot(budgets, [100.0 * sum(1 for r in runs if r["solved"] and r["time"] <= b) / len(runs)
                          for b in budgets], label=n)
    ax.set_xscale("log")
    ax.set_xlabel("time budget [s]")
    ax.set_ylabel("solved [%]")
    ax.set_ylim(0, 105)
    ax.set_title("Solved within a time budget")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path = os.path.join(outdir, "solved_vs_time.png")
    fig.savefig(path, dpi=110)
    written.append(path)
    plt.close(fig)

    # Cost against time.
    fig, ax = plt.subplots(figsize=(7, 4.5))
    any_cost = False
    for n in planners:
        pts = [(r["time"], (r["simplified"] if r["simplified"] is not None else r["cost"]) /
                (r["optimal"] or 1.0))
               for r in data[n] if r["solved"] and (r["cost"] is not None)]
        if pts:
            any_cost = True
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, label=n)
    ax.set_xscale("log")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("path cost / optimum (simplified where simplified)")
    ax.set_title("Path cost against time")
    if any_cost:
        ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path = os.path.join(outdir, "cost_vs_time.png")
    fig.savefig(path, dpi=110)
    written.append(path)
    plt.close(fig)
    return written


# ---- anytime: best cost over time, from the progress table ----

# Times to the first solution (any cost: inf x the reference), then to 1.05x and 1.0x it.
REACH_FACTORS = (math.inf, 1.05, 1.0)
# Relative slack when comparing a cost with a multiple of the reference: the sampling
# planners' costs come back from radians, so an optimum-cost path may sit an ulp above it.
REACH_TOLERANCE = 1e-9
FINAL_COST_SLACK = 1e-5


def load_anytime(db):
    """Every run's best cost as a step function of time, relative to its task's reference.

    A lattice planner's steps are the paths it published (runs.published_solutions, exact
    times). Any other run's are its progress samples with a best cost (OMPL logs "inf", no
    solution yet, as NULL), then, for a solved run, its final cost (runs.lattice_cost) at its
    final time; those times are rounded up to the progress grid (mpm bench
    --progress-period). Costs are in lattice units: the lattice planners (the runs with
    "expansions") log theirs so; the others log the path-length objective's radians.
    The reference is the experiment's optimal_cost, else the least cost any run reached on
    the task. Returns a list of task sets, each a dict with name, planners (in the order
    of plannerConfigs), runs {planner: [dict(steps=[(time, cost / reference)])]}, tasks,
    with_optimum (tasks whose reference is their optimum), without_reference (tasks no run
    solved: left out) and limit (the longest time limit)."""
    con = sqlite3.connect(db)
    cur = con.cursor()
    tables = {row[0] for row in cur.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    if "progress" not in tables or "best_cost" not in columns(cur, "progress"):
        con.close()
        return []
    run_cols, exp_cols = columns(cur, "runs"), columns(cur, "experiments")
    pick = lambda cols, table, col: "%s.%s" % (table, col) if col in cols else "NULL"
    rows = cur.execute(
        "SELECT r.id, p.name, e.id, %s, %s, %s, e.timelimit, r.time, r.solved, %s, %s, %s "
        "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
        "JOIN experiments e ON r.experimentid = e.id ORDER BY p.id, e.id, r.id" % (
            pick(exp_cols, "e", "tasks_file"), pick(exp_cols, "e", "optimal_cost"),
            pick(exp_cols, "e", "units"), pick(run_cols, "r", "lattice_cost"),
            pick(run_cols, "r", "expansions"),
            pick(run_cols, "r", "published_solutions"))).fetchall()
    samples = {}
    for runid, time, cost in cur.execute(
            "SELECT runid, time, best_cost FROM progress WHERE best_cost IS NOT NULL "
            "ORDER BY runid, time"):
        samples.setdefault(runid, []).append((time, cost))
    con.close()

    runs = []
    for (runid, planner, exp, tasks_file, optimal, units, limit, time, solved, final,
         expansions, published) in rows:
        scale = 1.0 if expansions is not None or not units else units / (2.0 * math.pi)
        steps = sorted((t, c * scale) for t, c in samples.get(runid, []))
        if published:
            # The lattice planner's own log of every path it published, at exact times.
            steps = published_steps(published)
            final = None
        # The sampling planners' lattice_cost is OMPL's "solution length", logged to 6
        # significant digits: within that of a sample before it, it is that sample's cost.
        earlier = [c for t, c in steps if t <= (time or 0.0)]
        if solved and final is not None and (
                not earlier or final < min(earlier) * (1.0 - FINAL_COST_SLACK)):
            steps.append((time or 0.0, final))
            steps.sort()
        best, monotone = math.inf, []
        for t, c in steps:
            if c < best * (1.0 - REACH_TOLERANCE):  # not the same cost back from radians
                best = c
                monotone.append((t, c))
        runs.append(dict(planner=planner, exp=exp, group=tasks_file or "", optimal=optimal,
                         limit=limit or 0.0, steps=monotone))

    reference = {}
    for r in runs:
        if r["optimal"]:
            reference[r["exp"]] = r["optimal"]
        elif r["steps"]:
            reference[r["exp"]] = min(reference.get(r["exp"], math.inf), r["steps"][-1][1])
    sets = {}
    for r in runs:
        g = sets.setdefault(r["group"], dict(name=r["group"], planners=[], runs={}, tasks=set(),
                                             with_optimum=set(), without_reference=set(),
                                             limit=0.0))
        g["tasks"].add(r["exp"])
        g["limit"] = max(g["limit"], r["limit"])
        if r["optimal"]:
            g["with_optimum"].add(r["exp"])
        if r["exp"] not in reference:
            g["without_reference"].add(r["exp"])
            continue
        if r["planner"] not in g["runs"]:
            g["planners"].append(r["planner"])
            g["runs"][r["planner"]] = []
        ref = reference[r["exp"]]
        g["runs"][r["planner"]].append(dict(steps=[(t, c / ref) for t, c in r["steps"]]))
    return list(sets.values())


def published_steps(text):
    """The run property published_solutions, "t:c;t:c" (seconds, lattice cost), as steps."""
    steps = []
    for item in text.split(";"):
        t, c = item.split(":")
        steps.append((float(t), float(c)))
    return sorted(steps)


def value_at(steps, t):
    """A run's best relative cost at time t: its last step at or before t (inf before)."""
    v = math.inf
    for when, cost in steps:
        if when > t:
            break
        v = cost
    return v


def time_to_reach(steps, factor):
    """When a run's best cost first came within factor x the reference (inf: never)."""
    for when, cost in steps:
        if cost <= factor * (1.0 + REACH_TOLERANCE):
            return when
    return math.inf


def reference_note(group):
    known, tasks = len(group["with_optimum"]), len(group["tasks"])
    note = "reference: the optimum (%d of %d tasks)" % (known, tasks)
    if known < tasks:
        note += ", else the best cost any planner reached"
    if group["without_reference"]:
        note += "; left out: %d task(s) that no run solved" % len(group["without_reference"])
    return note


def anytime_table(groups, out):
    fmt = lambda x: "inf" if math.isinf(x) else "%.4f" % x
    for g in groups:
        print("", file=out)
        print("Time to reach the reference cost, %s%s" % (
            (os.path.basename(g["name"]) + ", ") if g["name"] else "", reference_note(g)),
            file=out)
        head = "%-34s %6s" % ("planner", "runs")
        for f in REACH_FACTORS:
            label = "first med s" if math.isinf(f) else "%.2fx med s" % f
            head += " %11s %11s %8s" % (label, "(reached)", "reached")
        print(head, file=out)
        print("-" * len(head), file=out)
        for name in g["planners"]:
            runs = g["runs"][name]
            line = "%-34s %6d" % (name[:34], len(runs))
            for f in REACH_FACTORS:
                times = [time_to_reach(r["steps"], f) for r in runs]
                reached = [t for t in times if not math.isinf(t)]
                line += " %11s %11s %8s" % (fmt(percentile(times, 0.5)),
                                            fmt(percentile(reached, 0.5)) if reached else "-",
                                            "%d/%d" % (len(reached), len(runs)))
            print(line, file=out)
    print("(med s: median over all runs, a run that never reached counting as infinite; "
          "(reached): median over the runs that reached)", file=out)


def quartile_curves(runs, limit):
    """Times (every step of every run, and the limit) and the 25/50/75 % quantiles of the
    runs' best relative cost there."""
    times = sorted({t for r in runs for t, _ in r["steps"]} | {limit})
    curves = ([], [], [])
    for t in times:
        values = [value_at(r["steps"], t) for r in runs]
        for curve, p in zip(curves, (0.25, 0.5, 0.75)):
            curve.append(percentile(values, p))
    return times, curves


def anytime_plot(groups, outdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(groups), 1, figsize=(10, 4.8 * len(groups)), squeeze=False)
    for ax, g in zip(axes[:, 0], groups):
        curves = {n: quartile_curves(g["runs"][n], g["limit"]) for n in g["planners"]}
        finite = [v for _, cs in curves.values() for c in cs for v in c if not math.isinf(v)]
        top = max(finite + [1.0]) * 1.05 + 0.01
        nan_inf = lambda c: [float("nan") if math.isinf(v) else v for v in c]
        for n in g["planners"]:
            times, (q25, q50, q75) = curves[n]
            if all(math.isinf(v) for v in q25):
                continue
            line, = ax.step(times, nan_inf(q50), where="post", label=n)
            # The band only where both quartiles are finite: an infinite upper quartile
            # (a quarter of the runs without a solution yet) would fill the whole height.
            ax.fill_between(times, nan_inf(q25), nan_inf(q75), step="post", alpha=0.15,
                            color=line.get_color(), linewidth=0)
            for q in (q25, q75):
                ax.step(times, nan_inf(q), where="post", color=line.get_color(), linewidth=0.6,
                        linestyle=":")
        ax.set_xscale("log")
        bottom = min(finite + [1.0])
        ax.set_ylim(bottom - 0.03 * (top - bottom), top)  # keeps the 1.0 lines off the frame
        ax.set_xlabel("time [s]")
        ax.set_ylabel("best cost / reference")
        ax.set_title("Best cost over time%s: median (solid) and quartiles (dotted) of the "
                     "runs\n%s" % (
            (" (" + os.path.basename(g["name"]) + ")") if g["name"] else "",
            reference_note(g)), fontsize=9)
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    path = os.path.join(outdir, "best_cost_vs_time.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("--out", default=None, help="folder for the PNG plots")
    parser.add_argument("--no-plots", action="store_true")
    args = parser.parse_args()
    if not os.path.exists(args.db):
        sys.exit("bench_report.py: no database '%s'" % args.db)
    planners, data = load(args.db)
    if not planners:
        sys.exit("bench_report.py: '%s' has no runs" % args.db)
    table(planners, data, sys.stdout)
    groups = load_anytime(args.db)
    if groups:
        anytime_table(groups, sys.stdout)
    if not args.no_plots:
        outdir = args.out or os.path.dirname(args.db) or "."
        written = plots(planners, data, outdir)
        if groups:
            written.append(anytime_plot(groups, outdir))
        for path in written:
            print("plot: " + path)


if __name__ == "__main__":
    main()
