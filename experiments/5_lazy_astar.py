#!/usr/bin/python3
"""Experiment 5 (the paper's table 5): A* against Lazy A* for 2, 3 and 4 links.

Both at the same weight on arm2_cfg_hard, arm3_cfg and arm4_cfg: runtime, the share of
pushed (generated) nodes that get expanded, collision checks, and whether the costs agree.
"""
import common as c

NAME = "5_lazy_astar"
# Table 5 of the paper: Lazy A* ~2x faster, same cost; expanded / pushed.
PAPER = {2: "28 %", 3: "19 %", 4: "16 %"}


def main():
    p = c.parser(__doc__.splitlines()[0])
    p.add_argument("--weight", type=float, default=1.0, help="for 2 and 3 links (default 1)")
    p.add_argument("--time-limit", type=float, default=60.0, help="s a run (default 60)")
    p.add_argument("--arm4-weight", type=float, default=1.0, help="default 1")
    p.add_argument("--arm4-first", type=int, default=20, help="4-link tasks (default 20)")
    p.add_argument("--arm4-time-limit", type=float, default=30.0, help="default 30 s")
    p.add_argument("--memory-limit", type=int, default=4096, help="MB a search (default 4096)")
    p.add_argument("--paper-tasks", action="store_true",
                   help="2 links only, the paper's 4_hard.scen on its cylinder arm and first map "
                        "(slow: MuJoCo's own collision checks)")
    args = p.parse_args()
    # (links, set, tasks, weight, time limit)
    sets = [(2, "arm2_cfg_hard", None, args.weight, args.time_limit),
            (3, "arm3_cfg", None, args.weight, args.time_limit),
            (4, "arm4_cfg", args.arm4_first, args.arm4_weight, args.arm4_time_limit)]
    if args.paper_tasks:
        sets = [(2, c.PAPER_DATA + "/4_hard.scen", None, args.weight, args.time_limit)]
    if args.quick:
        sets = [(2, "arm2_cfg_hard", 5, 1.0, 10.0), (3, "arm3_cfg", 3, 1.0, 10.0),
                (4, "arm4_cfg", 2, 10.0, 5.0)]
    ctx = c.start(NAME + ("_paper" if args.paper_tasks else ""), args)
    loaded = [(links, c.task_set(s).first(n), w, t) for links, s, n, w, t in sets]
    ctx.note("8 checks per step, memory limit %d MB; %s" % (args.memory_limit, "; ".join(
        "%d links: %d of `%s`, w = %g, time limit %g s" % (links, len(ts.tasks), ts.label, w, t)
        for links, ts, w, t in loaded)))

    runs = c.Runs(ctx, ["set", "planner", "task"])
    total = 2 * sum(len(ts.tasks) for _, ts, _, _ in loaded)
    for links, ts, w, limit in loaded:
        for t in ts.tasks:  # both planners on a task in a row: the machine's load drifts
            for planner in ("astar", "lazy-astar"):
                if not runs.has(set=ts.label, planner=planner, task=t.id):
                    row = {"set": ts.label, "links": links}
                    row.update(c.plan(ctx, ts, t, planner=planner, weight=w, time_limit=limit,
                                      memory_limit=args.memory_limit))
                    runs.add(row)
                c.progress(ctx, len(runs.rows), total, "plans")

    table = []
    for links, ts, w, limit in loaded:
        a = {r["task"]: r for r in runs.rows if r["set"] == ts.label and r["planner"] == "astar"}
        z = {r["task"]: r for r in runs.rows if r["set"] == ts.label and r["planner"] != "astar"}
        both = [t for t in a if t in z and a[t]["status"] == z[t]["status"] == "solved"]
        A, Z = [a[t] for t in both], [z[t] for t in both]

        def share(rs):
            return 100.0 * sum(r["expansions"] for r in rs) / max(1, sum(r["generated"] for r in rs))
        table.append({
            "links": links, "set": ts.label, "w": w, "tasks": len(a),
            "solved": "%d, %d" % (sum(r["status"] == "solved" for r in a.values()),
                                  sum(r["status"] == "solved" for r in z.values())),
            "both": len(both),
            "astar_ms": c.mean([r["time_ms"] for r in A]), "lazy_ms": c.mean([r["time_ms"] for r in Z]),
            "astar_median": c.median([r["time_ms"] for r in A]),
            "lazy_median": c.median([r["time_ms"] for r in Z]),
            "speedup": c.ratio(sum(r["time_ms"] for r in A), sum(r["time_ms"] for r in Z)),
            "astar_share": share(A), "lazy_share": share(Z),
            "astar_checks": c.mean([r["collision_checks"] for r in A]),
            "lazy_checks": c.mean([r["collision_checks"] for r in Z]),
            "astar_edges": c.mean([r["edge_evaluations"] for r in A]),
            "lazy_edges": c.mean([r["edge_evaluations"] for r in Z]),
            "same_cost": "%d/%d" % (sum(a[t]["cost"] == z[t]["cost"] for t in both), len(both)),
            "paper_share": PAPER[links]})
    md = c.write_table(ctx, "lazy_astar", [
        ("links", "links"), ("set", "set"), ("w", "w"), ("tasks", "tasks"),
        ("solved A*, Lazy", "solved"), ("both solved", "both"), ("A* mean ms", "astar_ms"),
        ("Lazy mean ms", "lazy_ms"), ("A* median ms", "astar_median"),
        ("Lazy median ms", "lazy_median"), ("A* time / Lazy time", "speedup"),
        ("A* expanded / pushed %", "astar_share"), ("Lazy expanded / pushed %", "lazy_share"),
        ("A* edge evaluations", "astar_edges"), ("Lazy edge evaluations", "lazy_edges"),
        ("A* collision checks", "astar_checks"), ("Lazy collision checks", "lazy_checks"),
        ("same cost", "same_cost"), ("paper expanded / pushed (Lazy)", "paper_share")],
        table, digits={"astar_ms": 2, "lazy_ms": 2, "astar_median": 2, "lazy_median": 2,
                       "speedup": 2, "astar_edges": 0, "lazy_edges": 0, "astar_checks": 0,
                       "lazy_checks": 0})
    ctx.note("Means over the tasks both planners solved; time = the search's wall clock")

    plt = c.pyplot()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    x = list(range(len(table)))
    labels = ["%d links" % r["links"] for r in table]
    a1.bar([i - 0.2 for i in x], [r["astar_ms"] for r in table], 0.4, label="A*")
    a1.bar([i + 0.2 for i in x], [r["lazy_ms"] for r in table], 0.4, label="Lazy A*")
    a1.set_xticks(x)
    a1.set_xticklabels(labels)
    a1.set_yscale("log")
    a1.set_ylabel("mean time [ms] (tasks both solved)")
    a1.legend()
    a2.bar([i - 0.2 for i in x], [r["astar_share"] for r in table], 0.4, label="A*")
    a2.bar([i + 0.2 for i in x], [r["lazy_share"] for r in table], 0.4, label="Lazy A*")
    a2.set_xticks(x)
    a2.set_xticklabels(labels)
    a2.set_ylabel("expanded / pushed [%]")
    a2.legend()
    ctx.finish([md], [c.save(ctx, fig, "lazy_astar")])


if __name__ == "__main__":
    main()
