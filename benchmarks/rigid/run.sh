#!/usr/bin/env bash
# Runs the rigid-body suite (benchmarks/rigid/<problem>/problem.cfg, made by
# scripts/make_rigid_suite.py): qmp, prm, rrtconnect, kpiece, est and qrrt,
# all in one `qmp bench` per problem, and writes each problem's OMPL log,
# JSON summary and box plot into benchmarks/rigid/results/, then the table
# of benchmarks/rigid/README.md (benchmarks/rigid/table.py).
#
# Usage: benchmarks/rigid/run.sh [--runs N] [--time-limit S] [--qmp PATH]
#                                [--seed N] [--only NAME]...
#   --runs N        runs per planner (default 10)
#   --time-limit S  seconds per run (default 60)
#   --qmp PATH      the qmp executable (default: build/qmp)
#   --seed N        seed of the first run (default 1)
#   --only NAME     run only this problem; repeatable
# The full run (8 problems x 6 planners x 10 runs x up to 60 s) takes up
# to eight hours.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
runs=10
time_limit=60
seed=1
qmp="$root/build/qmp"
only=()
# qmp last, as benchmarks/run-paper.sh orders them.
planners=prm,rrtconnect,kpiece,est,qrrt,qmp

while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --time-limit) time_limit="$2"; shift 2 ;;
    --qmp) qmp="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

out="$here/results"
mkdir -p "$out"
for dir in "$here"/*/; do
  name="$(basename "$dir")"
  [ -f "$dir/problem.cfg" ] || continue
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " =~ " $name " ]]; then continue; fi
  echo "== $name" >&2
  "$qmp" bench "$dir/problem.cfg" --planners "$planners" --runs "$runs" \
    --time-limit "$time_limit" --seed "$seed" --quiet \
    --log "$out/$name.log" --json "$out/$name.json" --db '' --plot "$out/$name.svg"
done
command="benchmarks/rigid/run.sh --runs $runs --time-limit $time_limit --seed $seed"
/usr/bin/python3 "$here/table.py" "$out" "$here/README.md" "$command"
