#!/usr/bin/env bash
# The main job on the bundled examples: set up and build, check every bundled configuration and
# study spec, then run the small bundled study (2 Mach x 2 alpha with a Monte Carlo on ejection
# velocity, CG and mass, 32 trajectories) into out/smoke_study.h5.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
build_dir=${BUILD_DIR:-build}
"$build_dir/tools/storesep" validate configs/*.json configs/studies/*.json
mkdir -p out
rm -f out/smoke_study.h5 out/smoke_study.h5.log out/smoke_study.h5.tmp
"$build_dir/tools/storesep" sweep configs/studies/smoke_study.json -o out/smoke_study.h5
echo "wrote out/smoke_study.h5 (read it with h5py; layout in results_schema/hdf5_layout.md)"
