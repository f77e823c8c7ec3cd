"""A study run as shards and merged equals a single machine's `--threads 2` sweep value for value
(issue 18): every dataset and attribute outside /merge (and /shard, which only shard files have),
dtypes, NaN where NaN, root attributes.

  check_shard_merge.py mpi STORESEP SPEC SCRATCH_DIR
      mpirun --oversubscribe --allow-run-as-root -np 2 storesep sweep SPEC -o X.h5 (the ranks find
      their shard in OMPI_COMM_WORLD_RANK/SIZE), storesep merge, compare. Exit 77 (skipped, with the
      reason) when mpirun is not installed.
  check_shard_merge.py local STORESEP SPEC SCRATCH_DIR
      three shards from a Slurm job array's variables (task ids 3, 5, 7: SLURM_ARRAY_TASK_MIN 3,
      SLURM_ARRAY_TASK_STEP 2), merged and compared; merge exits 2 with a shard missing and 3 with
      --allow-partial; `storesep status` of all shards exits 0, of one or of the partial file 3.
  check_shard_merge.py compare A.h5 B.h5
      only the comparison (for other drivers, e.g. the Slurm test).
"""
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

SKIP = 77
PARTITION_GROUPS = ("merge", "shard")
SCALE_ATTRIBUTES = {"DIMENSION_LIST", "REFERENCE_LIST", "CLASS", "NAME"}


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def run(command, env=None, expect=0, timeout=600):
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=timeout)
    if done.returncode != expect:
        fail(f"{' '.join(command)} exited {done.returncode}, expected {expect}:\n{done.stdout}\n{done.stderr}")
    return done


def attributes(obj):
    out = {}
    for key, value in obj.attrs.items():
        if key in SCALE_ATTRIBUTES:
            continue
        out[key] = value.decode() if isinstance(value, bytes) else value
    return out


def same_values(a, b):
    if a.dtype != b.dtype or a.shape != b.shape:
        return False
    if a.dtype.kind == "f":
        return np.array_equal(a, b, equal_nan=True)
    return np.array_equal(a, b)


def objects(f):
    found = {}

    def visit(name, obj):
        if name.split("/")[0] not in PARTITION_GROUPS:
            found[name] = obj

    f.visititems(visit)
    return found


def compare(path_a, path_b):
    """Every dataset, group and attribute of a study file outside the partition's groups."""
    with h5py.File(path_a, "r") as a, h5py.File(path_b, "r") as b:
        if attributes(a) != attributes(b):
            keys = set(attributes(a)) ^ set(attributes(b))
            differing = [k for k in attributes(a) if k in attributes(b) and attributes(a)[k] != attributes(b)[k]]
            fail(f"root attributes differ: only in one {sorted(keys)}, values {differing}")
        objects_a, objects_b = objects(a), objects(b)
        if sorted(objects_a) != sorted(objects_b):
            fail(f"objects differ: {sorted(set(objects_a) ^ set(objects_b))}")
        compared = 0
        for name, obj in objects_a.items():
            other = objects_b[name]
            if attributes(obj) != attributes(other):
                fail(f"/{name}: attributes differ: {attributes(obj)} vs {attributes(other)}")
            if isinstance(obj, h5py.Dataset):
                x, y = obj[()], other[()]
                if obj.dtype.kind == "O":
                    x, y = obj.asstr()[()], other.asstr()[()]
                    if obj.shape != other.shape or list(np.ravel(x)) != list(np.ravel(y)):
                        fail(f"/{name}: strings differ")
                elif not same_values(np.asarray(x), np.asarray(y)):
                    fail(f"/{name}: values differ ({obj.dtype} {obj.shape} vs {other.dtype} {other.shape})")
                compared += 1
                # The dimension scales attached, by name.
                for axis in range(len(obj.shape)):
                    names_a = [s.name for s in obj.dims[axis].values()] if obj.dims[axis] else []
                    names_b = [s.name for s in other.dims[axis].values()] if other.dims[axis] else []
                    if names_a != names_b:
                        fail(f"/{name}: dimension {axis} scales {names_a} vs {names_b}")
        if compared < 10:
            fail(f"only {compared} datasets compared")
        return compared


def single_sweep(storesep, spec, scratch):
    single = os.path.join(scratch, "single.h5")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "OMPI_", "PMI", "PMIX"))}
    run([storesep, "sweep", spec, "-o", single, "--threads", "2"], env=env)
    return single


