#!/usr/bin/python3
"""Experiment 2 (the paper's table 3, figures 15-16): the heuristic weight of Weighted A*.

WA* at w = 1 ... 100 on the 200 tasks of arm2_cfg_hard: mean runtime, expansions and path
cost over the optimum.
"""
import common as c

NAME = "2_heuristic_weight"
WEIGHTS = "1,1.1,1.2,1.5,2,4,10,30,100"
# Table 3 of the paper: mean runtime (ms) over its 200 hardest of 5000 2-link tasks.
PAPER_MS = {1: 1025.0, 1.1: 1003.7, 1.2: 977.0, 1.5: 901.7, 2: 774.6, 4: 525.0, 10: 424.7,
            30: 391.4, 100: 387.1}


def main():
    p = c.parser(__doc__.splitlines()[0])
    p.add_argument("--tasks", default="arm2_cfg_hard", help="task set (default arm2_cfg_hard)")
    p.add_argument("--first", type=int, default=None, help="only the first N tasks")
    p.add_argument("--weights", default=WEIGHTS, help="default " + WEIGHTS)
    p.add_argument("--paper-tasks", action="store_true",
                   help="the paper's 4_hard.scen on its cylinder arm and first map (slow: MuJoCo's "
                        "own collision checks)")
    args = p.parse_args()
    if args.paper_tasks:
        args.tasks = c.PAPER_DATA + "/4_hard.scen"
    weights = c.floats(args.weights)
    if args.quick:
        args.first, weights = min(args.first or 10, 10), [1.0, 2.0, 10.0]
    ctx = c.start(NAME + ("_paper" if args.paper_tasks else ""), args)
    tasks = c.task_set(args.tasks).first(args.first)
    ctx.note("Tasks: %d of `%s`; A* at w = 1, WA* above; 8 checks per step; time limit 60 s"
             % (len(tasks.tasks), tasks.label))

    runs = c.Runs(ctx, ["set", "weight", "task"])
    c.sweep(ctx, runs, [tasks], weights)
    table = c.by_weight(runs.rows, weights)
    for r in table:
        r["paper_ms"] = PAPER_MS.get(r["w"])
        r["paper_cost"] = "~1.18-1.20" if r["w"] == 10 else None
    md = c.write_table(ctx, "weights", [
        ("w", "w"), ("tasks", "tasks"), ("solved", "solved"), ("mean ms", "mean_ms"),
        ("median ms", "median_ms"), ("mean expansions", "expansions"),
        ("mean cost / optimum", "cost_ratio"), ("max cost / optimum", "max_cost_ratio"),
        ("paper mean ms", "paper_ms"), ("paper cost / optimum", "paper_cost")],
        table, digits=c.WEIGHT_DIGITS)

    plt = c.pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    c.weight_plot(axes[0], {"ours": table}, "mean_ms", "mean time [ms]", "Runtime (fig. 15)")
    c.weight_plot(axes[1], {"ours": table}, "expansions", "mean expansions", "Expansions")
    c.weight_plot(axes[2], {"ours": table}, "cost_ratio", "mean cost / optimum",
                  "Path cost (fig. 16)")
    ax2 = axes[0].twinx()
    paper = [(w, PAPER_MS[w]) for w in weights if w in PAPER_MS]
    ax2.plot([w for w, _ in paper], [m for _, m in paper], "s--", color="gray",
             label="paper (right axis)")
    ax2.set_ylabel("paper mean time [ms]")
    ax2.legend(fontsize=8, loc="center right")
    ctx.finish([md], [c.save(ctx, fig, "weights")])


if __name__ == "__main__":
    main()
