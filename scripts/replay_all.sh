#!/bin/bash
# Plans every task of every committed task set (scenes/tasks/*.json) at 8 checks per step and
# replays each plan in MuJoCo at 64 sub-steps per step (`mpm replay`), then prints a summary:
# how many plans are clean, how many touch an obstacle, how many tasks went unsolved.
#
#   scripts/replay_all.sh [--mpm build/bin/mpm] [--time-limit S] [--first N] [SET.json ...]
#
# Each set is planned with the search that decided its tasks were solvable: A* (w = 1), or
# WA* at the set's generator.search_weight. Exit code 0 when no plan touches anything, 1
# when some do, 2 on bad usage or a failure of mpm itself.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
mpm="$here/build/bin/mpm"
time_limit=60
first=0
sets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --mpm) mpm="$2"; shift 2 ;;
    --time-limit) time_limit="$2"; shift 2 ;;
    --first) first="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    -*) echo "replay_all.sh: unknown option '$1'" >&2; exit 2 ;;
    *) sets+=("$1"); shift ;;
  esac
done
[ ${#sets[@]} -gt 0 ] || sets=("$here"/scenes/tasks/*.json)
[ -x "$mpm" ] || { echo "replay_all.sh: '$mpm' is not executable (build first)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

exec /usr/bin/python3 - "$mpm" "$time_limit" "$first" "$work" "$here" "${sets[@]}" <<'PY'
import json, math, os, subprocess, sys, time
mpm, time_limit, first, work, root = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
total = {"clean": 0, "contacts": 0, "unsolved": 0}
failed = False
for path in sys.argv[6:]:
    ts = json.load(open(path))
    units = ts["scene"]["units"]
    scene = ts["scene"]
    if "scene" in scene:
        where = ["--scene", os.path.join(root, scene["scene"])]
    else:
        where = ["--robot", os.path.join(root, scene["robot"]), "--map", os.path.join(root, scene["map"])]
    weight = ts["generator"].get("search_weight", 1.0)
    planner = ["--planner", "astar"] if weight == 1.0 else ["--planner", "wastar", "--weight", repr(weight)]
    rad = lambda c: ",".join(repr(v * 2 * math.pi / units) for v in c)
    tasks = ts["tasks"][:first] if first > 0 else ts["tasks"]
    counts = {"clean": 0, "contacts": 0, "unsolved": 0}
    worst = []
    begin = time.time()
    for t in tasks:
        goal = (["--goal", rad(t["goal"])] if t["kind"] == "cfg" else
                ["--goal-xy", "%r,%r" % tuple(t["goal_xy"]), "--goal-tolerance", repr(t.get("tolerance", 0.05))])
        plan = os.path.join(work, "plan.json")
        p = subprocess.run([mpm, "plan", *where, "--units", str(units), "--checks-per-step", "8",
                            *planner, "--time-limit", time_limit, "--start", rad(t["start"]), *goal,
                            "--path-out", plan], capture_output=True, text=True)
        if p.returncode != 0:
            counts["unsolved"] += 1
            worst.append("task %d: plan exit %d: %s" % (t["id"], p.returncode, p.stdout.split("\n")[0]))
            if p.returncode in (1, 2):
                failed = True
            continue
        r = subprocess.run([mpm, "replay", *where, "--path", plan, "--substeps", "64", "--json"],
                           capture_output=True, text=True)
        if r.returncode not in (0, 1):
            failed = True
            worst.append("task %d: replay exit %d: %s" % (t["id"], r.returncode, r.stderr.strip()))
            continue
        j = json.loads(r.stdout)
        if j["clean"]:
            counts["clean"] += 1
        else:
            counts["contacts"] += 1
            deepest = max(j["contacts"], key=lambda c: c["depth"])
            worst.append("task %d: %d contacts, deepest %.4g m (%s - %s) at step %d sub-step %d" % (
                t["id"], len(j["contacts"]), deepest["depth"], deepest["geom1"], deepest["geom2"],
                deepest["step"], deepest["substep"]))
    for k in total:
        total[k] += counts[k]
    print("%s: %d tasks, %s: %d clean, %d with contacts, %d unsolved (%.0f s)" % (
        os.path.relpath(path, root), len(tasks), " ".join(planner[1:]), counts["clean"],
        counts["contacts"], counts["unsolved"], time.time() - begin), flush=True)
    for w in worst:
        print("  " + w, flush=True)
print("all: %d clean, %d with contacts, %d unsolved" % (total["clean"], total["contacts"], total["unsolved"]))
sys.exit(2 if failed else 1 if total["contacts"] else 0)
PY
