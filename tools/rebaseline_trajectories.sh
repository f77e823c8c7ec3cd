#!/usr/bin/env bash
# Rewrites tests/regression/baselines/*.json from the current build: a deliberate, reviewed step
# (commit the new baselines with a note saying why they moved).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
for name in single_sc_unfinned single_sc_finned ter_sc; do
  "$build_dir/tools/storesep" run "configs/$name.json" --json | /usr/bin/python3 -c '
import json, sys
name = sys.argv[1]
run = json.load(sys.stdin)
h = run["history"]
keep = [i for i, t in enumerate(h["t_s"]) if round(t * 100) % 10 == 0]
channels = ["dxi_m", "deta_m", "dzeta_m", "dpsi_deg", "dtheta_deg", "dphi_deg", "q_degps", "CN", "Cm"]
out = {"config": name + ".json", "status": run["status"], "t_s": [h["t_s"][i] for i in keep],
       "channels": {c: [h[c][i] for i in keep] for c in channels}}
json.dump(out, open(f"tests/regression/baselines/{name}.json", "w"), indent=1)
print(name, run["status"], len(keep), "samples")
' "$name"
done
