#!/usr/bin/env bash
# slurm_campaign.sh BIN ENGINE WORK_ROOT: scripts/slurm_campaign.sh on a one-node Slurm cluster that
# this test starts itself (slurmctld and slurmd on 127.0.0.1, auth/none, a temporary config and
# spool under WORK_ROOT) and always stops: a small campaign as a job array of 3 shards plus the
# merge job must give the unsharded run's directory (same_campaign.sh).
# Exit 77 (ctest SKIP_RETURN_CODE) when it cannot run here: not root, or Slurm not installed
# (scripts/setup.sh installs slurm-wlm; CI runs as root).
set -euo pipefail
bin=$(realpath "$1"); engine=$2; root=$3
here=$(cd "$(dirname "$0")" && pwd); repo=$(cd "$here/../.." && pwd)
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "starting slurmctld and slurmd needs root (this is uid $(id -u))"
for d in slurmctld slurmd sbatch scontrol sinfo; do command -v $d > /dev/null || skip "$d not found (apt-get install slurm-wlm)"; done
plugins=/usr/lib/x86_64-linux-gnu/slurm-wlm
[ -f $plugins/auth_none.so ] || skip "this Slurm build has no auth/none plugin"

mkdir -p "$root"; work=$(mktemp -d "$root/slurm.XXXXXX")
pids=()
stop() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
}
fail() {
  echo "slurm_campaign: $*"
  for f in "$work"/slurmctld.log "$work"/slurmd.log "$work"/out.shards/logs/*.log; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 30 "$f"; }
  done
  exit 1
}
trap 'stop; rm -rf "$work"' EXIT

# Ports from the pid, so two checkouts testing at once do not meet.
ctl_port=$((20000 + $$ % 20000)); d_port=$((ctl_port + 1))
host=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=graspsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
NodeName=graspsimnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=graspsimnode Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$work/state" "$work/spool"
slurmctld -D -c -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D -N graspsimnode -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 1 60); do
  [ "$(sinfo -h -n graspsimnode -o %T 2> /dev/null)" = idle ] && break
  sleep 1
done
[ "$(sinfo -h -n graspsimnode -o %T 2> /dev/null)" = idle ] || fail "the node did not come up idle within 60 s ($(sinfo 2>&1 | tail -1))"

cat > "$work/c.json" <<JSON
{"name": "slurm-test", "objects": ["block", "ball"], "supports": [0], "cases": [1, 2], "engine": "$engine",
 "reports": false}
JSON
nice "$bin" run "$work/c.json" --out "$work/whole" --jobs 1 --quiet > /dev/null || true
ids=$("$repo/scripts/slurm_campaign.sh" "$work/c.json" --out "$work/out" --shards 3 --jobs 1 --bin "$bin" 2> /dev/null) ||
  fail "scripts/slurm_campaign.sh did not submit"
merge=$(sed -n 's/^merge //p' <<<"$ids")
state=""
for _ in $(seq 1 600); do
  state=$(scontrol show job "$merge" -o 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $state in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  sleep 1
done
[ "$state" = COMPLETED ] || fail "the merge job $merge ended as '${state:-unknown}' (or not within 600 s)"
"$here/same_campaign.sh" "$work/whole" "$work/out" || fail "the Slurm-sharded campaign differs from the unsharded run"
echo "slurm_campaign: job array of 3 shards + merge job on a one-node Slurm == the unsharded run ($engine)"
