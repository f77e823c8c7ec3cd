#!/usr/bin/python3
"""The bundled smoke study on a real single-node Slurm cluster (issue 18), through the scripts a
user submits (tools/slurm/submit_study.sh: study_array.sbatch as a 2-task job array, then
study_merge.sbatch with --dependency=afterok on it):
- both array tasks and the merge job complete, within a bounded time;
- each task wrote its own shard, out.shard-K-of-2.h5, holding some but not all of the runs, and
  its log names the variable it took the shard from (SLURM_ARRAY_TASK_ID=K);
- the merged out.h5 equals a single-machine `storesep sweep SPEC -o single.h5 --threads 2`
  value for value: every dataset of /runs, /inputs, /history, /flows and the dimension scales
  /run, /time, /flow (same names, dtype, shape, `units`, values; NaN where NaN), and the root
  attributes that identify the study (format, versions, spec hash, run count).
The comparison is first shown to fail on a shard against the single run, so it cannot pass by
comparing nothing. The cluster is stopped by pid whatever happens (slurm_cluster.py); exit 77
(CTest SKIP_RETURN_CODE) with the reason where it cannot start.

  check_slurm_study.py STORESEP SOURCE_DIR SCRATCH_DIR
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from slurm_cluster import SKIP, TIME_SCALE, SlurmCluster, Unavailable  # noqa: E402

program = os.path.abspath(sys.argv[1])
source_dir = os.path.abspath(sys.argv[2])
scratch = os.path.abspath(sys.argv[3])
SHARDS = 2
COMPARED_GROUPS = ("runs", "inputs", "history", "flows")
DIMENSION_SCALES = ("run", "time", "flow")
STUDY_ATTRIBUTES = ("format", "format_version", "storesep_version", "build_type", "spec_hash", "study_name",
                    "run_count", "unit_system", "output_interval_s", "spec_json", "base_config_json")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def finish():
    for failure in failures:
        print("FAIL:", failure)
    print(f"slurm study: {len(failures)} failures")
    sys.exit(1 if failures else 0)


def values(dataset):
    data = dataset[()]
    if dataset.dtype.kind == "O":
        data = dataset.asstr()[()]
    return np.asarray(data)


def same_values(a, b):
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "f":
        # Value for value: equal where numbers, NaN exactly where the other has NaN (padding).
        return bool(np.array_equal(a, b, equal_nan=True))
    return bool(np.array_equal(a, b))


def attribute(obj, name):
    value = obj.attrs.get(name)
    return value.decode() if isinstance(value, bytes) else value


def differences(expected_path, actual_path):
    """What differs between two study files in the datasets a merge must reproduce."""
    found = []
    with h5py.File(expected_path, "r") as expected, h5py.File(actual_path, "r") as actual:
        for name in STUDY_ATTRIBUTES:
            a, b = attribute(expected, name), attribute(actual, name)
            if not np.array_equal(np.asarray(a), np.asarray(b)):
                found.append(f"root attribute {name}: {b!r}, expected {a!r}")
        paths = list(DIMENSION_SCALES)
        for group in COMPARED_GROUPS:
            if group not in expected:
                found.append(f"/{group} missing from the reference {expected_path}")
                continue
            if group not in actual:
                found.append(f"/{group} missing")
                continue
            names_expected, names_actual = set(expected[group]), set(actual[group])
            if names_expected != names_actual:
                found.append(f"/{group}: datasets {sorted(names_actual)}, expected {sorted(names_expected)}")
            paths += [f"{group}/{name}" for name in sorted(names_expected & names_actual)]
        for path in paths:
            if path not in expected or path not in actual:
                found.append(f"/{path} missing from {'the reference' if path not in expected else 'the merged file'}")
                continue
            a, b = expected[path], actual[path]
            if attribute(a, "units") != attribute(b, "units"):
                found.append(f"/{path}: units {attribute(b, 'units')!r}, expected {attribute(a, 'units')!r}")
            va, vb = values(a), values(b)
            if not same_values(va, vb):
                where = ""
                if va.shape == vb.shape and va.dtype == vb.dtype:
                    unequal = np.argwhere(~((va == vb) | (np.isnan(va) & np.isnan(vb))) if va.dtype.kind == "f"
                                          else va != vb)
                    where = f", first differing index {tuple(unequal[0])}" if len(unequal) else ""
                found.append(f"/{path}: {vb.dtype}{vb.shape} differs from {va.dtype}{va.shape}{where}")
    return found


def run_count(path):
    with h5py.File(path, "r") as f:
        return f["run"].shape[0]


shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
spec = os.path.join(source_dir, "configs", "studies", "smoke_study.json")

# The single-machine reference first, so the cluster's daemons run only while they are needed.
single = os.path.join(scratch, "single", "out.h5")
os.makedirs(os.path.dirname(single))
reference = subprocess.run([program, "sweep", spec, "-o", single, "--threads", "2"], capture_output=True, text=True,
                           timeout=300 * TIME_SCALE)
if not check(reference.returncode == 0 and os.path.exists(single),
             f"single-machine sweep exited {reference.returncode}:\n{reference.stdout}{reference.stderr}"):
    finish()

jobs_dir = os.path.join(scratch, "jobs")
merged = os.path.join(jobs_dir, "out.h5")
try:
    with SlurmCluster(os.path.join(scratch, "cluster")) as cluster:
        os.makedirs(jobs_dir)
        # One CPU per task, so both tasks run at once on a 2-CPU machine.
        submit = cluster.run([os.path.join(source_dir, "tools", "slurm", "submit_study.sh"), spec, merged,
                              str(SHARDS), "--chdir", jobs_dir, "--cpus-per-task", "1"],
                             check=False, env={"STORESEP": program})
        fields = dict(item.split("=", 1) for item in submit.stdout.split() if "=" in item)
        if not check(submit.returncode == 0 and {"array_job", "merge_job"} <= set(fields),
                     f"submit_study.sh exited {submit.returncode}:\n{submit.stdout}{submit.stderr}"):
            finish()
        try:
            states = cluster.wait_for_jobs([fields["array_job"], fields["merge_job"]], timeout_s=300)
            check(len(states) == SHARDS + 1, f"expected {SHARDS} array tasks and the merge job, scontrol shows {states}")
        finally:
            job_logs = {}
            for name in sorted(n for n in os.listdir(jobs_dir) if n.endswith(".out")):
                with open(os.path.join(jobs_dir, name), errors="replace") as f:
                    job_logs[name] = f.read()
                print(f"--- {name} ---\n{job_logs[name]}", end="")
        # The sweep says which variable gave it its shard (issue 18).
        for k in range(1, SHARDS + 1):
            log = job_logs.get(f"storesep-shard-{fields['array_job']}_{k}.out", "")
            check(f"SLURM_ARRAY_TASK_ID={k}" in log, f"array task {k}'s log does not name SLURM_ARRAY_TASK_ID={k}")
except Unavailable as reason:
    print(f"SKIPPED: the single-node Slurm cluster cannot start here: {reason}")
    sys.exit(SKIP)

total = run_count(single)
check(total > SHARDS, f"the reference has {total} runs, too few to shard")
shard_counts = []
for k in range(1, SHARDS + 1):
    shard = os.path.join(jobs_dir, f"out.shard-{k}-of-{SHARDS}.h5")
    if check(os.path.exists(shard), f"array task {k} wrote no {os.path.basename(shard)}"):
        shard_counts.append(run_count(shard))
        check(0 < shard_counts[-1] < total, f"shard {k} holds {shard_counts[-1]} of {total} runs")
check(sum(shard_counts) == total, f"the shards hold {shard_counts} runs, {sum(shard_counts)} in all, expected {total}")
if check(os.path.exists(merged), "the merge job wrote no out.h5"):
    # The comparison must see a difference where there is one: a shard is not the whole study.
    shard_1 = os.path.join(jobs_dir, f"out.shard-1-of-{SHARDS}.h5")
    if os.path.exists(shard_1):
        check(differences(single, shard_1), "the comparison found no difference between shard 1 and the whole study")
    for difference in differences(single, merged):
        check(False, f"merged vs --threads 2 single-machine sweep: {difference}")
finish()
