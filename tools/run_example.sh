#!/usr/bin/env bash
# The main job on the bundled examples: set up, build, then check every bundled configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
build_dir=${BUILD_DIR:-build}
"$build_dir/tools/storesep" validate configs/*.json
