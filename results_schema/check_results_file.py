#!/usr/bin/python3
"""Checks a storesep study results file against results_schema/hdf5_layout.md with h5py only:
  check_results_file.py OUT.h5 [SPEC.json]
Exit status 0 if it conforms, 1 otherwise (each problem printed)."""
import json
import math
import sys

import h5py
import numpy as np

STATUSES = {"reached_end_time", "cleared", "collision", "nonfinite_state", "step_too_small", "invalid_input",
            "internal_error"}
# group -> {dataset: (kind, units or None for "any")}; kind: f float64, i int64, u uint64, s string
RUNS = {
    "sweep_point": ("i", "1"), "sample": ("i", "1"), "seed": ("u", "1"), "cache_key": ("s", ""),
    "flow_index": ("i", "1"), "status": ("s", ""), "message": ("s", ""), "t_end_s": ("f", "s"),
    "derivative_evaluations": ("i", "1"), "accepted_steps": ("i", "1"), "end_of_stroke_reached": ("i", "1"),
    "end_of_stroke_t_s": ("f", "s"), "end_of_stroke_w_mps": ("f", "m/s"), "end_of_stroke_q_radps": ("f", "rad/s"),
    "max_abs_dtheta_rad": ("f", "rad"), "max_abs_dpsi_rad": ("f", "rad"), "max_abs_dphi_rad": ("f", "rad"),
    "max_abs_q_radps": ("f", "rad/s"), "max_abs_r_radps": ("f", "rad/s"), "time_valid_length": ("i", "1"),
    "miss_distance_m": ("f", "m"), "miss_t_s": ("f", "s"), "miss_component": ("s", ""),
    "collision_component": ("s", ""), "collision_t_s": ("f", "s"), "verdict": ("s", ""),
    "first_failed_criterion": ("s", ""),
}
FLOWS = {"mach": ("f", "1"), "alpha_deg": ("f", "deg"), "released_store": ("s", ""), "cache_key": ("s", ""),
         "config_json": ("s", ""), "run_count": ("i", "1")}
ROOT_ATTRS = ["format", "format_version", "storesep_version", "build_type", "run_function", "study_name", "spec_hash",
              "spec_json", "base_config", "base_config_json", "criteria_json", "unit_system", "output_interval_s",
              "run_count"]
KINDS = {"f": np.dtype("<f8"), "i": np.dtype("<i8"), "u": np.dtype("<u8")}

problems = []


def fail(message):
    problems.append(message)


def kind_ok(dataset, kind):
    if kind == "s":
        return h5py.check_string_dtype(dataset.dtype) is not None
    return dataset.dtype == KINDS[kind]


def scales_of(dataset):
    return [[h5py.h5ds.get_scale_name(s.id).decode() if isinstance(h5py.h5ds.get_scale_name(s.id), bytes)
             else h5py.h5ds.get_scale_name(s.id) for s in dim.values()] for dim in dataset.dims]


def check_column(f, path, kind, units, n, dimension):
    if path not in f:
        fail(f"missing dataset {path}")
        return None
    d = f[path]
    if not kind_ok(d, kind):
        fail(f"{path}: type {d.dtype}, expected {kind}")
    if d.shape != (n,):
        fail(f"{path}: shape {d.shape}, expected ({n},)")
    if "units" not in d.attrs:
        fail(f"{path}: no units attribute")
    elif units is not None and d.attrs["units"] != units:
        fail(f"{path}: units {d.attrs['units']!r}, expected {units!r}")
    if scales_of(d) != [[dimension]]:
        fail(f"{path}: dimension scales {scales_of(d)}, expected [[{dimension!r}]]")
    if kind != "s" and d.chunks is not None and d.compression != "gzip":
        fail(f"{path}: not gzip-compressed")
    return d.asstr()[:] if kind == "s" else d[:]


