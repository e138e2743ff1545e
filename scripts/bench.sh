#!/usr/bin/env bash
# Every benchmark figure the README and the issue notes quote, in one run (about 10 minutes).
# Writes bench_results/<timestamp>/ with each tool's results.json and a log; prints a summary.
# The machine has 2 cores: run it on a quiet machine and read the load averages it prints.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=${PLANNER_VENV:-.venv}
PY=$VENV/bin/python
OUT=${1:-bench_results/$(date +%Y%m%d-%H%M%S)}
mkdir -p "$OUT"
export AMENT_PREFIX_PATH=$(cd "$VENV" && pwd)${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}
step() { printf '\n== %s (load %s)\n' "$1" "$(cut -d' ' -f1-3 /proc/loadavg)"; }
timed() {  # timed NAME CMD...: run CMD, record its wall seconds and peak RSS
  local name=$1; shift
  /usr/bin/env time -f "$name wall_s=%e peak_rss_kb=%M" -o "$OUT/$name.time" "$@" \
    > "$OUT/$name.log" 2>&1 || { echo "$name failed, see $OUT/$name.log"; tail -20 "$OUT/$name.log"; return 1; }
  tail -n 25 "$OUT/$name.log"; cat "$OUT/$name.time"
}

step 'offline planner: 96 TidyBot scenarios, human notes + examples (model load included)'
timed eval_single_human "$VENV/bin/planner-eval" single --backend embedding --preference human \
  --out "$OUT/eval_single_human" --no-progress
step 'offline planner: examples only'
timed eval_single_examples "$VENV/bin/planner-eval" single --backend embedding \
  --preference examples --out "$OUT/eval_single_examples" --no-progress
step 'offline planner: its own offline summary'
timed eval_single_summary "$VENV/bin/planner-eval" single --backend embedding \
  --preference summary --out "$OUT/eval_single_summary" --no-progress
step 'offline planner: dynamic dev set (seed 0)'
timed eval_dynamic "$VENV/bin/planner-eval" dynamic --backend embedding --seed 0 \
  --out "$OUT/eval_dynamic" --no-progress
step 'TidyBot replay (must give 0.912)'
timed eval_replay "$VENV/bin/planner-eval" replay --out "$OUT/eval_replay" --no-progress
step 'semantic gate: dev pairs, baseline vs gate'
timed eval_gate "$VENV/bin/planner-eval" gate --out "$OUT/eval_gate" --no-progress
step 'semantic gate: model load and decision latency'
timed gate_latency "$PY" -m planner_pkg.tools.bench_gate
step 'sim_bridge: pick-and-place success and wall time per action'
timed sim_bench "$PY" -m planner_pkg.tools.bench_sim --trials 20 --seed 7 --out "$OUT/sim_bench"
step 'node graph: feedback -> plan latency, boundary overhead, demo wall time and peak RSS'
timed graph_bench "$PY" -m planner_pkg.tools.bench_graph --requests 100 --demo \
  --out "$OUT/graph_bench"
printf '\nall results in %s\n' "$OUT"
