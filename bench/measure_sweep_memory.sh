#!/usr/bin/env bash
# Peak resident memory, wall time and file sizes of `storesep sweep` on a study (default: the
# 10,000-run, 1 ms output study bench/studies/memory_10k.json).
#   bench/measure_sweep_memory.sh [SPEC] [THREADS]
set -euo pipefail
cd "$(dirname "$0")/.."
spec=${1:-bench/studies/memory_10k.json}
threads=${2:-2}
out=$(mktemp -d)/study.h5
build/tools/storesep plan "$spec" --no-estimate | tail -1
# The log is sampled while the study runs: it is removed once the HDF5 file is written.
( while sleep 5; do [ -f "$out.log" ] && stat -c %s "$out.log" > "$out.log_size"; done ) &
sampler=$!
/usr/bin/time -f "peak RSS %M KiB, wall %e s, user %U s" build/tools/storesep sweep "$spec" -o "$out" --threads "$threads" 2> >(grep -v "runs/s" >&2)
kill $sampler
echo "results file $(du -h "$out" | cut -f1), completion log reached $(( $(cat "$out.log_size" 2>/dev/null || echo 0) / 1048576 )) MiB"
rm -rf "$(dirname "$out")"