def main():
    f = h5py.File(sys.argv[1], "r")
    spec = json.load(open(sys.argv[2])) if len(sys.argv) > 2 else None
    for name in ROOT_ATTRS:
        if name not in f.attrs:
            fail(f"root attribute {name} missing")
    if f.attrs.get("format") != "storesep-study" or f.attrs.get("format_version") != 1:
        fail("format is not storesep-study version 1")
    json.loads(f.attrs["spec_json"])
    json.loads(f.attrs["base_config_json"])
    json.loads(f.attrs["criteria_json"])
    n = int(f.attrs["run_count"])
    for scale, kind, units in (("run", "i", "1"), ("time", "f", "s"), ("flow", "i", "1")):
        if scale not in f or not h5py.h5ds.is_scale(f[scale].id):
            fail(f"/{scale} is not a dimension scale")
    if not np.array_equal(f["run"][:], np.arange(n)):
        fail("/run is not 0..n_run-1")
    t = f["time"][:]
    dt = float(f.attrs["output_interval_s"])
    if not np.allclose(t, np.arange(len(t)) * dt, rtol=0, atol=1e-12):
        fail("/time is not k * output_interval_s")
    columns = {k: check_column(f, "runs/" + k, kind, units, n, "run") for k, (kind, units) in RUNS.items()}
    n_flow = len(f["flow"][:])
    for k, (kind, units) in FLOWS.items():
        check_column(f, "flows/" + k, kind, units, n_flow, "flow")
    status = columns["status"]
    if status is not None and not set(status) <= STATUSES:
        fail(f"unknown statuses {set(status) - STATUSES}")
    # Clearance: a verdict for runs with a clearance model, a miss distance with its component,
    # and a collision component exactly for the runs whose status is collision.
    verdict, miss, component = columns["verdict"], columns["miss_distance_m"], columns["miss_component"]
    if verdict is not None and status is not None:
        if not set(verdict) <= {"safe", "unsafe", ""} or set(verdict[status == "invalid_input"]) - {""}:
            fail(f"verdict must be safe, unsafe or empty (always empty for invalid_input): {set(verdict)}")
        failed_first = columns["first_failed_criterion"]
        if failed_first is not None and np.any((verdict == "unsafe") != (failed_first != "")):
            fail("first_failed_criterion must be set exactly for unsafe runs")
        collided = columns["collision_component"] != ""
        if np.any(collided != (status == "collision")):
            fail("collision_component must be set exactly for runs with status collision")
    if miss is not None and component is not None and np.any(np.isnan(miss) != (component == "")):
        fail("miss_distance_m and miss_component must be set together")
    flow_index = columns["flow_index"]
    if flow_index is not None and (flow_index.min() < -1 or flow_index.max() >= n_flow):
        fail("flow_index out of range")
    # Inputs: one column per axis and dispersion of the spec.
    inputs = f["inputs"]
    for name, d in inputs.items():
        kind = "s" if h5py.check_string_dtype(d.dtype) else "f"
        check_column(f, "inputs/" + name, kind, None, n, "run")
        for attribute in ("source", "target", "unit_system"):
            if attribute not in d.attrs:
                fail(f"inputs/{name}: attribute {attribute} missing")
    order = json.loads(inputs.attrs.get("order_json", "null"))
    if order is None or sorted(order) != sorted(inputs.keys()):
        fail(f"inputs: attribute order_json {order} must list every input column once")
    if spec is not None:
        expected = [a.get("parameter") or a.get("name") or a["pointer"][1:].replace("/", ".")
                    for a in spec.get("sweep", {}).get("axes", []) + spec.get("monte_carlo", {}).get("dispersions", [])]
        if sorted(expected) != sorted(inputs.keys()):
            fail(f"inputs {sorted(inputs.keys())}, spec has {sorted(expected)}")
        if "criteria" in spec and json.loads(f.attrs["criteria_json"]) != spec["criteria"]:
            fail(f"criteria_json {f.attrs['criteria_json']} is not the spec's criteria {spec['criteria']}")
        samples = spec.get("monte_carlo", {}).get("samples", 1)
        if n % samples:
            fail("run count is not a multiple of the samples per point")
        channels = spec.get("outputs", {}).get("channels")
        if channels and sorted(channels) != sorted(f["history"].keys()):
            fail(f"history channels {sorted(f['history'].keys())}, spec has {sorted(channels)}")
    valid = columns["time_valid_length"]
    for name, d in f["history"].items():
        path = "history/" + name
        if d.dtype != np.dtype("<f8") or d.shape != (n, len(t)):
            fail(f"{path}: {d.dtype} {d.shape}, expected float64 ({n}, {len(t)})")
            continue
        if "units" not in d.attrs:
            fail(f"{path}: no units attribute")
        if scales_of(d) != [["run"], ["time"]]:
            fail(f"{path}: dimension scales {scales_of(d)}")
        if d.compression != "gzip" or not d.shuffle:
            fail(f"{path}: not shuffle+gzip")
        chunk_bytes = d.chunks[0] * d.chunks[1] * 8
        if chunk_bytes > (1 << 20) or (chunk_bytes < (64 << 10) and d.chunks[0] < n):
            fail(f"{path}: chunk {d.chunks} is {chunk_bytes} bytes, outside 64 KiB-1 MiB")
        values = d[:]
        for run in range(n):
            row = values[run]
            if not np.all(np.isnan(row[valid[run]:])):
                fail(f"{path}: run {run} has values after its valid length")
                break
            if status[run] in ("reached_end_time", "cleared", "collision") and valid[run] > 0 and np.isnan(row[0]):
                fail(f"{path}: run {run} has no first sample")
                break
    for line in problems:
        print("FAIL:", line)
    print(f"{sys.argv[1]}: {n} runs, {len(t)} times, {len(f['history'])} channels, {n_flow} flows; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
