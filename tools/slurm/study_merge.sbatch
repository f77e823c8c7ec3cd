#!/usr/bin/env bash
# Merges the N shards written by tools/slurm/study_array.sbatch into OUT.h5 (README "On a Slurm cluster").
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/study_merge.sbatch OUT.h5 N
# Names every shard OUT.shard-K-of-N.h5 for K = 1..N, so a missing one is reported by `storesep merge`
# (exit 2) rather than dropped by a glob. STORESEP names the executable (default: storesep on PATH).
#SBATCH --job-name=storesep-merge
#SBATCH --output=storesep-merge-%j.out
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB_ID study_merge.sbatch OUT.h5 N" >&2
  exit 2
fi
out=$1 shards=$2
stem=${out%.h5}
shard_files=()
for ((k = 1; k <= shards; ++k)); do
  shard_files+=("$stem.shard-$k-of-$shards.h5")
done
exec "${STORESEP:-storesep}" merge "${shard_files[@]}" -o "$out"
