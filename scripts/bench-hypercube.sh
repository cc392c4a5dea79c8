#!/usr/bin/env bash
# Paired timings of two qmp binaries on builtin:hypercube-N (and, with PAPER=1,
# on the paper's problems): for each repetition and each N, both binaries run
# the same seeded `qmp bench` one after the other, in alternating order, and
# write its JSON under OUT_DIR. With SCHED=rt every command runs under
# `chrt -f 1` (real-time FIFO: other processes on the machine cannot preempt
# it, so the times are the planner's own, not the load's). With INSTR=1 the
# instructions of QMP::solve per run are counted with callgrind instead (they
# do not depend on the load). The commands and the load before each are
# logged in OUT_DIR/commands.tsv. A benchmark, not a test.
#
#   scripts/bench-hypercube.sh BEFORE AFTER OUT_DIR
# Environment: DIMS ("10 20 30 50 100 150 200"), REPS (4), RUNS (5),
# SCHED ("" or rt), TWO_LEVELS (1: AFTER also runs builtin:hypercube-N-step-(N-2)),
# PAPER (0), PAPER_REPS (2), PAPER_RUNS (10), INSTR (0).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
[[ $# -eq 3 ]] || { echo "usage: bench-hypercube.sh BEFORE AFTER OUT_DIR" >&2; exit 2; }
before=$1
after=$2
out=$3
for bin in "$before" "$after"; do
  [[ -x $bin ]] || { echo "bench-hypercube: $bin is not an executable" >&2; exit 2; }
done
dims=${DIMS-10 20 30 50 100 150 200}
reps=${REPS:-4}
runs=${RUNS:-5}
two=${TWO_LEVELS:-1}
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=()
[[ ${SCHED:-} == rt ]] && prefix=(chrt -f 1)
log=$out/commands.tsv
[[ -f $log ]] || echo -e "date\tload1\tcommand" >"$log"

# bench TAG BINARY PROBLEM RUNS LIMIT [extra args]: one `qmp bench` into OUT/TAG.json.
bench() {
  local tag=$1 bin=$2 problem=$3 n=$4 limit=$5
  shift 5
  local args=(bench "$problem" --planners qmp --runs "$n" --time-limit "$limit" --seed 1 --quiet
    --json "$out/$tag.json" --log "$work/bench.log" --db "" --plot "" "$@")
  echo -e "$(date -u +%FT%TZ)\t$(cut -d' ' -f1 /proc/loadavg)\t${prefix[*]} $bin ${args[*]}" >>"$log"
  "${prefix[@]}" "$bin" "${args[@]}" >/dev/null 2>"$work/stderr" ||
    { echo "bench-hypercube: $tag failed:" >&2; cat "$work/stderr" >&2; exit 1; }
}

# instr TAG BINARY PROBLEM: instructions of QMP::solve per run (5 runs, seed 1).
instr() {
  local tag=$1 bin=$2 problem=$3
  valgrind --tool=callgrind --toggle-collect='qmp::planners::QMP::solve(*' \
    --callgrind-out-file="$work/cg.out" "$bin" bench "$problem" --planners qmp --runs 5 \
    --time-limit 1000 --seed 1 --quiet --json "$out/$tag.json" --log "$work/bench.log" --db "" \
    --plot "" >/dev/null 2>&1
  local total
  total=$(callgrind_annotate "$work/cg.out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  echo -e "$tag\t$problem\t$((total / 5))" >>"$out/instructions.tsv"
}

if [[ ${INSTR:-0} == 1 ]]; then
  echo -e "tag\tproblem\tinstructions_per_run" >"$out/instructions.tsv"
  for n in $dims; do
    instr "before-$n" "$before" "builtin:hypercube-$n"
    instr "after-$n" "$after" "builtin:hypercube-$n"
    [[ $two == 1 ]] && instr "after-two-$n" "$after" "builtin:hypercube-$n-step-$((n - 2))"
  done
  exit 0
fi

for r in $(seq 1 "$reps"); do
  for n in $dims; do
    order=(before after)
    ((r % 2 == 0)) && order=(after before)
    for which in "${order[@]}"; do
      bin=$before
      [[ $which == after ]] && bin=$after
      bench "$which-$n-r$r" "$bin" "builtin:hypercube-$n" "$runs" 10
    done
    [[ $two == 1 ]] && bench "after-two-$n-r$r" "$after" "builtin:hypercube-$n-step-$((n - 2))" "$runs" 10
  done
done

if [[ ${PAPER:-0} == 1 ]]; then
  for r in $(seq 1 "${PAPER_REPS:-2}"); do
    for problem in examples/double_l.yaml benchmarks/snake/snake.yaml benchmarks/kuka/kuka.yaml; do
      name=$(basename "$problem" .yaml)
      order=(before after)
      ((r % 2 == 0)) && order=(after before)
      for which in "${order[@]}"; do
        bin=$before
        [[ $which == after ]] && bin=$after
        bench "paper-$name-$which-r$r" "$bin" "$root/$problem" "${PAPER_RUNS:-10}" 60
      done
    done
  done
fi
