#!/usr/bin/env bash
# A sweep of fpisim as a Slurm job array: task K of the array runs part K of N of the sweep
# (fpisim --shard K/N, the interleaved combinations K, K+N, K+2N, ...) and writes
# OUTDIR/sweep.part-K-of-N.csv. When all N parts are there, `fpisim --merge-sweep OUTDIR --out
# OUTDIR` writes the sweep.csv that one machine would have written, and its figures.
#
#   sbatch --array=0-15 contrib/slurm/sweep.sbatch 16 OUTDIR --preset NAME --sweep KEY=... [--sweep ...] [--set ...]
#
# N, the number of parts, is the first argument, and K is the task's index: the array's
# indices are the parts' numbers, 0 to N-1. So one part can be run again alone, with the
# same N and the same options (a task that failed, part 5 here):
#
#   sbatch --array=5 contrib/slurm/sweep.sbatch 16 OUTDIR --preset NAME --sweep KEY=...
#
# The options after OUTDIR are fpisim's (--preset or --scenario, --set, --sweep, --yes).
# Each task runs its part on the CPUs it is given (--cpus-per-task). OUTDIR must be on a
# file system that every node sees. FPISIM names the program when it is not the fpisim on
# PATH.
#SBATCH --job-name=fpisim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=fpisim-sweep-%A_%a.out
set -euo pipefail

if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 N OUTDIR FPISIM-OPTIONS..." >&2
  exit 2
fi
parts=$1
out=$2
shift 2
case $parts in
  '' | *[!0-9]* | 0*)
    echo "$0: the number of parts N must be a whole number from 1, got '$parts' (usage: $0 N OUTDIR FPISIM-OPTIONS...)" >&2
    exit 2
    ;;
esac
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "$0: run it as a job array (sbatch --array=0-$((parts - 1)) ...): SLURM_ARRAY_TASK_ID is not set" >&2
  exit 2
fi
part=$SLURM_ARRAY_TASK_ID
if [ "$part" -ge "$parts" ]; then
  echo "$0: task $part is not a part of $parts: the array's indices are the parts, 0 to $((parts - 1))" >&2
  exit 2
fi
exec "${FPISIM:-fpisim}" --headless "$@" --shard "$part/$parts" --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out"
