#!/usr/bin/env bash
# The test legs of `make test` (what CI runs), run side by side:
#   jazzy   .venv         Python 3.11, ROS 2 Jazzy wheels: every test
#   kilted  .venv-kilted  Python 3.11, ROS 2 Kilted wheels: the planner_msgs build, the message
#                         and the multi-process graph tests
#   py310   .venv-py310   Python 3.10 (Humble's), no ROS: every test not marked `ros`
#                         (conftest.py marks the tests whose imports reach ROS)
# Each leg sets up its venv (scripts/setup.sh, quick when nothing changed), then runs pytest.
# The legs run in parallel (the graph tests mostly wait on discovery and timeouts, so the 2
# cores have room); the first leg named prints as it goes, the others into build/test-LEG.log,
# printed when all are done. Every leg runs to its end whatever the others do; the summary
# names each leg's outcome and counts, and the exit status is non-zero when any leg failed or
# ran no test.
#   bash scripts/test_legs.sh [LEG...]      (default: jazzy kilted py310)
set -uo pipefail
cd "$(dirname "$0")/.."
[ $# -gt 0 ] || set -- jazzy kilted py310
mkdir -p build
PYTEST=(-m pytest -q -p no:cacheprovider)
SETUP_FAILED=97
for leg in "$@"; do
  case $leg in jazzy | kilted | py310) ;; *) echo "unknown leg '$leg' (jazzy, kilted, py310)" >&2; exit 2 ;; esac
done

leg_env() {  # the setup.sh environment of a leg
  case $1 in
    jazzy) echo "PLANNER_DISTRO=jazzy PLANNER_VENV=${VENV:-.venv}" ;;
    kilted) echo "PLANNER_DISTRO=kilted PLANNER_VENV=${KILTED_VENV:-.venv-kilted}" ;;
    py310) echo "PLANNER_DISTRO=none PLANNER_PYTHON=3.10 PLANNER_VENV=${PY310_VENV:-.venv-py310}" ;;
  esac
}

run_leg() {  # run_leg LEG: set up its venv, run its tests; return pytest's status
  local leg=$1 env venv args
  env=$(leg_env "$leg")
  venv=${env##*PLANNER_VENV=}
  case $leg in
    jazzy) args=(test) ;;
    kilted) args=(test/test_messages.py test/test_graph_*.py) ;;
    py310) args=(-m 'not ros' test) ;;
  esac
  printf '\n===== leg %s: setup (%s) =====\n' "$leg" "$env"
  env $env bash scripts/setup.sh || { echo "leg $leg: setup failed"; return "$SETUP_FAILED"; }
  printf '\n===== leg %s: %s/bin/python -m pytest %s =====\n' "$leg" "$venv" "${args[*]}"
  "$venv/bin/python" "${PYTEST[@]}" --junitxml="build/test-$leg.xml" "${args[@]}"
}

summary=()
failed=0
pids=()
mkdir -p build
for leg in "$@"; do
  rm -f "build/test-$leg.xml" "build/test-$leg.log" "build/test-$leg.status"
done
for leg in "$@"; do  # each leg records its exit status and wall time
  ( started=$SECONDS
    if [ "$leg" = "$1" ]; then run_leg "$leg" 2>&1 | tee "build/test-$leg.log"; status=${PIPESTATUS[0]}
    else run_leg "$leg" > "build/test-$leg.log" 2>&1; status=$?; fi
    echo "$status $((SECONDS - started))" > "build/test-$leg.status"
    [ "$leg" = "$1" ] || printf '\n[test legs] leg %s finished (exit %s)\n' "$leg" "$status"
  ) &
  pids+=("$!")
done
wait "${pids[@]}"
for leg in "${@:2}"; do
  printf '\n===== leg %s: output (build/test-%s.log) =====\n' "$leg" "$leg"
  cat "build/test-$leg.log"
done
for leg in "$@"; do
  read -r status took < "build/test-$leg.status" || { status=1; took=0; }
  counts=$(python3 scripts/junit_counts.py "build/test-$leg.xml" 2>/dev/null || echo 'no results')
  case $status in
    0) verdict=passed ;;
    "$SETUP_FAILED") verdict='FAILED in setup' ;;
    5) verdict='FAILED: collected no test' ;;
    *) verdict="FAILED (pytest exit $status)" ;;
  esac
  if [ "$status" = 0 ] && ! python3 scripts/junit_counts.py --ran "build/test-$leg.xml"; then
    verdict='FAILED: ran no test'; status=5
  fi
  [ "$status" = 0 ] || failed=1
  summary+=("$(printf 'leg %-6s %-28s %s (%d s)' "$leg" "$verdict" "$counts" "$took")")
done
printf '\n===== test legs =====\n'
printf '%s\n' "${summary[@]}"
python3 scripts/junit_counts.py --total $(printf 'build/test-%s.xml ' "$@") 2>/dev/null
exit $failed
