#!/usr/bin/env bash
# The test legs of `make test` (what CI runs), run side by side:
#   jazzy   .venv         Python 3.11, ROS 2 Jazzy wheels: every test, in two runs: `-m "not graph"`,
#                         then `-m graph`
#   kilted  .venv-kilted  Python 3.11, ROS 2 Kilted wheels: the planner_msgs build (setup.sh),
#                         then `-m graph`: the message and the multi-process graph tests
#   py310   .venv-py310   Python 3.10 (Humble's), no ROS: `-m "not ros"`, every test that does
#                         not need ROS (conftest.py marks `ros` the tests whose imports reach ROS)
# Each leg sets up its venv (scripts/setup.sh, quick when nothing changed), then runs pytest.
# The legs run in parallel, but never two legs' graph tests at once: a `-m graph` run holds
# build/.graph_tests.lock (graph tests wait on discovery and lost timing races when two legs
# ran them together). Jazzy runs its other tests first, while Kilted runs its graph tests.
# The first leg named prints as it goes, the others into build/test-LEG.log, printed when all
# are done. Every leg runs to its end whatever the others do; the summary names each leg's
# outcome, counts and time, and the exit status is non-zero when any leg failed, or any of its
# pytest runs collected or ran no test.
#   bash scripts/test_legs.sh [LEG...]      (default: jazzy kilted py310)
set -uo pipefail
cd "$(dirname "$0")/.."
[ $# -gt 0 ] || set -- jazzy kilted py310
mkdir -p build
PYTEST=(-m pytest -q -p no:cacheprovider)
SETUP_FAILED=97
NO_TEST=5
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

leg_runs() {  # the pytest runs of a leg, one marker expression a line
  case $1 in
    jazzy) printf '%s\n' 'not graph' graph ;;
    kilted) echo graph ;;
    py310) echo 'not ros' ;;
  esac
}

pytest_run() {  # pytest_run LEG VENV N EXPR: run one pytest run (graph runs hold the lock)
  local leg=$1 venv=$2 n=$3 expr=$4 status
  local cmd=("$venv/bin/python" "${PYTEST[@]}" --junitxml="build/test-$leg-$n.xml" -m "$expr" test)
  if [ "$expr" = graph ]; then
    exec 7> build/.graph_tests.lock
    printf '\n===== leg %s: waiting for the graph tests lock =====\n' "$leg"
    flock 7
  fi
  printf '\n===== leg %s: %s =====\n' "$leg" "${cmd[*]}"
  "${cmd[@]}"
  status=$?
  [ "$expr" != graph ] || exec 7>&-
  if [ "$status" = 0 ] && ! python3 scripts/junit_counts.py --ran "build/test-$leg-$n.xml"; then
    echo "leg $leg: pytest -m '$expr' ran no test"
    status=$NO_TEST
  fi
  return "$status"
}

run_leg() {  # run_leg LEG: set up its venv, run its tests; return the first failing status
  local leg=$1 env venv n=0 status worst=0 expr
  env=$(leg_env "$leg")
  venv=${env##*PLANNER_VENV=}
  printf '\n===== leg %s: setup (%s) =====\n' "$leg" "$env"
  env $env bash scripts/setup.sh || { echo "leg $leg: setup failed"; return "$SETUP_FAILED"; }
  while IFS= read -r expr; do
    n=$((n + 1))
    pytest_run "$leg" "$venv" "$n" "$expr"
    status=$?
    [ "$worst" != 0 ] || worst=$status
  done < <(leg_runs "$leg")
  return "$worst"
}

summary=()
failed=0
pids=()
for leg in "$@"; do
  rm -f build/test-"$leg"-*.xml "build/test-$leg.log" "build/test-$leg.status"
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
  xmls=(build/test-"$leg"-*.xml)
  counts=$(python3 scripts/junit_counts.py "${xmls[@]}" 2>/dev/null || echo 'no results')
  case $status in
    0) verdict=passed ;;
    "$SETUP_FAILED") verdict='FAILED in setup' ;;
    "$NO_TEST") verdict='FAILED: collected or ran no test' ;;
    *) verdict="FAILED (pytest exit $status)" ;;
  esac
  [ "$status" = 0 ] || failed=1
  summary+=("$(printf 'leg %-6s %-32s %s (%d s)' "$leg" "$verdict" "$counts" "$took")")
done
printf '\n===== test legs =====\n'
printf '%s\n' "${summary[@]}"
python3 scripts/junit_counts.py --total $(printf 'build/test-%s-*.xml ' "$@") 2>/dev/null
exit $failed
