"""Field evaluation modes on the smoke study (issue 17): "tabulated" gives bit-identical files with 1
and 2 threads and a run reruns bit for bit; its miss distances agree with "direct" within 1 mm and
its attitudes within 0.05 deg; every run records its mode; "auto" stays direct for flows of fewer
runs than sweep/field_evaluation_policy.hpp kAutoTabulateMinRuns (the smoke study's flows have 8).
A bad mode is refused with the spec's pointer.

  check_field_evaluation.py STORESEP SMOKE_STUDY SCRATCH_DIR
"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


storesep, smoke, scratch = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
with open(smoke) as handle:
    spec = json.load(handle)
spec["base"]["config"] = os.path.join(os.path.dirname(os.path.abspath(smoke)), spec["base"]["config"])


def sweep(mode, threads, name):
    spec_path = os.path.join(scratch, f"{name}.json")
    with open(spec_path, "w") as handle:
        json.dump({**spec, "field_evaluation": mode} if mode else spec, handle)
    out = os.path.join(scratch, f"{name}.h5")
    done = subprocess.run([storesep, "sweep", spec_path, "-o", out, "--threads", str(threads)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"sweep {name} exited {done.returncode}:\n{done.stdout}\n{done.stderr}")
    return out


def datasets(path):
    """Every dataset of /runs and /history, by name (the compared results; no timings among them)."""
    out = {}
    with h5py.File(path, "r") as f:
        for group in ("runs", "history"):
            for name, dataset in f[group].items():
                out[f"{group}/{name}"] = dataset[...]
    return out


direct = sweep("direct", 2, "direct")
tabulated_1 = sweep("tabulated", 1, "tabulated_1")
tabulated_2 = sweep("tabulated", 2, "tabulated_2")
auto = sweep("auto", 2, "auto")

a, b = datasets(tabulated_1), datasets(tabulated_2)
for name in a:
    same = np.array_equal(a[name], b[name], equal_nan=a[name].dtype.kind == "f")
    if not same:
        fail(f"{name} differs between 1 and 2 threads with a tabulated field")

d = datasets(direct)
modes = {"direct": d, "tabulated": a, "auto": datasets(auto)}
for mode, expected in (("direct", "direct"), ("tabulated", "tabulated"), ("auto", "direct")):
    recorded = {v.decode() if isinstance(v, bytes) else str(v) for v in modes[mode]["runs/field_evaluation"]}
    if recorded != {expected}:
        fail(f"field_evaluation {mode}: runs record {recorded}, expected {expected}")

if not np.array_equal(d["runs/status"], a["runs/status"]):
    fail("statuses differ between direct and tabulated")
miss = np.nanmax(np.abs(d["runs/miss_distance_m"] - a["runs/miss_distance_m"]))
if not miss < 1e-3:
    fail(f"miss distance differs by {miss} m between direct and tabulated (limit 1 mm)")
for channel in ("history/dtheta_deg", "history/dpsi_deg"):
    worst = np.nanmax(np.abs(d[channel] - a[channel]))
    if not worst < 0.05:
        fail(f"{channel} differs by {worst} deg between direct and tabulated (limit 0.05)")
print(f"direct vs tabulated: miss distance {miss:.3g} m, dtheta "
      f"{np.nanmax(np.abs(d['history/dtheta_deg'] - a['history/dtheta_deg'])):.3g} deg")

# A tabulated run reruns bit for bit (the rerun rebuilds the table from the recorded mode).
n_run = a["runs/status"].shape[0]
for run in (0, n_run - 1):
    done = subprocess.run([storesep, "rerun", tabulated_2, "--run", str(run)], capture_output=True, text=True)
    if done.returncode != 0 or "bit-identical" not in done.stdout:
        fail(f"rerun of tabulated run {run} exited {done.returncode}:\n{done.stdout}\n{done.stderr}")

# A mode outside the three is an input error naming the spec's key.
bad = os.path.join(scratch, "bad.json")
with open(bad, "w") as handle:
    json.dump({**spec, "field_evaluation": "fast"}, handle)
done = subprocess.run([storesep, "sweep", bad, "-o", os.path.join(scratch, "bad.h5")], capture_output=True, text=True)
if done.returncode != 2 or "/field_evaluation" not in done.stderr:
    fail(f"bad mode: exit {done.returncode}, expected 2 with /field_evaluation:\n{done.stderr}")
print("ok")
