#!/usr/bin/python3
"""Experiment 1 (the paper's figures 12-13): collision checks per lattice step.

A* (w = 1) on the first 100 tasks of arm2_cfg_hard at C = 8, 4, 2, 1 checks per step: mean
and median search time, the share of it spent checking edges, and how many of the plans
`mpm replay` finds in contact when it drives them through MuJoCo at 64 sub-steps a step.
"""
import common as c

NAME = "1_collision_resolution"
# The paper: mean runtime over 100 2-link tests (its checker: a full simulator step, or
# mj_kinematics + mj_collision, "boost"); plans in contact (of 100) by its replay.
PAPER = {8: {"contacts": "0"},
         4: {"ms": "269.3 (201.2 boost)", "contacts": "0"},
         2: {"contacts": "23 (2 or 1)"},
         1: {"ms": "128.5 (107.4 boost)", "contacts": "23 (2 or 1)"}}


def main():
    p = c.parser(__doc__.splitlines()[0])
    p.add_argument("--tasks", default="arm2_cfg_hard", help="task set (default arm2_cfg_hard)")
    p.add_argument("--first", type=int, default=100, help="tasks (default 100)")
    p.add_argument("--checks", default="8,4,2,1", help="values of C (default 8,4,2,1)")
    p.add_argument("--substeps", type=int, default=64, help="replay sub-steps (default 64)")
    p.add_argument("--paper-tasks", action="store_true",
                   help="the paper's 4_hard.scen on its cylinder arm and first map (slow: MuJoCo's "
                        "own collision checks)")
    args = p.parse_args()
    if args.paper_tasks:
        args.tasks = c.PAPER_DATA + "/4_hard.scen"
    if args.quick:
        args.first = min(args.first, 5)
    ctx = c.start(NAME + ("_paper" if args.paper_tasks else ""), args)
    tasks = c.task_set(args.tasks).first(args.first)
    checks = [int(x) for x in args.checks.split(",")]
    ctx.note("Tasks: the first %d of `%s`; A* (w = 1), time limit 60 s; replay at %d sub-steps"
             % (len(tasks.tasks), tasks.label, args.substeps))

    runs = c.Runs(ctx, ["checks", "task"])
    total = len(checks) * len(tasks.tasks)
    for t in tasks.tasks:  # every C of a task in a row: the machine's load drifts slowly
        for C in checks:
            if runs.has(checks=C, task=t.id):
                continue
            plan_file = ctx.tmp("plans", "c%d_task%d.json" % (C, t.id))
            row = c.plan(ctx, tasks, t, checks=C, path_out=plan_file)
            row.update({"clean": None, "contacts": None, "steps_in_contact": None,
                        "max_depth": None})
            if row["status"] == "solved":
                row.update(c.replay(ctx, tasks, plan_file, args.substeps))
            runs.add(row)
            c.progress(ctx, len(runs.rows), total, "plans")

    table = []
    for C in checks:
        rs = [r for r in runs.rows if r["checks"] == C]
        solved = [r for r in rs if r["status"] == "solved"]
        total_ms = sum(r["time_ms"] for r in rs)
        table.append({
            "C": C, "tasks": len(rs), "solved": len(solved),
            "mean_ms": c.mean([r["time_ms"] for r in rs]),
            "median_ms": c.median([r["time_ms"] for r in rs]),
            "collision_ms": c.mean([r["time_collision_ms"] for r in rs]),
            "other_ms": c.mean([r["time_ms"] - r["time_collision_ms"] for r in rs]),
            "share": 100.0 * sum(r["time_collision_ms"] for r in rs) / total_ms if total_ms else None,
            "checks_per_task": c.mean([r["collision_checks"] for r in rs]),
            "expansions": c.mean([r["expansions"] for r in rs]),
            "cost_ratio": c.mean([c.ratio(r["cost"], r["optimal"]) for r in solved]),
            "in_contact": sum(1 for r in solved if r["clean"] is False),
            "contact_steps": sum(r["steps_in_contact"] or 0 for r in solved),
            "max_depth_mm": 1000.0 * max([r["max_depth"] or 0.0 for r in solved] or [0.0]),
            "paper_ms": PAPER.get(C, {}).get("ms", "-"),
            "paper_contacts": PAPER.get(C, {}).get("contacts", "-"),
        })
    md = c.write_table(ctx, "resolution", [
        ("C", "C"), ("tasks", "tasks"), ("solved", "solved"), ("mean ms", "mean_ms"),
        ("median ms", "median_ms"), ("mean checking ms", "collision_ms"),
        ("mean other ms", "other_ms"), ("checking share %", "share"),
        ("collision checks / task", "checks_per_task"), ("expansions / task", "expansions"),
        ("cost / optimum", "cost_ratio"), ("plans in contact", "in_contact"),
        ("steps in contact", "contact_steps"), ("deepest contact mm", "max_depth_mm"),
        ("paper mean ms", "paper_ms"), ("paper plans in contact", "paper_contacts")],
        table, digits={"mean_ms": 2, "median_ms": 2, "collision_ms": 2, "other_ms": 2,
                       "checks_per_task": 0, "expansions": 0, "cost_ratio": 4,
                       "max_depth_mm": 2})

    plt = c.pyplot()
    labels = [str(r["C"]) for r in table]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.bar(labels, [r["collision_ms"] for r in table], label="edge checking")
    a1.bar(labels, [r["other_ms"] for r in table], bottom=[r["collision_ms"] for r in table],
           label="rest of the search")
    a1.set_xlabel("checks per step C")
    a1.set_ylabel("mean time per task [ms]")
    a1.set_title("Search time (cf. paper fig. 12)")
    a1.legend()
    a2.bar(labels, [r["share"] for r in table])
    a2.set_xlabel("checks per step C")
    a2.set_ylabel("share of time in edge checking [%]")
    a2.set_ylim(0, 100)
    a2.set_title("Checking share (cf. paper fig. 13)")
    plots = [c.save(ctx, fig, "time_by_checks")]
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.bar(labels, [r["in_contact"] for r in table])
    ax.set_xlabel("checks per step C")
    ax.set_ylabel("plans in contact at %d sub-steps" % args.substeps)
    ax.set_title("Plans that graze obstacles (of %d)" % len(tasks.tasks))
    plots.append(c.save(ctx, fig, "contacts_by_checks"))
    ctx.finish([md], plots)


if __name__ == "__main__":
    main()
