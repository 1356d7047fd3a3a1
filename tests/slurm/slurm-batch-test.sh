#!/usr/bin/env bash
# Starts a single-node Slurm (munged, slurmctld, slurmd on this machine, with a configuration of
# its own in a temporary folder), runs scripts/slurm-batch.sh on 4 shards of a small batch and
# checks the merged database against an unsharded run. Needs root and slurm-wlm; where Slurm
# cannot be started it skips (exit 77), saying why.
#   slurm-batch-test.sh EVOGRASP_CLI SOURCE_DIR
set -uo pipefail
cli=$1
src=$2
skip() { echo "SKIP: $*"; exit 77; }
[[ $(id -u) == 0 ]] || skip "a single-node Slurm needs root (slurmd runs the jobs as their user)"
for p in munged slurmctld slurmd sbatch squeue; do
  command -v $p >/dev/null || skip "$p not found (Debian slurm-wlm, which install-deps.sh installs)"
done
work=$(mktemp -d /tmp/evograsp-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$work"/{state,spool,munge,run,out,objects}
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=evograsp-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$((20000 + RANDOM % 10000))
SlurmdPort=$((30000 + RANDOM % 10000))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
key=$work/munge/munge.key
dd if=/dev/urandom of="$key" bs=1024 count=1 2>/dev/null
chmod 400 "$key"
munged --foreground --force --socket="$work/munge/munge.socket" --key-file="$key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munge.seed" >"$work/munged.out" 2>&1 &
pids+=($!)
sleep 1
kill -0 "${pids[0]}" 2>/dev/null || skip "munged did not start: $(tail -3 "$work/munged.out")"
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.log" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o %t 2>/dev/null | grep -q idle ||
  skip "Slurm did not come up: $(tail -3 "$work/slurmctld.log" "$work/slurmd.log" | tr '\n' ' ')"

for s in 40 50 60; do
  printf 'OFF\n8 6 0\n' >"$work/objects/box$s.off"
  for z in -1 1; do for y in -1 1; do for x in -1 1; do
    echo "$((x * s / 2)) $((y * 15)) $((z * 15))" >>"$work/objects/box$s.off"
  done; done; done
  printf '4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n' >>"$work/objects/box$s.off"
done
args=(--hand barrett --objects "$work/objects" --seeds 1-2 --generations 3 --population 10)
EVOGRASP_CLI=$cli "$src/scripts/slurm-batch.sh" 4 "$work/out" "${args[@]}" || { echo "FAIL: submit"; exit 1; }
for _ in $(seq 600); do
  [[ -z $(squeue -h 2>/dev/null) ]] && break
  sleep 1
done
[[ -f $work/out/all.sqlite ]] || { echo "FAIL: no merged database"; tail -5 "$work"/out/*.log; exit 1; }
"$cli" batch "${args[@]}" --db "$work/whole.sqlite" >/dev/null 2>&1 || { echo "FAIL: unsharded"; exit 1; }
grasps() { "$cli" db export --format jsonl --db "$1" | python3 -c \
  "import json,sys; print(sorted((g['job'], g['rank'], repr(g['epsilon'])) for g in map(json.loads, sys.stdin)))"; }
a=$(grasps "$work/out/all.sqlite")
b=$(grasps "$work/whole.sqlite")
[[ $a == "$b" && $a != "[]" ]] || { echo "FAIL: the merged shards differ from the unsharded batch"; exit 1; }
echo "PASS: 4 Slurm shards merged give the unsharded batch's grasps"
