#!/usr/bin/env bash
# Fuzzes one target, then minimises what it found into its committed corpus:
#
#   fuzz/run.sh TARGET [SECONDS] [libFuzzer options...]     (SECONDS: default 600)
#
# Needs the fuzz preset built (cmake --preset fuzz && cmake --build --preset fuzz). Inputs:
# the committed corpus fuzz/corpus/TARGET and fresh seeds (fuzz/make_seeds.py); new inputs
# go to build-fuzz/fuzz/TARGET/corpus, crashes to build-fuzz/fuzz/TARGET/artifacts, the
# log to build-fuzz/fuzz/TARGET/log.txt. Then `-merge=1 -use_counters=0` keeps a small set
# of inputs that covers every edge seen (hit counts aside, which would keep thousands), and
# that set replaces fuzz/corpus/TARGET.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: fuzz/run.sh TARGET [SECONDS] [libFuzzer options...]}
seconds=${2:-600}
shift $(( $# < 2 ? $# : 2 ))
bin=build-fuzz/bin/fuzz_$target
work=build-fuzz/fuzz/$target
seeds=$work/seeds/$target
[ -x "$bin" ] || { echo "run.sh: no $bin (cmake --build --preset fuzz)" >&2; exit 1; }

rm -rf "$work/seeds"
python3 fuzz/make_seeds.py "$work/seeds"
mkdir -p "$work/corpus" "$work/artifacts" "fuzz/corpus/$target"
dict=()
[ -f "fuzz/$target.dict" ] && dict=(-dict="fuzz/$target.dict")

"$bin" -max_total_time="$seconds" -timeout=10 -print_final_stats=1 "${dict[@]}" \
  -artifact_prefix="$work/artifacts/" "$@" "$work/corpus" "fuzz/corpus/$target" "$seeds" \
  2>&1 | tee "$work/log.txt"

rm -rf "$work/merged"
mkdir "$work/merged"
"$bin" -merge=1 -use_counters=0 "${dict[@]}" "$work/merged" "fuzz/corpus/$target" "$work/corpus" "$seeds" \
  2>&1 | tail -3
rm -rf "fuzz/corpus/$target"
mv "$work/merged" "fuzz/corpus/$target"
echo "run.sh: fuzz/corpus/$target: $(ls "fuzz/corpus/$target" | wc -l) files," \
  "$(du -sk "fuzz/corpus/$target" | cut -f1) KB"
