#!/usr/bin/env bash
# The whole test suite: set up and build, then CTest (GoogleTest and Python checks).
#   tools/test.sh             all tests
#   tools/test.sh -L unit     CTest arguments pass through (labels: unit, verification, regression, end_to_end)
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
build_dir=${BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j2 "$@"
