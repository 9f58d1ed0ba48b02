#!/usr/bin/env bash
# A sweep of fpisim as a Slurm job array: each task of the array runs one interleaved shard
# of the sweep (fpisim --shard K/N) and writes OUTDIR/sweep.part-K-of-N.csv. When all have
# finished, `fpisim --merge-sweep OUTDIR --out OUTDIR` writes the sweep.csv that one machine
# would have written, and its figures.
#
#   sbatch --array=0-15 contrib/slurm/sweep.sbatch OUTDIR --preset NAME --sweep KEY=... [--sweep ...] [--set ...]
#
# The options after OUTDIR are fpisim's (--preset or --scenario, --set, --sweep, --yes).
# K counts the array's tasks from 0, whatever their indices (--array=1-16 or 0-30:2 work
# too), and N is their number. Each task runs its shard on the CPUs it is given
# (--cpus-per-task). OUTDIR must be on a file system that every node sees. FPISIM names the
# program when it is not the fpisim on PATH.
#SBATCH --job-name=fpisim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=fpisim-sweep-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 OUTDIR FPISIM-OPTIONS..." >&2
  exit 2
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "$0: run it as a job array (sbatch --array=0-3 ...): SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set" >&2
  exit 2
fi
out=$1
shift
first=${SLURM_ARRAY_TASK_MIN:-0}
step=${SLURM_ARRAY_TASK_STEP:-1}
offset=$((SLURM_ARRAY_TASK_ID - first))
if [ $((offset % step)) -ne 0 ]; then
  echo "$0: task $SLURM_ARRAY_TASK_ID is not on the array's range $first, $((first + step)), ...: give --array a range" >&2
  exit 2
fi
exec "${FPISIM:-fpisim}" --headless "$@" --shard "$((offset / step))/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out"
