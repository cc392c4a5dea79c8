#!/usr/bin/env bash
# Stops the daemons that start-cluster.sh started in DIR (by their pid
# files), slurmd and slurmctld first, then munged. Missing ones are skipped.
# Usage: scripts/slurm/stop-cluster.sh DIR
set -uo pipefail

dir=${1:?usage: stop-cluster.sh DIR}

stop() {
  local pidfile=$1 pid
  [ -f "$pidfile" ] || return 0
  pid=$(cat "$pidfile" 2> /dev/null)
  [ -n "$pid" ] || return 0
  kill "$pid" 2> /dev/null || return 0
  for _ in $(seq 50); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2> /dev/null || true
}

stop "$dir/slurmd.pid"
stop "$dir/slurmctld.pid"
stop "$dir/munge/munged.pid"
