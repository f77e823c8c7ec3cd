#!/usr/bin/python3
"""Checks a storesep study results file against results_schema/hdf5_layout.md with h5py only:
  check_results_file.py OUT.h5 [SPEC.json] [--storesep PROGRAM]
The per-run fields, history channels, statuses, verdicts and root attributes come from
`storesep schema results --json` (their one definition, sweep/result_fields.hpp); PROGRAM defaults
to $STORESEP, then build/tools/storesep of this checkout, then storesep on the PATH.
Exit status 0 if it conforms, 1 otherwise (each problem printed)."""
import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

KINDS = {"float64": np.dtype("<f8"), "int64": np.dtype("<i8"), "uint64": np.dtype("<u8")}


def storesep_program(arguments):
    if "--storesep" in arguments:
        return arguments[arguments.index("--storesep") + 1]
    if os.environ.get("STORESEP"):
        return os.environ["STORESEP"]
    local = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "tools", "storesep")
    return local if os.path.exists(local) else shutil.which("storesep")


def load_schema(program):
    if not program:
        sys.exit("check_results_file.py: no storesep program to read the schema from (give --storesep PROGRAM)")
    return json.loads(subprocess.run([program, "schema", "results", "--json"], check=True, capture_output=True,
                                     text=True).stdout)


problems = []


def fail(message):
    problems.append(message)


def kind_ok(dataset, kind):
    if kind == "string":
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
    if kind != "string" and d.chunks is not None and d.compression != "gzip":
        fail(f"{path}: not gzip-compressed")
    return d.asstr()[:] if kind == "string" else d[:]


# The /envelope group of `storesep envelope` (hdf5_layout.md, "/envelope"): per-cell datasets
# (name: type, units).
ENVELOPE_CELL_DATASETS = [  # (name, type, units): not /runs fields, though some share their names
    ("runs", "int64", "1"), ("failed", "int64", "1"), ("unsafe", "int64", "1"),
    ("unsafe_fraction", "float64", "1"), ("unsafe_ci_lo", "float64", "1"), ("unsafe_ci_hi", "float64", "1"),
    ("min_miss_distance_m", "float64", "m"), ("min_miss_run", "int64", "1"),
    ("median_miss_distance_m", "float64", "m"), ("p05_miss_distance_m", "float64", "m"),
    ("miss_distance_runs", "int64", "1"), ("top_failed_criterion", "string", ""),
    ("top_failed_criterion_count", "int64", "1"), ("verdict", "string", ""),
]


BOUNDARY_STATUSES = {"bracketed", "beyond_range", "none_safe", "no_decision"}


def check_envelope_boundary(f, axes, document):
    """/envelope/boundary (hdf5_layout.md): one row per combination of the other axes."""
    g = f["envelope/boundary"]
    for name in ("axis", "value", "safe_end", "direction", "margin", "required_miss_distance_m"):
        if name not in g.attrs:
            fail(f"envelope/boundary: attribute {name} missing")
            return
    if g.attrs["axis"] not in axes:
        fail(f"envelope/boundary: axis {g.attrs['axis']!r} is not one of {axes}")
    if g.attrs["safe_end"] not in ("low", "high") or g.attrs["margin"] not in ("risk", "unsafe_fraction", "miss_distance"):
        fail(f"envelope/boundary: safe_end {g.attrs['safe_end']!r}, margin {g.attrs['margin']!r}")
    if "row" not in g or not h5py.h5ds.is_scale(g["row"].id):
        fail("/envelope/boundary/row is not a dimension scale")
        return
    m = len(g["row"])
    columns = {k: check_column(f, "envelope/boundary/" + k, kind, None, m, "row") for k, kind in (
        ("status", "string"), ("estimate", "float64"), ("safe_value", "float64"), ("unsafe_value", "float64"),
        ("undetermined_between", "int64"), ("non_monotone", "int64"), ("cells", "int64"))}
    if any(v is None for v in columns.values()):
        return
    if not set(columns["status"]) <= BOUNDARY_STATUSES:
        fail(f"envelope/boundary: unknown status {set(columns['status']) - BOUNDARY_STATUSES}")
    for r in range(m):
        status, est = columns["status"][r], columns["estimate"][r]
        safe, unsafe = columns["safe_value"][r], columns["unsafe_value"][r]
        if status == "bracketed" and not (np.isfinite(safe) and np.isfinite(unsafe)):
            fail(f"envelope/boundary: row {r} is bracketed without both interval ends")
        if np.isfinite(est) and not (status == "bracketed" and min(safe, unsafe) <= est <= max(safe, unsafe)):
            fail(f"envelope/boundary: row {r}: estimate {est} outside [{safe}, {unsafe}]")
        if not 0 <= columns["undetermined_between"][r] < columns["cells"][r] + (status == "no_decision"):
            fail(f"envelope/boundary: row {r}: undetermined_between out of range")
    if not set(columns["non_monotone"].tolist()) <= {0, 1}:
        fail("envelope/boundary: non_monotone must be 0 or 1")
    for axis in axes:
        if axis != g.attrs["axis"] and "envelope/boundary/inputs/" + axis not in f:
            fail(f"missing dataset envelope/boundary/inputs/{axis}")
    if len(document.get("boundary", [])) != m:
        fail("envelope/json: its boundary rows are not the group's")


