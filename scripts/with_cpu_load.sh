#!/usr/bin/env bash
# Run a command while a busy loop keeps every core busy (a CPU load generator for robustness
# runs of the test suite), e.g.:  bash scripts/with_cpu_load.sh make test
# The loops stop when the command ends; the command's exit status is returned.
set -uo pipefail
[ $# -gt 0 ] || { echo "usage: $0 COMMAND [ARGS...]" >&2; exit 2; }
pids=()
for _ in $(seq "$(nproc)"); do
  ( while :; do :; done ) &
  pids+=("$!")
done
trap 'kill "${pids[@]}" 2>/dev/null' EXIT
"$@"
