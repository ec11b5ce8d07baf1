#!/usr/bin/python3
"""Experiment 3 (the paper's figures 17-18): 3 and 4 links, share solved within a budget.

WA* at several weights on arm3_cfg and arm4_cfg, one run per task and weight with the largest
budget (300 s): the share solved within 1, 10, 60 and 300 s is read off the solve times, and
the whole cumulative curve is plotted.
"""
import common as c

NAME = "3_link_count"
BUDGETS = "1,10,60,300"
# The default slice keeps the full run within about 1-2 hours on a 2-core machine (every
# 4-link task that no weight solves costs the whole budget); widen it with the flags.
DEFAULTS = {"arm3_cfg": ("1,2,5,10,100", 100), "arm4_cfg": ("2,10,100", 20)}
PAPER = {"arm3_cfg": "within 1 s: 40-65 % (by w); with longer budgets 90-100 %; slowest w = 1 "
                     "task ~280 s (100 solvable random tasks)",
         "arm4_cfg": "w = 1: not all within 300 s; all within 300 s only at large w"}


def main():
    p = c.parser(__doc__.splitlines()[0])
    for s, (w, n) in DEFAULTS.items():
        arm = s.split("_")[0]
        p.add_argument("--%s-weights" % arm, default=w, help="default " + w)
        p.add_argument("--%s-first" % arm, type=int, default=n, help="tasks (default %d)" % n)
    p.add_argument("--budgets", default=BUDGETS, help="seconds (default %s); the largest is "
                   "every run's time limit" % BUDGETS)
    p.add_argument("--memory-limit", type=int, default=4096,
                   help="MB per search (default 4096); a search that hits it counts as unsolved")
    args = p.parse_args()
    budgets = c.floats(args.budgets)
    plan = {s: (c.floats(getattr(args, s.split("_")[0] + "_weights")),
                getattr(args, s.split("_")[0] + "_first")) for s in DEFAULTS}
    if args.quick:
        budgets = [0.1, 1.0, 5.0]
        plan = {"arm3_cfg": ([2.0, 10.0], 5), "arm4_cfg": ([10.0], 2)}
    ctx = c.start(NAME, args)
    sets = {s: c.task_set(s).first(n) for s, (_, n) in plan.items()}
    limit = max(budgets)
    ctx.note("Time limit %g s a run, memory limit %d MB a search; 8 checks per step; %s" % (
        limit, args.memory_limit, "; ".join("%s: %d tasks, w = %s" % (
            s, len(sets[s].tasks), ", ".join("%g" % w for w in plan[s][0])) for s in sets)))

    runs = c.Runs(ctx, ["set", "weight", "task"])
    for s, tasks in sets.items():
        c.sweep(ctx, runs, [tasks], plan[s][0], time_limit=limit, memory_limit=args.memory_limit)

    table = []
    plt = c.pyplot()
    fig, axes = plt.subplots(1, len(sets), figsize=(6.5 * len(sets), 4.5), squeeze=False)
    for ax, (s, tasks) in zip(axes[0], sets.items()):
        for w in plan[s][0]:
            rs = [r for r in runs.rows if r["set"] == s and r["weight"] == w]
            times = [r["time_ms"] / 1000.0 for r in rs if r["status"] == "solved"]
            row = {"set": s, "w": w, "tasks": len(rs), "solved": len(times),
                   "median_s": c.median(times), "max_s": max(times or [float("nan")]),
                   "expansions": c.mean([r["expansions"] for r in rs]),
                   "memory_limit": sum(1 for r in rs if r["status"] == "memory_limit"),
                   "cost_ratio": c.mean([c.ratio(r["cost"], r["optimal"]) for r in rs
                                         if r["status"] == "solved"])}
            for b in budgets:
                row["b%g" % b] = c.share_within(times, b, len(rs))
            table.append(row)
            c.solved_curve(ax, times, len(rs), limit, "w = %g" % w)
        for b in budgets:
            ax.axvline(b, color="gray", lw=0.5, ls=":")
        ax.set_title("%s: %d tasks (cf. paper fig. %s)" % (s, len(tasks.tasks),
                                                          "17" if "arm3" in s else "18"))
        ax.legend(fontsize=8)
    cols = [("set", "set"), ("w", "w"), ("tasks", "tasks")]
    cols += [("solved within %g s %%" % b, "b%g" % b) for b in budgets]
    cols += [("median s (solved)", "median_s"), ("max s (solved)", "max_s"),
             ("mean expansions", "expansions"), ("memory limit hit", "memory_limit"),
             ("cost / optimum", "cost_ratio")]
    md = c.write_table(ctx, "budgets", cols, table, digits={
        "median_s": 3, "max_s": 2, "expansions": 0, "cost_ratio": 4})
    for s in sets:
        ctx.note("Paper, %s: %s" % (s, PAPER[s]))
    ctx.finish([md], [c.save(ctx, fig, "solved_within_budget")])


if __name__ == "__main__":
    main()