def check_envelope_sensitivity(f, n, document):
    """/envelope/sensitivity: Spearman entries ranked per output; /envelope/sobol when present."""
    g = f["envelope/sensitivity"]
    if "entry" not in g or not h5py.h5ds.is_scale(g["entry"].id):
        fail("/envelope/sensitivity/entry is not a dimension scale")
        return
    m = len(g["entry"])
    columns = {k: check_column(f, "envelope/sensitivity/" + k, kind, None, m, "entry") for k, kind in (
        ("input", "string"), ("output", "string"), ("rho", "float64"), ("p_value", "float64"), ("rho_ci_lo", "float64"),
        ("rho_ci_hi", "float64"), ("pairs", "int64"), ("excluded", "int64"), ("rank", "int64"))}
    if any(v is None for v in columns.values()):
        return
    inputs = f["inputs"]
    for name in set(columns["input"]):
        if name not in inputs or inputs[name].attrs.get("source") != "monte_carlo":
            fail(f"envelope/sensitivity: {name} is not a dispersed /inputs column")
    for output in set(columns["output"]):
        if output not in ("miss_distance_m", "unsafe", "max_abs_dtheta_rad"):
            fail(f"envelope/sensitivity: unknown output {output}")
        ranks = sorted(columns["rank"][columns["output"] == output].tolist())
        if ranks != list(range(1, len(ranks) + 1)):
            fail(f"envelope/sensitivity: ranks of {output} are {ranks}, not 1..{len(ranks)}")
    rho = columns["rho"]
    finite = np.isfinite(rho)
    if np.any(np.abs(rho[finite]) > 1) or np.any((columns["pairs"] + columns["excluded"]) != n):
        fail("envelope/sensitivity: rho outside [-1, 1], or pairs + excluded is not the run count")
    if len(document.get("sensitivity", [])) != m:
        fail("envelope/json: its sensitivity entries are not the group's")
    if "envelope/sobol" in f:
        s = f["envelope/sobol"]
        k = len(s["entry"]) if "entry" in s else 0
        for name, kind in (("input", "string"), ("first_order", "float64"), ("total", "float64"), ("points", "int64")):
            check_column(f, "envelope/sobol/" + name, kind, None, k, "entry")


