"""Faults around the completion log: a full disk at the final HDF5 write (mode `final-write`) and
under the log while the runs go on (mode `during-runs`), and a damaged record size (mode
`record-size`).

final-write: the output folder is a small tmpfs with room for the study's complete log but not for
  the results file as well, so H5Fcreate succeeds and a later HDF5 write fails with ENOSPC. The
  sweep must exit 1 with one message of its own (no HDF5 diagnostic stack, no signal at exit: main
  printed 19 stacks and died with SIGSEGV in HDF5's shutdown), keep the log, leave no partial
  OUT.h5.tmp, and a later sweep with space again must finish the file. Needs root for the mount;
  prints "SKIPPED: ..." and exits 77 without it.
during-runs: the completion log's writes fail with EFBIG (RLIMIT_FSIZE, SIGXFSZ ignored) after a
  few dozen of 200 runs. The sweep must stop its workers at once (its wall time a small part of an
  uninterrupted sweep's: main computed every run and then exited 2), exit 1 naming the log and
  the reason, keep what is logged, and a resume without the limit must give a file equal to an
  uninterrupted one.
record-size: the last record of a half-done study's log claims a 15 GiB payload. The resume must
  treat it as the end of the valid log, like a torn record, without allocating it (it runs under a
  4 GiB address-space limit: main allocated the claimed size and died of bad_alloc), and finish
  with a file equal to an uninterrupted one. Prints "SKIPPED: ..." and exits 77 if storesep cannot
  start under that limit (a sanitizer build reserves terabytes of shadow memory).

  check_log_faults.py MODE STORESEP CONFIG SCRATCH_DIR
"""
import json
import os
import resource
import shutil
import signal
import struct
import subprocess
import sys
import time

import h5py
import numpy as np

# Instrumented builds (tools/test.sh --sanitize) run several times slower.
TIME_SCALE = float(os.environ.get("STORESEP_TEST_TIMEOUT_SCALE", "1"))

SKIP = 77
RUN_RECORD, FLOW_RECORD = 0x52554E5245434F52, 0x464C4F575245434F  # "RUNRECOR", "FLOWRECO"
mode, storesep, config, scratch = sys.argv[1:5]
mounted = []


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def write_spec(path, samples):
    # One flow, a Monte Carlo study of `samples` runs of 0.3 s each: cheap runs, a log of some kB each.
    spec = {
        "name": "full disk",
        "base": {"config": os.path.abspath(config), "overrides": {"/trajectory/end_time_s": 0.3}},
        "monte_carlo": {
            "samples": samples,
            "seed": 14,
            "dispersions": [{"parameter": "ejection_velocity", "normal": {"mean": 10.0, "stddev": 0.5}}],
        },
        "outputs": {"output_interval_s": 0.01, "channels": ["dxi_m", "dzeta_m", "dtheta_deg", "dpsi_deg"]},
    }
    with open(path, "w") as handle:
        json.dump(spec, handle)


def sweep(spec, output, threads=2, preexec_fn=None):
    started = time.monotonic()
    done = subprocess.run([storesep, "sweep", spec, "-o", output, "--threads", str(threads)],
                          capture_output=True, text=True, timeout=600 * TIME_SCALE, preexec_fn=preexec_fn)
    return done, time.monotonic() - started


def datasets(path, group):
    with h5py.File(path, "r") as f:
        return {name: f[group][name][()] for name in f[group]}


def same_values(a, b):
    if a.dtype.kind == "f":
        return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
    return a.shape == b.shape and bool(np.all(a == b))


def expect_equal_files(path, reference):
    for group in ("runs", "history"):
        got, want = datasets(path, group), datasets(reference, group)
        if sorted(got) != sorted(want):
            fail(f"/{group} of {path} has datasets {sorted(got)}, the uninterrupted file {sorted(want)}")
        for name in want:
            if not same_values(got[name], want[name]):
                fail(f"/{group}/{name} of the resumed file differs from the uninterrupted one")


