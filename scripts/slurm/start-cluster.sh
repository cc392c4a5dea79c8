#!/usr/bin/env bash
# Starts a one-node Slurm cluster on this machine for tests: munged,
# slurmctld and slurmd (2 CPUs), all under one new folder, without cgroups.
#
# Usage: scripts/slurm/start-cluster.sh DIR
#   Writes DIR/slurm.conf, DIR/env.sh (source it: SLURM_CONF and PATH for
#   sbatch, squeue, ...) and the daemons' pid files and logs under DIR.
#   Stop them with scripts/slurm/stop-cluster.sh DIR.
# Ports: QMP_SLURM_PORT (default 16817) for slurmctld, +1 for slurmd.
# Needs root (slurmd runs the jobs as the submitting user) and Debian's
# slurm-wlm and munge (scripts/setup.sh installs them).
set -euo pipefail

dir=${1:?usage: start-cluster.sh DIR}
port=${QMP_SLURM_PORT:-16817}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

fail() {
  echo "start-cluster.sh: $*" >&2
  exit 1
}

for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" > /dev/null || fail "$tool not found: install slurm-wlm and munge (scripts/setup.sh)"
done
[ "$(id -u)" = 0 ] || fail "slurmd must run as root to start jobs (run as root)"

node=$(hostname -s)
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
chmod 700 "$dir/munge"

# munge: a fresh key, its own socket.
rm -f "$dir/munge/munge.key"
mungekey --create --keyfile="$dir/munge/munge.key" 2> "$dir/log/mungekey.log" ||
  fail "mungekey failed: $(tail -1 "$dir/log/mungekey.log")"
chmod 400 "$dir/munge/munge.key"
munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/munged.seed" ||
  fail "munged did not start: $(tail -3 "$dir/log/munged.log" 2> /dev/null)"

cat > "$dir/slurm.conf" <<CONF
ClusterName=qmptest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups: plain process tracking, no task binding or containment.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobContainerType=job_container/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=qmp Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

cat > "$dir/env.sh" <<ENV
export SLURM_CONF=$dir/slurm.conf
ENV
export SLURM_CONF=$dir/slurm.conf

slurmctld -c -f "$dir/slurm.conf" ||
  fail "slurmctld did not start: $(tail -3 "$dir/log/slurmctld.log" 2> /dev/null)"
slurmd -f "$dir/slurm.conf" -N "$node" ||
  fail "slurmd did not start: $(tail -3 "$dir/log/slurmd.log" 2> /dev/null)"

# Wait (at most 60 s) for the node to take jobs.
for _ in $(seq 60); do
  state=$(sinfo -h -n "$node" -o %T 2> /dev/null || true)
  case "$state" in
    idle* | mixed* | allocated*) echo "start-cluster.sh: node $node is $state" >&2; exit 0 ;;
  esac
  sleep 1
done
fail "node $node did not become idle within 60 s (state '${state:-none}'): \
$(tail -3 "$dir/log/slurmd.log" 2> /dev/null) $(tail -3 "$dir/log/slurmctld.log" 2> /dev/null)"
