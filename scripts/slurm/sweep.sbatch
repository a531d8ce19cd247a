#!/bin/bash
# One shard of a hribench sweep per task of a Slurm job array.
#
#   sbatch --array=1-8 scripts/slurm/sweep.sbatch SWEEP.yaml OUTDIR
#
# Task K of an N-task array runs `hribench sweep SWEEP.yaml --shard K/N` into
# OUTDIR/shard-K-of-N, on as many threads as the task has CPUs. When every task is done,
# combine them (on any node, or as a job that depends on the array):
#
#   hribench merge OUTDIR/shard-*-of-8 --out OUTDIR/merged
#   sbatch --dependency=afterok:JOBID --wrap "hribench merge OUTDIR/shard-*-of-8 --out OUTDIR/merged"
#
# A task that is killed, preempted or requeued resumes where it stopped when it runs
# again: results.csv keeps every finished run. Set HRIBENCH to the hribench binary when it
# is not on PATH on the compute nodes. OUTDIR must be on a file system every node sees.
#
#SBATCH --job-name=hribench-sweep
#SBATCH --cpus-per-task=2
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: sbatch --array=1-N sweep.sbatch SWEEP.yaml OUTDIR" >&2
  exit 2
fi
sweep=$1
out=$2
if [[ -z "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  echo "sweep.sbatch: submit it as a job array (sbatch --array=1-N ...)" >&2
  exit 2
fi
# arrays may start at 0 or 1; the shard number counts from the first task
first=${SLURM_ARRAY_TASK_MIN:-1}
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - first + 1))}
shard=$((SLURM_ARRAY_TASK_ID - first + 1))
if ((count != SLURM_ARRAY_TASK_MAX - first + 1)); then
  echo "sweep.sbatch: the array must be a contiguous range (like 1-8), with no step" >&2
  exit 2
fi

exec "${HRIBENCH:-hribench}" sweep "$sweep" --out "$out/shard-$shard-of-$count" \
  --shard "$shard/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-report
