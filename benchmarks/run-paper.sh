#!/usr/bin/env bash
# Runs the QMP paper's four experiments, each with one `qmp bench` command,
# against OMPL's planners, and writes each one's OMPL log (<name>.log), JSON
# summary (<name>.json), Planner Arena database (<name>.db, made from the log
# by ompl_benchmark_statistics, Debian package ompl-demos) and box plot of
# the run times (<name>.svg) into benchmarks/results/<name>/.
#
# Usage: benchmarks/run-paper.sh [--runs N] [--time-limit S] [--qmp PATH]
#                                [--primitive] [--only NAME]...
#   --runs N        runs per planner (default 10, as in the paper)
#   --time-limit S  seconds per run (default 60, as in the paper)
#   --qmp PATH      the qmp executable (default: build/qmp)
#   --primitive     use the primitive-geometry KUKA and Baxter, which do not
#                   need ../shared (chosen anyway when ../shared is missing)
#   --only NAME     run only this experiment (double_l, snake, kuka, baxter);
#                   repeatable
# The full run (4 experiments x 6 planners x 10 runs x up to 60 s) takes
# up to four hours.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
runs=10
time_limit=60
qmp="$root/build/qmp"
primitive=0
only=()
# qmp runs last: with qmp before another planner, `qmp bench` crashed (in
# OMPL's Benchmark, collecting the next planner's parameters) when this
# script was written.
planners=prm,rrtconnect,est,kpiece,qrrt,qmp

while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --time-limit) time_limit="$2"; shift 2 ;;
    --qmp) qmp="$2"; shift 2 ;;
    --primitive) primitive=1; shift ;;
    --only) only+=("$2"); shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "run-paper.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

if [ ! -x "$qmp" ]; then
  echo "run-paper.sh: no qmp executable at $qmp; build it first:" >&2
  echo "  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build --target qmp_cli" >&2
  exit 1
fi

# The real robot models live in ../shared beside the repository.
if [ "$primitive" = 0 ] && [ ! -f "$root/../shared/assets/kuka_lwr/kuka_lwr.urdf" ]; then
  echo "run-paper.sh: ../shared/assets is missing; using the primitive KUKA and Baxter" >&2
  primitive=1
fi
if [ "$primitive" = 1 ]; then
  kuka=benchmarks/kuka/kuka_primitive.yaml
  baxter=benchmarks/baxter/baxter_primitive.yaml
else
  kuka=benchmarks/kuka/kuka.yaml
  baxter=benchmarks/baxter/baxter.yaml
fi

experiments=(
  "double_l benchmarks/double_l/double_l.yaml"
  "snake benchmarks/snake/snake.yaml"
  "kuka $kuka"
  "baxter $baxter"
)

wanted() {
  [ ${#only[@]} -eq 0 ] && return 0
  local o
  for o in "${only[@]}"; do [ "$o" = "$1" ] && return 0; done
  return 1
}

cd "$root"
status=0
for entry in "${experiments[@]}"; do
  read -r name file <<<"$entry"
  wanted "$name" || continue
  out="benchmarks/results/$name"
  mkdir -p "$out"
  echo "== $name: $file ($runs runs x ${time_limit} s per planner)" >&2
  if ! "$qmp" bench "$file" --planners "$planners" --runs "$runs" --time-limit "$time_limit" \
      --log "$out/$name.log" --json "$out/$name.json" --db "$out/$name.db" \
      --plot "$out/$name.svg"; then
    echo "run-paper.sh: $name failed" >&2
    status=1
  fi
done
exit $status
