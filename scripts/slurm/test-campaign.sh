#!/usr/bin/env bash
# Runs a campaign (2 problems x 2 planners x 4 runs) as a Slurm job array on
# a one-node cluster started here, waits for it and its merge job, runs the
# same campaign with `qmp campaign --local`, and checks that the two Planner
# Arena databases and JSON summaries hold the same runs, seeds and solved
# flags (and path lengths: every run stops at its first solution). Fails,
# saying why, when Slurm cannot start; stops its daemons on every exit.
#
# Usage: scripts/slurm/test-campaign.sh [QMP]   (default: build/qmp)
# Needs root, slurm-wlm, munge and ompl-demos (scripts/setup.sh).
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
qmp=${1:-$root/build/qmp}
timeout_s=${QMP_SLURM_TIMEOUT:-240}
work=$(mktemp -d /tmp/qmp-slurm-test.XXXXXX)

fail() {
  echo "test-campaign.sh: FAIL: $*" >&2
  exit 1
}

cleanup() {
  local status=$?
  "$root/scripts/slurm/stop-cluster.sh" "$work/cluster" || true
  if [ "$status" != 0 ]; then
    for f in "$work"/slurm/logs/*.out "$work"/cluster/log/slurmctld.log "$work"/cluster/log/slurmd.log; do
      [ -f "$f" ] && { echo "--- $f (last lines)" >&2; tail -5 "$f" >&2; }
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT

[ -x "$qmp" ] || fail "no qmp executable at $qmp (build the target qmp_cli)"
command -v ompl_benchmark_statistics > /dev/null || fail "ompl_benchmark_statistics not found (ompl-demos)"
python=/usr/bin/python3
[ -x "$python" ] || python=python3

"$root/scripts/slurm/start-cluster.sh" "$work/cluster" || fail "the Slurm cluster did not start (see above)"
# shellcheck disable=SC1091
source "$work/cluster/env.sh"

cat > "$work/campaign.yaml" << 'YAML'
name: slurm-test
problems: [builtin:hypercube-4, builtin:planar-arm]
planners: [qmp, rrtconnect]
runs: 4
time_limit: 30
seed: 21
YAML

"$qmp" campaign "$work/campaign.yaml" --slurm --jobs 4 --out "$work/slurm" --quiet ||
  fail "qmp campaign --slurm failed"
read -r array merge < <("$work/slurm/submit.sh") || fail "submit.sh failed"
[ -n "${merge:-}" ] || fail "submit.sh printed no job ids"
echo "test-campaign.sh: array job $array, merge job $merge" >&2

state=""
for _ in $(seq "$timeout_s"); do
  info=$(scontrol -o show job "$merge" 2> /dev/null || true)
  state=$(sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' <<< "$info")
  case "$state" in
    COMPLETED) break ;;
    FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED)
      fail "the merge job ended $state" ;;
  esac
  grep -q "Reason=DependencyNeverSatisfied" <<< "$info" && fail "a shard of the array job failed"
  sleep 1
done
[ "$state" = COMPLETED ] || fail "the jobs did not finish within ${timeout_s} s (merge job: ${state:-unknown})"

"$qmp" campaign "$work/campaign.yaml" --local --jobs 2 --out "$work/local" --quiet > /dev/null ||
  fail "qmp campaign --local failed"

"$python" - "$work/slurm" "$work/local" << 'PY' || fail "the Slurm and the local campaign differ"
import json, sqlite3, sys

def runs_of_db(folder):
    c = sqlite3.connect(folder + "/campaign.db")
    rows = c.execute(
        "SELECT e.name, p.name, r.run_index, r.seed, r.solved FROM runs r"
        " JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id"
        " ORDER BY e.name, p.name, r.run_index").fetchall()
    return rows

def runs_of_json(folder):
    doc = json.load(open(folder + "/campaign.json"))
    return [(p["problem"], s["name"], s["run_indices"], s["seeds"], s["solved_flags"], s["lengths"])
            for p in doc["problems"] for s in p["planners"]]

slurm, local = sys.argv[1], sys.argv[2]
a, b = runs_of_db(slurm), runs_of_db(local)
assert len(a) == 16, "the Slurm database has %d runs, not 16" % len(a)
assert a == b, "databases differ:\n%s\n%s" % (a, b)
assert len({r[3] for r in a}) == 16, "two runs share a seed"
ja, jb = runs_of_json(slurm), runs_of_json(local)
assert ja == jb, "JSON summaries differ:\n%s\n%s" % (ja, jb)
assert sum(sum(flags) for (_, _, _, _, flags, _) in ja) >= 12, "fewer than 12 runs solved: %s" % ja
print("test-campaign.sh: 16 runs, the same seeds, solved flags and lengths in both")
PY
echo "test-campaign.sh: PASS" >&2
