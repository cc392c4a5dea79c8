#!/usr/bin/env bash
# The ablation of benchmarks/README.md: QMP on the double L-shape (and a
# few variants on the primitive KUKA windshield) with one choice changed
# at a time, each variant one
# `qmp bench` run, its table, OMPL log and JSON in
# benchmarks/results/ablation/<variant>.*; a summary goes to stdout.
#
# Usage: benchmarks/ablation.sh [--runs N] [--time-limit S] [--qmp PATH]
#                                [--only NAME]...
#   --runs N        runs per variant (default 10)
#   --time-limit S  seconds per run (default 30)
#   --qmp PATH      the qmp executable (default: build/qmp)
#   --only NAME     run only this variant (repeatable; names as printed)
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
runs=10
time_limit=30
qmp="$root/build/qmp"
only=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --time-limit) time_limit="$2"; shift 2 ;;
    --qmp) qmp="$2"; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "ablation.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$qmp" ] || { echo "ablation.sh: no qmp executable at $qmp (build it first)" >&2; exit 1; }

dl=benchmarks/double_l/double_l.yaml
kuka=benchmarks/kuka/kuka_primitive.yaml
# name | problem file | parameters. no-thickening keeps the restriction's
# first tube at the default 0.06 (6 epsilon at epsilon 0.01) while the
# roadmap's thickening radius becomes 1e-6.
variants=(
  "default|$dl|"
  "no-path-bias|$dl|path_bias=0"
  "no-thickening|$dl|epsilon=1e-6 restriction_tube=60000"
  "no-inflation|benchmarks/double_l/double_l_no_inflation.yaml|"
  "graph-metric-graph-connect|$dl|connect=graph"
  "plain-metric-straight-connect|$dl|metric=plain"
  "no-lifting|$dl|lift_path=0"
  "no-restriction-search|$dl|restriction_share=0"
  "sparse-roadmap|$dl|connect_within_component=0"
  "paper-queue|$dl|solved_level_weight=1"
  "paper|$dl|mode=paper"
  "auto-levels|benchmarks/double_l/double_l_auto.yaml|"
  "kuka-default|$kuka|"
  "kuka-no-widening|$kuka|restriction_widen=0"
  "kuka-no-restriction-search|$kuka|restriction_share=0"
  "kuka-paper-queue|$kuka|solved_level_weight=1"
  "kuka-paper|$kuka|mode=paper"
)

cd "$root"
out=benchmarks/results/ablation
mkdir -p "$out"
printf '%-32s %7s %16s\n' variant solved "median time [s]"
wanted() {
  [ ${#only[@]} -eq 0 ] && return 0
  local o
  for o in "${only[@]}"; do [ "$o" = "$1" ] && return 0; done
  return 1
}

for v in "${variants[@]}"; do
  IFS='|' read -r name file params <<<"$v"
  wanted "$name" || continue
  args=()
  for p in $params; do args+=(--param "$p"); done
  "$qmp" bench "$file" --planners qmp --runs "$runs" --time-limit "$time_limit" --seed 1 \
    --log "$out/$name.log" --json "$out/$name.json" --db '' --plot '' --quiet \
    ${args[@]+"${args[@]}"} >"$out/$name.txt"
  # The table's qmp row: planner runs solved median-time median-length.
  read -r _ r s t _ < <(grep '^qmp ' "$out/$name.txt")
  printf '%-32s %7s %16s\n' "$name" "$s/$r" "$t"
done
