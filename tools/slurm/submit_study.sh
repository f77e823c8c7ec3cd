#!/usr/bin/env bash
# Submits a storesep study to Slurm: a job array of N shards, then the merge job that starts when
# every shard succeeded (--dependency=afterok). README "On a Slurm cluster".
#   tools/slurm/submit_study.sh SPEC OUT.h5 N [sbatch options for both jobs, e.g. --partition p --cpus-per-task 8]
# Prints `array_job=ID merge_job=ID`. The jobs start in the current directory; STORESEP names the
# storesep executable (default: storesep on PATH), passed to the jobs with the environment.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SPEC OUT.h5 N [sbatch options...]" >&2
  exit 2
fi
spec=$1 out=$2 shards=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
array_job=$(sbatch --parsable --array=1-"$shards" "$@" "$here/study_array.sbatch" "$spec" "$out")
array_job=${array_job%%;*}  # --parsable prints ID or ID;CLUSTER
merge_job=$(sbatch --parsable --dependency=afterok:"$array_job" "$@" "$here/study_merge.sbatch" "$out" "$shards")
merge_job=${merge_job%%;*}
echo "array_job=$array_job merge_job=$merge_job"
