#!/usr/bin/env bash
# Issue 8's performance targets, measured on the paper's own task files (read in place
# from the shared paper-data folder, never copied) and on our committed task sets.
# Usage: scripts/perf_targets.sh [BUILD_DIR] [PAPER_DATA_DIR]  (Release build!)
# Prints one table per target; docs/PERFORMANCE.md quotes them with the date and commit.
set -euo pipefail
build=${1:-build}
paper=${2:-../shared/paper-data}
bench="$build/bin/mpm_lattice_benchmark"
[ -x "$bench" ] || { echo "no $bench: build first (make build)" >&2; exit 1; }
[ -d "$paper" ] || { echo "no paper-data folder $paper" >&2; exit 1; }
first2="--robot scenes/robots/arm2_cylinder.xml --map scenes/maps/experiment_first.xml"
first3="--robot scenes/robots/arm3_cylinder_paper.xml --map scenes/maps/experiment_first.xml"
first4="--robot scenes/robots/arm4_cylinder.xml --map scenes/maps/experiment_first.xml"

run() {  # title, then the benchmark's arguments
  local title=$1
  shift
  echo "## $title"
  echo "\$ mpm_lattice_benchmark $*"
  "$bench" "$@" | tail -n +1
  echo
}

echo "# $(date -u +%F) commit $(git rev-parse --short HEAD)$(git diff --quiet || echo '+dirty'), load: $(cut -d' ' -f1-3 /proc/loadavg)"
run "1. 2 links, 4_hard, C = 1" $first2 --tasks "$paper/4_hard.scen" --checks-per-step 1 --planners astar,lazy-astar,wastar2
run "1. 2 links, 4_hard, C = 8" $first2 --tasks "$paper/4_hard.scen" --checks-per-step 8 --planners astar
run "2. 2 links, xy 4_2-dof_pos_hard, C = 1" $first2 --tasks "$paper/4_2-dof_pos_hard.scen" --checks-per-step 1 --planners astar
run "3. 3 links, 3-dof_hard first 20, C = 1" $first3 --tasks "$paper/3-dof_hard.scen" --first 20 --checks-per-step 1 --planners astar,lazy-astar --time-limit 30
run "3. 3 links, scenes/tasks/arm3_cfg.json, C = 8" --scene scenes/arm3_experiment.xml --tasks scenes/tasks/arm3_cfg.json --checks-per-step 8 --planners astar --time-limit 10
run "4. 4 links, 4-dof_hard first 20, C = 1" $first4 --tasks "$paper/4-dof_hard.scen" --first 20 --checks-per-step 1 --planners astar,wastar10 --time-limit 30
run "4. 4 links, scenes/tasks/arm4_cfg.json, C = 8" --scene scenes/arm4_experiment.xml --tasks scenes/tasks/arm4_cfg.json --checks-per-step 8 --planners astar,wastar5 --time-limit 10
