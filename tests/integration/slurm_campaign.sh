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
  for f in "$work"/slurmctld.log "$work"/slurmd.log "$work"/slurmctld.out "$work"/slurmd.out "$work"/out.shards/logs/*.log; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 30 "$f"; }
  done
  exit 1
}
trap 'stop; rm -rf "$work"' EXIT

# Two free ports below the kernel's ephemeral range (32768 and up), so neither another checkout's
# Slurm nor a socket another test opened at the same time holds them. A port can still be taken
# between this check and slurmctld's bind: then the daemon exits and the next attempt picks again.
pick_ports() {
  /usr/bin/python3 - <<'PY'
import random, socket, sys
for _ in range(200):
    port = random.randrange(10000, 32000, 2)
    try:
        for p in (port, port + 1):
            with socket.socket() as s:
                s.bind(("0.0.0.0", p))
    except OSError:
        continue
    print(port)
    sys.exit(0)
sys.exit("no two free ports between 10000 and 32000")
PY
}
write_config() { # CTL_PORT
  cat > "$SLURM_CONF" <<CONF
ClusterName=graspsimtest$$
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$1
SlurmdPort=$(($1 + 1))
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
MessageTimeout=5
NodeName=graspsimnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=graspsimnode Default=YES MaxTime=INFINITE State=UP
CONF
}
node_state() { timeout 10 sinfo -h -n graspsimnode -o %T 2> /dev/null || true; }
# Starts both daemons on fresh ports; 0 once the node is idle, 1 if a daemon died or 60 s passed
# (sinfo is bounded by `timeout`, so a controller that never answers cannot stretch the wait).
start_cluster() {
  local port; port=$(pick_ports) || fail "could not find free ports"
  # (Called in a condition, where set -e does not apply: each step checks itself.)
  write_config "$port" || fail "could not write $SLURM_CONF"
  rm -rf "$work/state" "$work/spool"; mkdir -p "$work/state" "$work/spool" || fail "could not make the spool directories"
  slurmctld -D -c -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 & pids+=($!); local ctl=$!
  slurmd -D -N graspsimnode -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 & pids+=($!); local d=$!
  local deadline=$((SECONDS + 60))
  while [ $SECONDS -lt $deadline ]; do
    kill -0 "$ctl" 2> /dev/null && kill -0 "$d" 2> /dev/null || break
    [ "$(node_state)" = idle ] && return 0
    sleep 1
  done
  echo "slurm_campaign: the cluster on ports $port/$((port + 1)) did not come up idle; stopping it" >&2
  stop; pids=()
  return 1
}
host=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
up=0
for attempt in 1 2 3; do
  start_cluster && { up=1; break; }
done
[ $up -eq 1 ] || fail "the node did not come up idle in 3 attempts of 60 s (the last attempt's logs follow)"

cat > "$work/c.json" <<JSON
{"name": "slurm-test", "objects": ["block", "ball"], "supports": [0], "cases": [1, 2], "engine": "$engine",
 "reports": false}
JSON
nice "$bin" run "$work/c.json" --out "$work/whole" --jobs 1 --quiet > /dev/null || true
ids=$("$repo/scripts/slurm_campaign.sh" "$work/c.json" --out "$work/out" --shards 3 --jobs 1 --bin "$bin" 2> /dev/null) ||
  fail "scripts/slurm_campaign.sh did not submit"
merge=$(sed -n 's/^merge //p' <<<"$ids")
state=""
deadline=$((SECONDS + 600))
while [ $SECONDS -lt $deadline ]; do
  state=$({ timeout 10 scontrol show job "$merge" -o 2> /dev/null || true; } | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
  case $state in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
  sleep 1
done
[ "$state" = COMPLETED ] || fail "the merge job $merge ended as '${state:-unknown}' (or not within 600 s)"
"$here/same_campaign.sh" "$work/whole" "$work/out" || fail "the Slurm-sharded campaign differs from the unsharded run"
echo "slurm_campaign: job array of 3 shards + merge job on a one-node Slurm == the unsharded run ($engine)"