def expect_one_message(done, what):
    if done.returncode != 1:
        fail(f"{what}: exit {done.returncode}, expected 1 (a negative code is a signal):\n{done.stderr}")
    if "HDF5-DIAG" in done.stderr:
        fail(f"{what}: HDF5's error stack reached stderr:\n{done.stderr}")
    messages = [line for line in done.stderr.splitlines() if line.startswith("storesep sweep:")]
    if len(messages) != 1:
        fail(f"{what}: expected one message of storesep's own, got:\n{done.stderr}")
    return messages[0]


def staged_complete_log(name):
    """A 64-run study swept uninterrupted to reference.h5, and swept again to NAME.h5 with a
    directory where NAME.h5.tmp goes, so that every run is logged in NAME.h5.log and the final write
    fails. Returns the spec, the reference file and NAME.h5 (absent; its log complete)."""
    spec = os.path.join(scratch, "spec.json")
    write_spec(spec, 64)
    reference = os.path.join(scratch, "reference.h5")
    done, _ = sweep(spec, reference)
    if done.returncode != 0:
        fail(f"reference sweep: exit {done.returncode}:\n{done.stderr}")
    staged = os.path.join(scratch, name + ".h5")
    os.mkdir(staged + ".tmp")
    done, _ = sweep(spec, staged)
    os.rmdir(staged + ".tmp")
    if done.returncode != 1 or not os.path.exists(staged + ".log"):
        fail(f"staging the complete log: exit {done.returncode}:\n{done.stderr}")
    return spec, reference, staged


def final_write():
    spec, reference, staged = staged_complete_log("staged")
    log_bytes = os.path.getsize(staged + ".log")
    h5_bytes = os.path.getsize(reference)

    disk = os.path.join(scratch, "disk")
    os.makedirs(disk, exist_ok=True)
    page = 4096
    # Room for the log, the lock file and half the results file.
    size = (log_bytes + page + h5_bytes // 2) // page * page
    mount = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", disk], capture_output=True, text=True)
    if mount.returncode != 0:
        print(f"SKIPPED: cannot mount a tmpfs ({mount.stderr.strip() or 'mount failed'}); needs root")
        sys.exit(SKIP)
    mounted.append(disk)
    output = os.path.join(disk, "out.h5")
    shutil.copyfile(staged + ".log", output + ".log")

    done, _ = sweep(spec, output)
    message = expect_one_message(done, "sweep onto a full disk")
    if "No space left on device" not in message or output + ".log" not in message:
        fail(f"the message does not give the reason and the kept log:\n{message}")
    if os.path.exists(output) or os.path.exists(output + ".tmp"):
        fail("a results file or a partial OUT.h5.tmp was left on the full disk")
    if os.path.getsize(output + ".log") != log_bytes:
        fail("the completion log did not survive the failed write")

    grown = (size + 4 * h5_bytes + 16 * page) // page * page
    remount = subprocess.run(["mount", "-o", f"remount,size={grown}", disk], capture_output=True, text=True)
    if remount.returncode != 0:
        fail(f"remount with more space: {remount.stderr}")
    done, _ = sweep(spec, output)
    if done.returncode != 0 or "0 recorded now" not in done.stdout or not os.path.exists(output):
        fail(f"the sweep with space again did not finish the file (exit {done.returncode}):\n{done.stdout}\n{done.stderr}")
    expect_equal_files(output, reference)
    print(f"full disk at the final write: exit 1, one message, log kept ({log_bytes} bytes), finished after "
          f"space was freed ({size} -> {grown} bytes of tmpfs)")


def run_records(log_path):
    """Run ids of the intact run records of a completion log (results_schema/hdf5_layout.md): a
    40-byte header, then records of magic, id, payload size (little-endian uint64), payload, hash."""
    with open(log_path, "rb") as handle:
        data = handle.read()
    at, ids = 40, []
    while at + 32 <= len(data):
        magic, record_id, size = struct.unpack_from("<QQQ", data, at)
        if magic not in (RUN_RECORD, FLOW_RECORD) or at + 32 + size > len(data):
            break
        if magic == RUN_RECORD:
            ids.append(record_id)
        at += 32 + size
    return ids


def limit_file_size(limit_bytes):
    def apply():
        # An ignored SIGXFSZ stays ignored across exec: the write fails with EFBIG instead of killing.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return apply


def during_runs():
    spec = os.path.join(scratch, "spec.json")
    runs = 200
    write_spec(spec, runs)
    reference = os.path.join(scratch, "reference.h5")
    done, whole_s = sweep(spec, reference)
    if done.returncode != 0:
        fail(f"reference sweep: exit {done.returncode}:\n{done.stderr}")

    output = os.path.join(scratch, "limited.h5")
    done, failed_s = sweep(spec, output, preexec_fn=limit_file_size(64 << 10))
    message = expect_one_message(done, "sweep whose log cannot grow")
    if output + ".log" not in message or "File too large" not in message:
        fail(f"the message does not name the log and the reason:\n{message}")
    logged = len(run_records(output + ".log"))
    if not 0 < logged < runs // 4:
        fail(f"{logged} of {runs} runs logged before the limit, expected a few dozen")
    # Every run after the failure would be lost: the workers stop at once instead of computing them.
    # Workers that went on would take about the whole study's time; stopped ones take the start-up
    # (plan, flow and lattice builds, a fixed cost) plus under a quarter of the runs, so half the
    # whole study's time separates the two even where runs are cheap next to the start-up.
    if failed_s > 0.5 * whole_s:
        fail(f"the failed sweep took {failed_s:.1f} s, the whole study {whole_s:.1f} s: the workers went on")
    if f"{logged} of {runs} runs are logged" not in message:
        fail(f"the message does not say how many runs are kept:\n{message}")

    done, _ = sweep(spec, output)
    if done.returncode != 0 or f"{logged} resumed from the log" not in done.stdout:
        fail(f"the resume without the limit: exit {done.returncode}:\n{done.stdout}\n{done.stderr}")
    expect_equal_files(output, reference)
    print(f"log write failure during runs: stopped after {logged} of {runs} runs logged in {failed_s:.1f} s "
          f"(whole study {whole_s:.1f} s), exit 1, resumed to a file equal to the uninterrupted one")


def limit_address_space(limit_bytes):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))
    return apply