def check_envelope(f, n):
    g = f["envelope"]
    if g.attrs.get("format") != "storesep-envelope" or g.attrs.get("format_version") != 1:
        fail("envelope: format is not storesep-envelope version 1")
    for name in ("axes_json", "max_risk", "confidence", "interval_method", "verdict_rule", "bins", "spec_hash",
                 "storesep_version"):
        if name not in g.attrs:
            fail(f"envelope: attribute {name} missing")
            return
    if g.attrs["spec_hash"] != f.attrs["spec_hash"]:
        fail("envelope: spec_hash is not the study's")
    if not (0 < g.attrs["max_risk"] < 1 and 0 < g.attrs["confidence"] < 1):
        fail("envelope: max_risk and confidence must lie in (0, 1)")
    if g.attrs["verdict_rule"] not in ("monte_carlo", "deterministic"):
        fail(f"envelope: verdict_rule {g.attrs['verdict_rule']!r}")
    if "cell" not in g or not h5py.h5ds.is_scale(g["cell"].id):
        fail("/envelope/cell is not a dimension scale")
        return
    m = len(g["cell"])
    if not np.array_equal(g["cell"][:], np.arange(m)):
        fail("/envelope/cell is not 0..n_cell-1")
    cells = {k: check_column(f, "envelope/" + k, kind, units, m, "cell") for k, kind, units in ENVELOPE_CELL_DATASETS}
    if any(v is None for v in cells.values()):
        return
    runs, failed, unsafe = cells["runs"], cells["failed"], cells["unsafe"]
    if runs.sum() != n:
        fail(f"envelope: the cells hold {runs.sum()} runs, the study {n}")
    if np.any(failed < 0) or np.any(unsafe < 0) or np.any(failed + unsafe > runs):
        fail("envelope: failed + unsafe must lie in [0, runs]")
    lo, hi = cells["unsafe_ci_lo"], cells["unsafe_ci_hi"]
    if np.any(lo < 0) or np.any(hi > 1) or np.any(lo > hi):
        fail("envelope: the unsafe interval must satisfy 0 <= lo <= hi <= 1")
    if not set(cells["verdict"]) <= {"safe", "unsafe", "undetermined"}:
        fail(f"envelope: unknown verdicts {set(cells['verdict'])}")
    if np.any((cells["verdict"] == "safe") & (failed > 0)):
        fail("envelope: a cell with failed runs is never safe")
    worst, miss = cells["min_miss_run"], f["runs/miss_distance_m"][:]
    for c in range(m):
        if worst[c] >= n or worst[c] < -1:
            fail(f"envelope: min_miss_run {worst[c]} out of range")
        elif worst[c] >= 0 and miss[worst[c]] != cells["min_miss_distance_m"][c]:
            fail(f"envelope: cell {c}: min_miss_distance_m is not run {worst[c]}'s miss distance")
    axes = json.loads(g.attrs["axes_json"])
    for axis in axes:
        path = "envelope/inputs/" + axis
        if path not in f:
            fail(f"missing dataset {path}")
            continue
        d = f[path]
        if d.attrs.get("binned") == 1:
            edges_path = "envelope/bin_edges/" + axis
            if d.shape != (m, 2) or edges_path not in f:
                fail(f"{path}: a binned axis is (n_cell, 2) with {edges_path}")
                continue
            edges = f[edges_path][:]
            if np.any(np.diff(edges) <= 0):
                fail(f"{edges_path}: not increasing")
            bounds = d[:]
            for lo_hi in bounds:
                at = np.searchsorted(edges, lo_hi[0])
                if at + 1 >= len(edges) or edges[at] != lo_hi[0] or edges[at + 1] != lo_hi[1]:
                    fail(f"{path}: {lo_hi} is not a bin of {edges_path}")
                    break
        else:
            kind = "string" if h5py.check_string_dtype(d.dtype) else "float64"
            check_column(f, path, kind, None, m, "cell")
    document = json.loads(g["json"][()].decode() if isinstance(g["json"][()], bytes) else g["json"][()])
    if document.get("axes") != axes or len(document.get("cells", [])) != m:
        fail("envelope/json: its axes and cells are not the group's")
    if "boundary" in g:
        check_envelope_boundary(f, axes, document)
    if "sensitivity" in g:
        check_envelope_sensitivity(f, n, document)


REFINEMENT_ATTRIBUTES = ("round", "axis", "unit", "tolerance", "tolerance_rule", "max_risk", "max_runs_rule",
                         "spec_json", "spec_hash", "first_run", "run_count", "first_sweep_point", "sweep_points",
                         "storesep_version", "instruction_set", "build_flags", "boundary_before_json",
                         "boundary_after_json")


