#!/usr/bin/env bash
# How far `qmp plan` and `qmp bench` (1 run) overshoot their time limit: runs
# a matrix of problems x planners x limits x seeds, measures each command's
# wall time (from before its fork to its exit) and writes the overshoot (wall
# time minus limit) per command and its percentiles (50/90/99, max) under
# benchmarks/results/overshoot/. Both commands count their limit from the
# process start, so loading the problem is inside it; the wall time of
# `qmp levels` on each problem (process start, loading, exit) is reported
# beside it as `load s`. A command that refuses its input exits 2 and is
# measured as the others. A benchmark, not a test.
#
#   scripts/bench-overshoot.sh [BUILD_DIR] [OUT_DIR]
# Environment: PLANNERS (default "qmp prm rrtconnect"), LIMITS ("0.2 0.5 1"),
# SEEDS ("1"), REPEATS (1: how often the whole matrix runs; the summary also
# gives each command's least overshoot over its repeats, which filters out
# the stalls of a loaded machine, and `cpu s`, the command's user + system
# time, tells a stalled command from a busy one).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/benchmarks/results/overshoot}
qmp=$build/qmp
planners=${PLANNERS:-qmp prm rrtconnect}
limits=${LIMITS:-0.2 0.5 1}
seeds=${SEEDS:-1}
repeats=${REPEATS:-1}
[[ -x $qmp ]] || { echo "bench-overshoot: no qmp at $qmp (build it first)" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Variants of the default example. The loader refuses a level whose longest
# motion needs more than 1e6 checks, so bounds of +-1e5 m and a resolution of
# 1e-5 m are refused as they are (exit 2, measured too); the accepted
# variants come as close as it lets them: bounds of +-1e5 m at a motion
# resolution of 0.4 m, and a resolution of 3.2e-5 m in the default bounds
# (one motion of up to about 900,000 checks in both).
example=$root/examples/double_l.yaml
variant() {  # NAME SED-EXPRESSION...
  local name=$1
  shift
  sed -e "s|urdf: double_l.urdf|urdf: $root/examples/double_l.urdf|" "$@" "$example" \
    >"$work/$name.yaml"
}
huge='s|bounds: {min: \[-8, -8, -4\], max: \[8, 8, 4\]}|bounds: {min: [-1e5, -1e5, -1e5], max: [1e5, 1e5, 1e5]}|'
variant double_l_huge_bounds -e "$huge" -e 's|  seed: 1|  seed: 1\n  motion_resolution: 0.4|'
variant double_l_tiny_resolution -e 's|  seed: 1|  seed: 1\n  motion_resolution: 3.2e-5|'
variant double_l_refused_bounds -e "$huge"
variant double_l_refused_resolution -e 's|  seed: 1|  seed: 1\n  motion_resolution: 1e-5|'
for v in huge_bounds tiny_resolution refused_bounds refused_resolution; do
  grep -Eq '1e5|e-5' "$work/double_l_$v.yaml" ||
    { echo "bench-overshoot: could not make the variant $v of $example" >&2; exit 1; }
done
problems=("$example" "$work/double_l_huge_bounds.yaml" "$work/double_l_tiny_resolution.yaml"
  "$work/double_l_refused_bounds.yaml" "$work/double_l_refused_resolution.yaml"
  "$root/benchmarks/kuka/kuka.yaml")

# Wall times from bash's clock (no fork), CPU times from /usr/bin/time.
table=$out/runs.tsv
echo -e "command\tproblem\tplanner\tlimit_s\tseed\trepeat\texit\twall_s\tovershoot_s\tcpu_s\tload1\tload_s" \
  >"$table"
declare -A loadTime
for problem in "${problems[@]}"; do
  t0=$EPOCHREALTIME
  "$qmp" levels "$problem" >/dev/null 2>&1 || true
  t1=$EPOCHREALTIME
  loadTime[$problem]=$(awk "BEGIN{print $t1 - $t0}")
done
for repeat in $(seq 1 "$repeats"); do
for problem in "${problems[@]}"; do
  name=$(basename "$problem" .yaml)
  for planner in $planners; do
    for limit in $limits; do
      for seed in $seeds; do
      for command in plan bench; do
        if [[ $command == plan ]]; then
          args=(plan "$problem" --planner "$planner" --time-limit "$limit" --seed "$seed"
            --quiet --output "$work/path.json")
        else
          args=(bench "$problem" --planners "$planner" --runs 1 --time-limit "$limit"
            --seed "$seed" --quiet --log "$work/bench.log" --json "$work/bench.json" --db "" --plot "")
        fi
        read -r load1 _ </proc/loadavg
        rc=0
        t0=$EPOCHREALTIME
        /usr/bin/time -f '%U %S' -o "$work/cpu" "$qmp" "${args[@]}" >"$work/stdout" 2>"$work/stderr" ||
          rc=$?
        t1=$EPOCHREALTIME
        # (the last line: a failed command's first says how it exited)
        read -r user system < <(tail -n 1 "$work/cpu") || { user=0; system=0; }
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%.4f\t%.4f\t%.2f\t%s\t%.4f\n' "$command" "$name" \
          "$planner" "$limit" "$seed" "$repeat" "$rc" "$(awk "BEGIN{print $t1 - $t0}")" \
          "$(awk "BEGIN{print $t1 - $t0 - $limit}")" "$(awk "BEGIN{print $user + $system}")" \
          "$load1" "${loadTime[$problem]}" >>"$table"
      done
      done
    done
  done
done
done

# Percentiles of the overshoot, all commands and per command and problem.
/usr/bin/python3 - "$table" "$out/summary.md" <<'PY'
import csv, sys
from collections import defaultdict
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
def pct(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]
def least(rs):
    """Each command's row with the least overshoot over its repeats."""
    best = {}
    for r in rs:
        key = (r["command"], r["problem"], r["planner"], r["limit_s"], r["seed"])
        if key not in best or float(r["overshoot_s"]) < float(best[key]["overshoot_s"]):
            best[key] = r
    return list(best.values())
def line(label, rs):
    o = [float(r["overshoot_s"]) for r in rs]
    m = [float(r["overshoot_s"]) for r in least(rs)]
    load = max(float(r["load_s"]) for r in rs)
    bad = sum(r["exit"] == "2" for r in rs)
    cpu = max(float(r["cpu_s"]) for r in rs)
    return (f"| {label} | {len(o)} | {pct(o, .5):.3f} | {pct(o, .9):.3f} | {pct(o, .99):.3f} | "
            f"{max(o):.3f} | {pct(m, .5):.3f} | {pct(m, .99):.3f} | {max(m):.3f} | {load:.3f} | "
            f"{bad} |")
loads = sorted(float(r["load1"]) for r in rows)
out = [f"load average (1 min) at the commands' starts: min {loads[0]:.1f}, median "
       f"{pct(loads, .5):.1f}, max {loads[-1]:.1f}", "",
       "| commands | n | p50 s | p90 s | p99 s | max s | least p50 s | least p99 s | least max s "
       "| load s (max) | exit 2 |",
       "|---|---|---|---|---|---|---|---|---|---|---|", line("all", rows)]
for command in ("plan", "bench"):
    out.append(line(command, [r for r in rows if r["command"] == command]))
for problem in dict.fromkeys(r["problem"] for r in rows):
    for command in ("plan", "bench"):
        out.append(line(f"{command} {problem}",
                        [r for r in rows if r["problem"] == problem and r["command"] == command]))
worst = max(rows, key=lambda r: float(r["overshoot_s"]))
out.append("")
out.append(f"worst: {worst['command']} {worst['problem']} {worst['planner']} limit "
           f"{worst['limit_s']} s seed {worst['seed']}: {float(worst['wall_s']):.3f} s wall, "
           f"{float(worst['cpu_s']):.2f} s CPU (exit {worst['exit']})")
for label, rs in (("all samples", rows), ("least of the repeats", least(rows))):
    over = sorted((r for r in rs if float(r["overshoot_s"]) > 0.05),
                  key=lambda r: -float(r["overshoot_s"]))
    out.append(f"over 50 ms, {label}: {len(over)} of {len(rs)}")
    for r in over[:40]:
        out.append(f"  {r['command']} {r['problem']} {r['planner']} {r['limit_s']} s seed "
                   f"{r['seed']}: +{float(r['overshoot_s']):.3f} s, {float(r['cpu_s']):.2f} s CPU, "
                   f"load {r['load1']} (exit {r['exit']})")
open(sys.argv[2], "w").write("\n".join(out) + "\n")
print("\n".join(out))
PY