def record_size():
    spec, reference, output = staged_complete_log("damaged")

    # Keep the records up to the 20th run's, then a record header claiming 15 GiB and some bytes.
    with open(output + ".log", "rb") as handle:
        data = handle.read()
    at, kept = 40, 0
    while kept < 20:
        magic, _, size = struct.unpack_from("<QQQ", data, at)
        kept += magic == RUN_RECORD
        at += 32 + size
    kept_ids = set(run_records(output + ".log")[:20])
    missing = next(i for i in range(64) if i not in kept_ids)
    with open(output + ".log", "wb") as handle:
        handle.write(data[:at])
        handle.write(struct.pack("<QQQ", RUN_RECORD, missing, 15 << 30))
        handle.write(b"\x5a" * 4096)

    limit = limit_address_space(4 << 30)
    probe = subprocess.run([storesep, "--version"], capture_output=True, text=True, preexec_fn=limit)
    if probe.returncode != 0:
        print(f"SKIPPED: storesep does not start under a 4 GiB address-space limit (exit {probe.returncode}): "
              f"{probe.stderr.strip()[:200]}")
        sys.exit(SKIP)
    done, _ = sweep(spec, output, preexec_fn=limit)
    if done.returncode != 0 or "20 resumed from the log, 44 recorded now" not in done.stdout:
        fail(f"the resume of a log with a 15 GiB size field: exit {done.returncode}:\n{done.stdout}\n{done.stderr}")
    expect_equal_files(output, reference)
    print("a record claiming 15 GiB ended the valid log; resumed under a 4 GiB limit to a file equal to the "
          "uninterrupted one")


shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
try:
    if mode == "final-write":
        final_write()
    elif mode == "during-runs":
        during_runs()
    elif mode == "record-size":
        record_size()
    else:
        fail(f"unknown mode {mode}")
finally:
    for disk in mounted:
        subprocess.run(["umount", disk], check=False)
