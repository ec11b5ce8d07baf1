#!/usr/bin/python3
"""Experiment 4 (the paper's table 4, figures 19-21): configuration goals against end-effector
(xy) goals.

WA* at w = 1 ... 100 on arm2_cfg_hard and arm2_xy_hard (each the 200 hardest of 5000 random
2-link tasks): mean runtime, expansions and path cost over the optimum, by weight.
"""
import common as c

NAME = "4_cfg_vs_xy"
WEIGHTS = "1,1.1,1.2,1.5,2,4,10,30,100"
# Table 4 of the paper: mean runtime (ms), cfg vs xy; "about equal" at large w.
PAPER_MS = {1: (1025.0, 2491.2), 1.5: (901.7, 2445.2)}


def main():
    p = c.parser(__doc__.splitlines()[0])
    p.add_argument("--cfg-tasks", default="arm2_cfg_hard")
    p.add_argument("--xy-tasks", default="arm2_xy_hard")
    p.add_argument("--first", type=int, default=None, help="only the first N tasks of each")
    p.add_argument("--weights", default=WEIGHTS, help="default " + WEIGHTS)
    args = p.parse_args()
    weights = c.floats(args.weights)
    if args.quick:
        args.first, weights = min(args.first or 5, 5), [1.0, 2.0, 10.0]
    ctx = c.start(NAME, args)
    sets = [c.task_set(args.cfg_tasks).first(args.first),
            c.task_set(args.xy_tasks).first(args.first)]
    ctx.note("Tasks: %s; A* at w = 1, WA* above; 8 checks per step; time limit 60 s; the xy "
             "goal radius 0.05 m; mpm plan's default heuristics (cfg: the prefix distance; "
             "xy: the moves to the nearest goal configuration on lattices of up to 2^18 "
             "configurations)" %
             ", ".join("%d of `%s`" % (len(s.tasks), s.label) for s in sets))

    runs = c.Runs(ctx, ["set", "weight", "task"])
    c.sweep(ctx, runs, sets, weights)
    tables = {s.label: c.by_weight([r for r in runs.rows if r["set"] == s.label], weights)
              for s in sets}
    cfg, xy = tables[sets[0].label], tables[sets[1].label]
    joined = []
    for a, b in zip(cfg, xy):
        paper = PAPER_MS.get(a["w"], (None, None))
        joined.append({"w": a["w"], "cfg_ms": a["mean_ms"], "xy_ms": b["mean_ms"],
                       "cfg_median": a["median_ms"], "xy_median": b["median_ms"],
                       "cfg_exp": a["expansions"], "xy_exp": b["expansions"],
                       "cfg_cost": a["cost_ratio"], "xy_cost": b["cost_ratio"],
                       "solved": "%d/%d, %d/%d" % (a["solved"], a["tasks"], b["solved"], b["tasks"]),
                       "paper_cfg": paper[0], "paper_xy": paper[1]})
    md = c.write_table(ctx, "cfg_vs_xy", [
        ("w", "w"), ("solved cfg, xy", "solved"), ("cfg mean ms", "cfg_ms"),
        ("xy mean ms", "xy_ms"), ("cfg median ms", "cfg_median"), ("xy median ms", "xy_median"),
        ("cfg expansions", "cfg_exp"), ("xy expansions", "xy_exp"),
        ("cfg cost / opt", "cfg_cost"), ("xy cost / opt", "xy_cost"),
        ("paper cfg mean ms", "paper_cfg"), ("paper xy mean ms", "paper_xy")],
        joined, digits={"cfg_ms": 2, "xy_ms": 2, "cfg_median": 2, "xy_median": 2, "cfg_exp": 0,
                        "xy_exp": 0, "cfg_cost": 4, "xy_cost": 4})

    plt = c.pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    named = {"cfg goals": cfg, "xy goals": xy}
    c.weight_plot(axes[0], named, "mean_ms", "mean time [ms]", "Runtime (fig. 19)")
    c.weight_plot(axes[1], named, "expansions", "mean expansions", "Expansions (fig. 20)")
    c.weight_plot(axes[2], named, "cost_ratio", "mean cost / optimum", "Path cost (fig. 21)")
    ctx.finish([md], [c.save(ctx, fig, "cfg_vs_xy")])


if __name__ == "__main__":
    main()
