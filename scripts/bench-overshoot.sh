#!/usr/bin/env bash
# How far `qmp plan` and `qmp bench` (1 run) overshoot their time limit: runs
# a matrix of problems x planners x limits, measures each command's wall time
# and writes the overshoot (wall time minus limit) per command and its
# percentiles (50/90/99, max) under benchmarks/results/overshoot/. The wall
# time includes process start and loading the problem, which the limit does
# not cover; the load time of each problem (`qmp levels`) is measured too and
# reported beside it. A command that rejects its input (exit 2) counts as
# within the limit. A benchmark, not a test.
#
#   scripts/bench-overshoot.sh [BUILD_DIR] [OUT_DIR]
# Environment: PLANNERS (default "qmp prm rrtconnect"), LIMITS ("0.2 0.5 1").
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/benchmarks/results/overshoot}
qmp=$build/qmp
planners=${PLANNERS:-qmp prm rrtconnect}
limits=${LIMITS:-0.2 0.5 1}
[[ -x $qmp ]] || { echo "bench-overshoot: no qmp at $qmp (build it first)" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Variants of the default example: huge bounds, and a tiny motion resolution.
example=$root/examples/double_l.yaml
sed -e "s|urdf: double_l.urdf|urdf: $root/examples/double_l.urdf|" \
  -e 's|bounds: {min: \[-8, -8, -4\], max: \[8, 8, 4\]}|bounds: {min: [-1e5, -1e5, -1e5], max: [1e5, 1e5, 1e5]}|' \
  "$example" >"$work/double_l_huge_bounds.yaml"
sed -e "s|urdf: double_l.urdf|urdf: $root/examples/double_l.urdf|" \
  -e 's|  seed: 1|  seed: 1\n  motion_resolution: 1e-5|' \
  "$example" >"$work/double_l_tiny_resolution.yaml"
grep -q 1e5 "$work/double_l_huge_bounds.yaml" && grep -q 1e-5 "$work/double_l_tiny_resolution.yaml" ||
  { echo "bench-overshoot: could not make the variants of $example" >&2; exit 1; }
problems=("$example" "$work/double_l_huge_bounds.yaml" "$work/double_l_tiny_resolution.yaml"
  "$root/benchmarks/kuka/kuka.yaml")

now() { date +%s.%N; }
table=$out/runs.tsv
echo -e "command\tproblem\tplanner\tlimit_s\texit\twall_s\tovershoot_s\tload_s" >"$table"
for problem in "${problems[@]}"; do
  name=$(basename "$problem" .yaml)
  t0=$(now)
  "$qmp" levels "$problem" >/dev/null 2>&1 || true
  load=$(awk "BEGIN{print $(now) - $t0}")
  for planner in $planners; do
    for limit in $limits; do
      for command in plan bench; do
        if [[ $command == plan ]]; then
          args=(plan "$problem" --planner "$planner" --time-limit "$limit" --seed 1 --quiet
            --output "$work/path.json")
        else
          args=(bench "$problem" --planners "$planner" --runs 1 --time-limit "$limit" --seed 1
            --quiet --log "$work/bench.log" --json "$work/bench.json" --db "" --plot "")
        fi
        t0=$(now)
        rc=0
        "$qmp" "${args[@]}" >"$work/stdout" 2>"$work/stderr" || rc=$?
        wall=$(awk "BEGIN{print $(now) - $t0}")
        over=$(awk "BEGIN{print $wall - $limit}")
        [[ $rc == 2 ]] && over=0
        printf '%s\t%s\t%s\t%s\t%s\t%.4f\t%.4f\t%.4f\n' "$command" "$name" "$planner" "$limit" \
          "$rc" "$wall" "$over" "$load" >>"$table"
      done
    done
  done
done

# Percentiles of the overshoot, all commands and per command and problem.
/usr/bin/python3 - "$table" "$out/summary.md" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
def pct(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]
def line(label, rs):
    o = [float(r["overshoot_s"]) for r in rs]
    load = max(float(r["load_s"]) for r in rs)
    bad = sum(r["exit"] == "2" for r in rs)
    return (f"| {label} | {len(o)} | {pct(o, .5):.3f} | {pct(o, .9):.3f} | {pct(o, .99):.3f} | "
            f"{max(o):.3f} | {load:.3f} | {bad} |")
out = ["| commands | n | p50 s | p90 s | p99 s | max s | load s (max) | exit 2 |",
       "|---|---|---|---|---|---|---|---|", line("all", rows)]
for command in ("plan", "bench"):
    out.append(line(command, [r for r in rows if r["command"] == command]))
for problem in dict.fromkeys(r["problem"] for r in rows):
    for command in ("plan", "bench"):
        out.append(line(f"{command} {problem}",
                        [r for r in rows if r["problem"] == problem and r["command"] == command]))
worst = max(rows, key=lambda r: float(r["overshoot_s"]))
out.append("")
out.append(f"worst: {worst['command']} {worst['problem']} {worst['planner']} limit "
           f"{worst['limit_s']} s: {float(worst['wall_s']):.3f} s wall (exit {worst['exit']})")
open(sys.argv[2], "w").write("\n".join(out) + "\n")
print("\n".join(out))
PY
