#!/usr/bin/env bash
# scripts/slurm-sweep.sbatch on a real one-node Slurm that this test starts on
# localhost (munged, slurmctld and slurmd with a generated slurm.conf, all in a
# temporary folder, on free ports) and stops again: a 4-task job array and the
# dependent merge job give exactly the unsharded sweep (CSV and JSON byte for byte).
# Exits 77 (skipped) only when Slurm or munge is not installed (scripts/setup installs
# them). Usage: slurm_sweep_test.sh SIDESTEP SOURCE_DIR
set -euo pipefail
export SIDESTEP=$1
source_dir=$2
spec=$source_dir/scenarios/sweep-paper.toml
for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" >/dev/null || PATH=$PATH:/usr/sbin
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed (scripts/setup)"; exit 77; }
done

work=$(mktemp -d)
chmod 755 "$work"
stop() {
  local status=$?
  for pidfile in "$work"/slurmd.pid "$work"/slurmctld.pid "$work"/munge/munged.pid; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  if [ $status -ne 0 ]; then
    for log in "$work"/log/* "$work"/jobs/*.out; do [ -f "$log" ] && { echo "== $log"; tail -20 "$log"; }; done
  fi
  rm -rf "$work"
}
trap stop EXIT

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
user=$(id -un) host=$(hostname -s)
mkdir -p "$work/munge" "$work/spool/ctld" "$work/spool/d" "$work/log" "$work/jobs"
chmod 700 "$work/munge"
head -c 128 /dev/urandom >"$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
cat >"$work/slurm.conf" <<CONF
ClusterName=sidestep-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmUser=$user
SlurmdUser=$user
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

start=$(date +%s.%N)
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/seed" --log-file="$work/log/munged.log"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 600); do
  [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && break
  sleep 0.1
done
[ "$(sinfo -h -o %T)" = idle ] || { echo "the local Slurm did not come up within 60 s"; exit 1; }
up=$(date +%s.%N)
echo "one-node Slurm up in $(python3 -c "print(round($up - $start, 2))") s"

"$SIDESTEP" sweep "$spec" --runs 40 --seed 2 --threads 2 --csv "$work/whole.csv" --json "$work/whole.json" --quiet
cd "$work/jobs"  # the jobs' logs land here
array=$(sbatch --parsable --array=1-4 "$source_dir/scripts/slurm-sweep.sbatch" "$spec" "$work/out" --runs 40 --seed 2)
merge=$(sbatch --parsable --dependency=afterok:"$array" "$source_dir/scripts/slurm-sweep.sbatch" --merge "$work/out")
wait_for() {  # job id: until the queue is empty, then its state must be COMPLETED
  for _ in $(seq 1200); do
    [ -z "$(squeue -h 2>/dev/null)" ] && break
    sleep 0.1
  done
  [ -z "$(squeue -h)" ] || { echo "the jobs did not finish within 120 s"; squeue; exit 1; }
  state=$(scontrol show job "$1" | grep -o 'JobState=[A-Z]*')
  [ "$state" = JobState=COMPLETED ] || { echo "job $1: $state"; exit 1; }
}
wait_for "$merge"
done_at=$(date +%s.%N)
[ "$(ls "$work/out"/shard-*-of-4.csv | wc -l)" = 4 ] || { echo "expected 4 shard files"; exit 1; }
cmp "$work/whole.csv" "$work/out/runs.csv"
cmp "$work/whole.json" "$work/out/sweep.json"
echo "4 array tasks and the merge job took $(python3 -c "print(round($done_at - $up, 2))") s; merged = unsharded, byte for byte"

# A lost shard: merge refuses, and rerunning that one task with SHARDS=4 repairs it.
rm "$work/out/shard-3-of-4.csv" "$work/out/runs.csv" "$work/out/sweep.json"
if "$SIDESTEP" merge "$work/out"/shard-*.csv --csv "$work/out/runs.csv" 2>"$work/merge.err"; then
  echo "merge accepted a missing shard"; exit 1
fi
grep -q "missing" "$work/merge.err" || { cat "$work/merge.err"; exit 1; }
[ ! -e "$work/out/runs.csv" ] || { echo "a refused merge wrote its output"; exit 1; }
rerun=$(SHARDS=4 sbatch --parsable --array=3 "$source_dir/scripts/slurm-sweep.sbatch" "$spec" "$work/out" --runs 40 --seed 2)
merge=$(sbatch --parsable --dependency=afterok:"$rerun" "$source_dir/scripts/slurm-sweep.sbatch" --merge "$work/out")
wait_for "$merge"
cmp "$work/whole.csv" "$work/out/runs.csv"
cmp "$work/whole.json" "$work/out/sweep.json"
echo "task 3 rerun alone (SHARDS=4) and merged again: unsharded, byte for byte"
