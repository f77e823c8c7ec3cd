#!/usr/bin/python3
"""`storesep run CONFIG -o traj.h5` writes a file h5py reads without custom code: the contract
channels with units attached to the time scale, every result field of a study's /runs as a root
attribute of the same name (from `storesep schema results --json`), and the build's provenance."""
import json
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy

program, config = sys.argv[1], sys.argv[2]
with tempfile.TemporaryDirectory() as folder:
    path = os.path.join(folder, "traj.h5")
    subprocess.run([program, "run", config, "-o", path], check=True, stdout=subprocess.DEVNULL)
    failures = []
    schema = json.loads(subprocess.run([program, "schema", "results", "--json"], check=True, capture_output=True,
                                       text=True).stdout)
    summary = json.loads(subprocess.run([program, "run", config, "--json"], check=True, capture_output=True,
                                        text=True).stdout)
    with h5py.File(path, "r") as f:
        if f.attrs.get("format") != schema["single_run_format"]:
            failures.append(f"format {f.attrs.get('format')}")
        for name in ("storesep_version", "build_type", "instruction_set", "build_flags"):
            if not f.attrs.get(name):
                failures.append(f"provenance attribute {name} missing or empty")
        for field in (row for row in schema["runs"] if row["source"] == "result"):
            name = field["name"]
            if name not in f.attrs:
                failures.append(f"result field {name} is not a root attribute")
                continue
            value = f.attrs[name]
            if field["type"] == "string" and not isinstance(value, str):
                failures.append(f"{name}: {value!r} is not a string")
            # `run --json` prints the same unified names with the same values (NaN as null).
            printed = summary.get(name, "missing")
            same = (printed is None and isinstance(value, float) and math.isnan(value)) or printed == value
            if not same:
                failures.append(f"{name}: attribute {value!r}, run --json {printed!r}")
        for channel in schema["history_channels"]:
            if f"history/{channel['name']}" not in f:
                failures.append(f"channel {channel['name']} missing")
            elif f[f"history/{channel['name']}"].attrs["units"] != channel["unit"]:
                failures.append(f"channel {channel['name']}: units differ from the channel table")
        if f.attrs["status"] != "reached_end_time":
            failures.append(f"status {f.attrs['status']}")
        t = f["t_s"][:]
        for name, unit in [("dxi_m", "m"), ("deta_m", "m"), ("dzeta_m", "m"), ("dpsi_deg", "deg"),
                           ("dtheta_deg", "deg"), ("dphi_deg", "deg"), ("CN", "1")]:
            d = f["history/" + name]
            if d.attrs["units"] != unit:
                failures.append(f"{name}: units {d.attrs['units']}")
            if d.shape != t.shape or list(d.dims[0].keys()) != ["time"]:
                failures.append(f"{name}: not on the time scale")
            if not numpy.all(numpy.isfinite(d[:])):
                failures.append(f"{name}: non-finite values")
        if not (f["history/dzeta_m"][-1] > f["history/dzeta_m"][0]):
            failures.append("the released store does not fall")
        # Clearance: the nearest-component channel indexes the names attribute; the miss distance
        # at the first output is the recorded minimum when that is at the start.
        names = f.attrs["clearance_component_names"].split(",")
        nearest = f["history/nearest_component"][:]
        miss = f["history/miss_distance_m"]
        if miss.attrs["units"] != "m" or not numpy.all(numpy.isfinite(miss[:])) or not numpy.all(miss[:] > 0):
            failures.append("miss_distance_m: units or values")
        if not numpy.all((nearest >= 0) & (nearest < len(names))):
            failures.append(f"nearest_component: indices outside {names}")
        if f.attrs["clearance_nearest_component"] not in names:
            failures.append(f"clearance_nearest_component {f.attrs['clearance_nearest_component']} not in {names}")
        if f.attrs["clearance_min_distance_m"] > miss[:].min() + 1e-12:
            failures.append("the refined minimum exceeds a sampled miss distance")
        if f.attrs["clearance_verdict"] not in ("safe", "unsafe"):
            failures.append(f"clearance_verdict {f.attrs['clearance_verdict']}")
    for failure in failures:
        print("FAIL:", failure)
    print(f"checked {path}: {len(failures)} failures")
    sys.exit(1 if failures else 0)