def mpi(storesep, spec, scratch):
    mpirun = shutil.which("mpirun")
    if not mpirun:
        print("SKIP: mpirun is not installed (Debian: openmpi-bin; tools/setup.sh installs it)")
        sys.exit(SKIP)
    output = os.path.join(scratch, "mpi.h5")
    done = run([mpirun, "--oversubscribe", "--allow-run-as-root", "-np", "2", storesep, "sweep", spec, "-o", output],
               timeout=900)
    for k in (1, 2):
        if f"shard {k}/2 from OMPI_COMM_WORLD_RANK={k - 1}, OMPI_COMM_WORLD_SIZE=2" not in done.stderr:
            fail(f"rank {k - 1} did not say it took its shard from OMPI_COMM_WORLD_RANK/SIZE:\n{done.stderr}")
    shards = [os.path.join(scratch, f"mpi.shard-{k}-of-2.h5") for k in (1, 2)]
    for shard in shards:
        if not os.path.exists(shard):
            fail(f"{shard} was not written")
    merged = os.path.join(scratch, "merged.h5")
    run([storesep, "merge", *shards, "-o", merged])
    count = compare(merged, single_sweep(storesep, spec, scratch))
    print(f"OK: mpirun -np 2 shards merged equal a --threads 2 sweep ({count} datasets)")


def local(storesep, spec, scratch):
    output = os.path.join(scratch, "array.h5")
    base = {k: v for k, v in os.environ.items() if not k.startswith(("SLURM_", "OMPI_", "PMI", "PMIX"))}
    shards = []
    for k, task in ((1, 3), (2, 5), (3, 7)):
        env = dict(base, SLURM_ARRAY_TASK_ID=str(task), SLURM_ARRAY_TASK_MIN="3", SLURM_ARRAY_TASK_STEP="2",
                   SLURM_ARRAY_TASK_COUNT="3", SLURM_CPUS_PER_TASK="1")
        done = run([storesep, "sweep", spec, "-o", output], env=env)
        if f"shard {k}/3 from SLURM_ARRAY_TASK_ID={task}" not in done.stderr or "SLURM_CPUS_PER_TASK=1" not in done.stderr:
            fail(f"task {task} did not say where its shard and threads came from:\n{done.stderr}")
        shards.append(os.path.join(scratch, f"array.shard-{k}-of-3.h5"))
        if not os.path.exists(shards[-1]):
            fail(f"{shards[-1]} was not written")
    missing = run([storesep, "merge", shards[0], shards[2], "-o", os.path.join(scratch, "missing.h5")], expect=2)
    if "shards 2 of 3 not given" not in missing.stderr or os.path.exists(os.path.join(scratch, "missing.h5")):
        fail(f"a missing shard was not named, or a file was written:\n{missing.stderr}")
    partial = os.path.join(scratch, "partial.h5")
    run([storesep, "merge", shards[0], shards[2], "-o", partial, "--allow-partial"], expect=3)
    with h5py.File(partial, "r") as f:
        if int(f["merge"].attrs["complete"]) != 0 or not f["merge"].attrs["missing_runs"]:
            fail("the partial file does not say it is partial")
    run([storesep, "merge", shards[0], shards[1], shards[1], shards[2], "-o", os.path.join(scratch, "dup.h5")], expect=2)
    merged = os.path.join(scratch, "merged.h5")
    run([storesep, "merge", *shards, "-o", merged])
    count = compare(merged, single_sweep(storesep, spec, scratch))
    status = json.loads(run([storesep, "status", *shards, "--json"]).stdout)
    if not status["complete"] or status["missing"] != 0 or status["done"] != status["study_runs"]:
        fail(f"status of every shard: {status}")
    status = json.loads(run([storesep, "status", shards[0], "--json"], expect=3).stdout)
    if status["complete"] or status["shards_absent"] != [2, 3] or status["missing"] != status["study_runs"] - status["done"]:
        fail(f"status of one shard of three: {status}")
    status = json.loads(run([storesep, "status", partial, "--json"], expect=3).stdout)
    if status["files"][0]["state"] != "merged_partial" or status["missing"] == 0:
        fail(f"status of a partial merge: {status}")
    # The layout checker accepts a shard file, a partial merge and the merged file.
    checker = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "results_schema", "check_results_file.py")
    for path in (shards[0], partial, merged):
        run([sys.executable, checker, path, "--storesep", storesep])
    print(f"OK: three job-array shards merged equal a --threads 2 sweep ({count} datasets)")


def main():
    mode = sys.argv[1]
    if mode == "compare":
        print(f"OK: {compare(sys.argv[2], sys.argv[3])} datasets equal")
        return
    storesep, spec, scratch = sys.argv[2:5]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    {"mpi": mpi, "local": local}[mode](storesep, spec, scratch)


main()
