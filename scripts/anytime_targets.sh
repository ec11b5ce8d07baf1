#!/usr/bin/env bash
# Issue 22's measurements: ARA* (lattice-arastar) against lattice A*, WA* at ARA*'s initial
# weight (without the shortcut: ARA*'s first iteration is that search alone), and the
# sampling planners, every planner on the same checker (native, the default) at 8 checks
# per step, progress sampled every 5 ms. Usage: scripts/anytime_targets.sh [BUILD_DIR]
# [OUT_DIR] [FIRST] [TIME_LIMIT] (Release build!). Prints each `mpm bench` table;
# docs/RESULTS.md quotes them with the date and commit.
set -euo pipefail
build=${1:-build}
out=${2:-out/anytime}
first=${3:-10}
limit=${4:-10}
mpm="$build/bin/mpm"
[ -x "$mpm" ] || { echo "no $mpm: build first (make build)" >&2; exit 1; }
lattice="lattice-arastar,lattice-astar,lattice-wastar:weight=3:shortcut=0"
sampling="rrtconnect,rrtstar,informedrrtstar"

run() {  # title, then mpm bench's arguments
  echo "## $1"
  shift
  echo "\$ mpm bench $*"
  "$mpm" bench --time-limit "$limit" --progress-period 0.005 "$@" | sed -n '/^planner/,$p' |
    grep -v '^plot:\|^database:\|^OMPL plots:'
  echo
}

echo "# $(date -u +%F) commit $(git rev-parse --short HEAD)$(git diff --quiet || echo '+dirty'), load: $(cut -d' ' -f1-3 /proc/loadavg)"
# The lattice planners on whole sets (they end in milliseconds), the sampling planners,
# which run to the limit, on the first $first tasks.
run "2 links, arm2_cfg_hard, lattice planners" --tasks scenes/tasks/arm2_cfg_hard.json \
  --planners "$lattice" --out "$out/arm2_lattice"
run "3 links, arm3_cfg, lattice planners" --tasks scenes/tasks/arm3_cfg.json \
  --planners "$lattice" --out "$out/arm3_lattice"
run "2 links, arm2_cfg_hard, first $first" --tasks scenes/tasks/arm2_cfg_hard.json --first "$first" \
  --planners "lattice-arastar,$sampling,bitstar" --out "$out/arm2"
# BIT* (OMPL 1.5.2) crashes on this set's task index 7 (docs/RESULTS.md).
run "3 links, arm3_cfg, first $first" --tasks scenes/tasks/arm3_cfg.json --first "$first" \
  --planners "lattice-arastar,$sampling" --out "$out/arm3"
run "4 links, arm4_cfg, all" --tasks scenes/tasks/arm4_cfg.json \
  --planners lattice-arastar,lattice-astar --out "$out/arm4"
