#!/usr/bin/env bash
#SBATCH --job-name=sidestep-sweep
#SBATCH --cpus-per-task=1
# A sweep as a Slurm job array (docs/cluster.md): array task K of N flies
# `sidestep sweep SPEC --shard K/N` into OUT/shard-K-of-N.csv, and a job that depends
# on the array merges the shards into OUT/runs.csv and OUT/sweep.json (equal to the
# unsharded sweep's --csv and --json). Submit from the checkout, N = 16 say:
#
#   jid=$(sbatch --parsable --array=1-16 scripts/slurm-sweep.sbatch SPEC OUT [SWEEP OPTIONS]) &&
#     sbatch --dependency=afterok:$jid scripts/slurm-sweep.sbatch --merge OUT
#
# SIDESTEP names the executable (default: build/bin/sidestep of the submit directory);
# each task steps on --cpus-per-task threads. Use a fresh OUT for every sweep. To rerun
# failed tasks 3 and 7 of 16: SHARDS=16 sbatch --array=3,7 scripts/slurm-sweep.sbatch ...
set -euo pipefail
sidestep=${SIDESTEP:-${SLURM_SUBMIT_DIR:-.}/build/bin/sidestep}
if [ "${1:-}" = "--merge" ]; then
  [ $# -eq 2 ] || { echo "slurm-sweep.sbatch: usage: --merge OUT" >&2; exit 2; }
  exec "$sidestep" merge "$2"/shard-*-of-*.csv --csv "$2/runs.csv" --json "$2/sweep.json" --quiet
fi
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "slurm-sweep.sbatch: submit as a job array: sbatch --array=1-N slurm-sweep.sbatch SPEC OUT [SWEEP OPTIONS]" >&2
  exit 2
fi
spec=$1 out=$2
shift 2
# N is the array's size; SHARDS=N says it when only some tasks are (re)submitted.
k=$SLURM_ARRAY_TASK_ID n=${SHARDS:-$SLURM_ARRAY_TASK_COUNT}
if [ -z "${SHARDS:-}" ] && { [ "$SLURM_ARRAY_TASK_MIN" != 1 ] || [ "$SLURM_ARRAY_TASK_MAX" != "$n" ]; }; then
  echo "slurm-sweep.sbatch: the array must be 1-N (got $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX" \
       "with $n tasks), or give SHARDS=N" >&2
  exit 2
fi
mkdir -p "$out"
exec "$sidestep" sweep "$spec" --shard "$k/$n" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --csv "$out/shard-$k-of-$n.csv" --quiet "$@"