def check_refinements(f, n):
    """/refinements (hdf5_layout.md): rounds 1..N, each a zip study of its own whose runs continue
    the file's run ids, run = sweep_point x samples + sample, with its inputs the spec's values."""
    g = f["refinements"]
    rounds = int(g.attrs.get("rounds", 0))
    names = [f"round_{k}" for k in range(1, rounds + 1)]
    if rounds < 1 or sorted(g.keys()) != sorted(names):
        fail(f"refinements: rounds = {rounds} but groups {sorted(g.keys())}")
        return
    end = None
    for k, name in enumerate(names, start=1):
        r = g[name]
        missing = [a for a in REFINEMENT_ATTRIBUTES if a not in r.attrs]
        if missing:
            fail(f"refinements/{name}: attributes {missing} missing")
            continue
        first, count = int(r.attrs["first_run"]), int(r.attrs["run_count"])
        if int(r.attrs["round"]) != k or (end is not None and first != end) or count < 1:
            fail(f"refinements/{name}: round {r.attrs['round']}, runs {first}+{count} do not follow round {k - 1}")
        end = first + count
        spec = json.loads(r.attrs["spec_json"])
        samples = spec.get("monte_carlo", {}).get("samples", 1)
        axes = spec.get("sweep", {}).get("axes", [])
        if spec.get("sweep", {}).get("design") != "zip" or not axes:
            fail(f"refinements/{name}: spec_json's sweep is not a zip design")
            continue
        points = len(axes[0]["values"])
        if (first % samples or count != points * samples or int(r.attrs["sweep_points"]) != points
                or int(r.attrs["first_sweep_point"]) * samples != first):
            fail(f"refinements/{name}: {count} runs from {first} are not {points} points x {samples} samples")
            continue
        if len(str(r.attrs["spec_hash"])) != 16:
            fail(f"refinements/{name}: spec_hash is not 16 hex digits")
        if r.attrs["axis"] not in f["inputs"] or f["inputs/" + r.attrs["axis"]].attrs["source"] != "sweep":
            fail(f"refinements/{name}: axis {r.attrs['axis']!r} is not a sweep input")
        for attribute in ("boundary_before_json", "boundary_after_json"):
            if not isinstance(json.loads(r.attrs[attribute]), list):
                fail(f"refinements/{name}: {attribute} is not a JSON array")
        if end > n:
            fail(f"refinements/{name}: runs up to {end - 1}, the file has {n}")
            continue
        ids = np.arange(first, end)
        if (not np.array_equal(f["runs/sweep_point"][first:end], ids // samples)
                or not np.array_equal(f["runs/sample"][first:end], ids % samples)):
            fail(f"refinements/{name}: sweep_point/sample of its runs break run = sweep_point x samples + sample")
        for axis in axes:
            column = axis.get("parameter") or axis.get("name") or axis["pointer"][1:].replace("/", ".")
            stored = f["inputs/" + column][first:end]
            expected = np.repeat(np.array(axis["values"]), samples)
            if stored.dtype.kind == "O":
                stored = np.array([v.decode() if isinstance(v, bytes) else v for v in stored])
            if not np.array_equal(stored, expected):
                fail(f"refinements/{name}: inputs/{column} of its runs are not its spec's values")
    if end != n:
        fail(f"refinements: the last round ends at run {end}, the file has {n} runs")


def main():
    arguments = sys.argv[1:]
    schema = load_schema(storesep_program(arguments))
    if "--storesep" in arguments:
        at = arguments.index("--storesep")
        del arguments[at:at + 2]
    runs_table = {row["name"]: (row["type"], row["unit"]) for row in schema["runs"]}
    statuses = {row["name"] for row in schema["statuses"]}
    finished = {row["name"] for row in schema["statuses"] if row["finished"]}
    f = h5py.File(arguments[0], "r")
    spec = json.load(open(arguments[1])) if len(arguments) > 1 else None
    for name in schema["root_attributes"]:
        if name not in f.attrs:
            fail(f"root attribute {name} missing")
    if f.attrs.get("format") != schema["format"] or f.attrs.get("format_version") != schema["format_version"]:
        fail(f"format is not {schema['format']} version {schema['format_version']}")
    json.loads(f.attrs["spec_json"])
    json.loads(f.attrs["base_config_json"])
    json.loads(f.attrs["criteria_json"])
    n = int(f.attrs["run_count"])
    for scale in ("run", "time", "flow"):
        if scale not in f or not h5py.h5ds.is_scale(f[scale].id):
            fail(f"/{scale} is not a dimension scale")
    # A shard file (/shard) or a partial merge (/merge complete = 0) holds some of the study's runs:
    # /run their study ids, ascending; /flow the study flow indices /runs/flow_index refers to.
    subset = "shard" in f or ("merge" in f and int(f["merge"].attrs["complete"]) == 0)
    runs_scale = f["run"][:]
    if subset:
        study_runs = int((f["shard"] if "shard" in f else f["merge"]).attrs["study_run_count"])
        if len(runs_scale) != n or np.any(np.diff(runs_scale) <= 0) or (n and (runs_scale[0] < 0 or runs_scale[-1] >= study_runs)):
            fail("/run of a shard must hold ascending study run ids")
    elif not np.array_equal(runs_scale, np.arange(n)):
        fail("/run is not 0..n_run-1")
    t = f["time"][:]
    dt = float(f.attrs["output_interval_s"])
    if not np.allclose(t, np.arange(len(t)) * dt, rtol=0, atol=1e-12):
        fail("/time is not k * output_interval_s")
    columns = {k: check_column(f, "runs/" + k, kind, units, n, "run") for k, (kind, units) in runs_table.items()}
    for name in f["runs"].keys():
        if name not in runs_table:
            fail(f"runs/{name}: not a field of the schema")
    n_flow = len(f["flow"][:])
    for row in schema["flows"]:
        check_column(f, "flows/" + row["name"], row["type"], row["unit"], n_flow, "flow")
    status = columns["status"]
    if status is not None and not set(status) <= statuses:
        fail(f"unknown statuses {set(status) - statuses}")
    # Verdicts: never safe for a run that did not finish (undetermined, always); safe or unsafe
    # or empty (nothing to clear) for finished runs. A miss distance with its component, and a
    # collision component exactly for the runs whose status is collision.
    verdict, miss, component = columns["verdict"], columns["miss_distance_m"], columns["miss_component"]
    if verdict is not None and status is not None:
        done = np.isin(status, sorted(finished))
        if not set(verdict) <= set(schema["verdicts"]):
            fail(f"unknown verdicts {set(verdict) - set(schema['verdicts'])}")
        if np.any(verdict[~done] != "undetermined"):
            fail("a run that did not finish must have the verdict undetermined")
        if np.any(verdict[done] == "undetermined"):
            fail("a finished run's verdict is safe, unsafe or empty, never undetermined")
        failed_first = columns["first_failed_criterion"]
        if failed_first is not None and np.any((verdict == "unsafe") != (failed_first != "")):
            fail("first_failed_criterion must be set exactly for unsafe runs")
        collided = columns["collision_component"] != ""
        if np.any(collided != (status == "collision")):
            fail("collision_component must be set exactly for runs with status collision")
    if miss is not None and component is not None and np.any(np.isnan(miss) != (component == "")):
        fail("miss_distance_m and miss_component must be set together")
    flow_index = columns["flow_index"]
    if flow_index is not None and subset:
        if not set(flow_index[flow_index >= 0].tolist()) <= set(f["flow"][:].tolist()):
            fail("flow_index of a shard must be one of its /flow scale's study flow indices")
    elif flow_index is not None and (flow_index.min() < -1 or flow_index.max() >= n_flow):
        fail("flow_index out of range")
    # Inputs: one column per axis and dispersion of the spec.
    inputs = f["inputs"]
    for name, d in inputs.items():
        kind = "string" if h5py.check_string_dtype(d.dtype) else "float64"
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
        sampling = inputs.attrs.get("monte_carlo_sampling", "independent")
        if isinstance(sampling, bytes):
            sampling = sampling.decode()
        if sampling != spec.get("monte_carlo", {}).get("sampling", "independent"):
            fail(f"inputs: attribute monte_carlo_sampling {sampling!r} is not the spec's sampling")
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
        units = {c["name"]: c["unit"] for c in schema["history_channels"]}
        if "units" not in d.attrs:
            fail(f"{path}: no units attribute")
        elif name in units and d.attrs["units"] != units[name]:
            fail(f"{path}: units {d.attrs['units']!r}, the channel's are {units[name]!r}")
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
            if status[run] in finished and valid[run] > 0 and np.isnan(row[0]):
                fail(f"{path}: run {run} has no first sample")
                break
    if "envelope" in f:
        check_envelope(f, n)
    if "refinements" in f:
        check_refinements(f, n)
    for line in problems:
        print("FAIL:", line)
    print(f"{arguments[0]}: {n} runs, {len(t)} times, {len(f['history'])} channels, {n_flow} flows; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
