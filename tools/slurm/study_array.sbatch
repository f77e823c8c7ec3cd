#!/usr/bin/env bash
# One shard of a storesep study per task of a Slurm job array (README "On a Slurm cluster").
#   sbatch --array=1-N [--cpus-per-task C] tools/slurm/study_array.sbatch SPEC OUT.h5 [sweep options...]
# Task K of the array writes OUT.shard-K-of-N.h5: `storesep sweep` takes its shard from
# SLURM_ARRAY_TASK_ID/_MIN/_STEP/_COUNT and says so. Re-submitting a failed task (sbatch
# --array=K ...) resumes that shard from its completion log. tools/slurm/study_merge.sbatch, submitted
# with --dependency=afterok on this array, merges the shards; tools/slurm/submit_study.sh does both.
# STORESEP names the storesep executable (default: storesep on PATH; sbatch exports the environment).
#SBATCH --job-name=storesep-shard
#SBATCH --output=storesep-shard-%A_%a.out
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N study_array.sbatch SPEC OUT.h5 [sweep options...] (a job array task)" >&2
  exit 2
fi
spec=$1 out=$2
shift 2
# Without --threads the pool gets the CPUs Slurm granted this task (SLURM_CPUS_PER_TASK, else the
# affinity mask), not the node's core count.
status=0
"${STORESEP:-storesep}" sweep "$spec" -o "$out" "$@" || status=$?
if [ "$status" -eq 3 ]; then
  # Exit 3: every run of the shard was computed and written, some did not finish (non-finite state,
  # integrator gave up). Those are results (status and message per run), so the shard counts as done
  # and the merge goes ahead; `storesep status` and the merged /runs name them.
  echo "storesep sweep: some runs of this shard did not finish (recorded in its results)" >&2
  exit 0
fi
exit "$status"
