#!/usr/bin/env bash
# Rewrites the documentation tables generated from storesep's own tables (result fields, history
# channels, exit codes) in README.md and results_schema/hdf5_layout.md, after a change to
# sweep/result_fields.cpp, engine/trajectory/history_channels.cpp or tools/storesep/exit_codes.cpp.
#   tools/update_generated_docs.sh [path/to/storesep]
set -euo pipefail
cd "$(dirname "$0")/.."
exec /usr/bin/python3 tests/docs/generated_blocks.py update "${1:-${BUILD_DIR:-build}/tools/storesep}"
