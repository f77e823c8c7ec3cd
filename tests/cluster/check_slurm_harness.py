#!/usr/bin/python3
"""The single-node Slurm cluster of slurm_cluster.py runs jobs the way the study scripts need, with
no storesep involved (so a failure here is the cluster's, not the sweep's):
- `sbatch --wrap hostname` completes and prints this host's name;
- a 2-task array sees SLURM_ARRAY_TASK_ID/_MIN/_STEP/_COUNT = (1|2, 1, 1, 2), and a job submitted
  with --dependency=afterok on it starts only after both tasks ended (it finds both tasks' files);
- a failing job is reported as failed by wait_for_jobs (so a failing shard cannot pass), and the
  job depending on it with afterok never runs;
- after the cluster stopped, none of its daemons' pids is alive and no process carries its SLURM_CONF.
Exit 77 (CTest SKIP_RETURN_CODE) with the reason where the cluster cannot start.

  check_slurm_harness.py SCRATCH_DIR
"""
import os
import socket
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from slurm_cluster import SKIP, JobFailed, SlurmCluster, Unavailable  # noqa: E402

scratch = os.path.abspath(sys.argv[1])
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def read(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError as error:
        return f"({error})"


def pid_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True  # stop() reaps its daemons (Popen.wait), so not even a zombie should be left


jobs_dir = os.path.join(scratch, "jobs")
try:
    with SlurmCluster(os.path.join(scratch, "cluster")) as cluster:
        os.makedirs(jobs_dir, exist_ok=True)
        daemon_pids = [process.pid for _, process, _ in cluster._daemons]
        common = ["--chdir", jobs_dir, "--cpus-per-task", "1"]

        job = cluster.sbatch(common + ["--output", "hostname.out", "--wrap", "hostname"])
        cluster.wait_for_jobs([job], timeout_s=60)
        check(read(os.path.join(jobs_dir, "hostname.out")).strip() == socket.gethostname(),
              f"`sbatch --wrap hostname` printed {read(os.path.join(jobs_dir, 'hostname.out'))!r}, "
              f"expected {socket.gethostname()!r}")

        array = cluster.sbatch(common + ["--array", "1-2", "--output", "task-%a.out", "--wrap",
                                         "echo $SLURM_ARRAY_TASK_ID $SLURM_ARRAY_TASK_MIN $SLURM_ARRAY_TASK_STEP "
                                         "$SLURM_ARRAY_TASK_COUNT > env-$SLURM_ARRAY_TASK_ID.txt; sleep 1"])
        after = cluster.sbatch(common + ["--dependency", f"afterok:{array}", "--output", "after.out", "--wrap",
                                         "cat env-1.txt env-2.txt"])
        states = cluster.wait_for_jobs([array, after], timeout_s=90)
        check(len(states) == 3, f"expected 2 array tasks and the dependent job, scontrol shows {states}")
        for task in (1, 2):
            env_line = read(os.path.join(jobs_dir, f"env-{task}.txt")).split()
            check(env_line == [str(task), "1", "1", "2"],
                  f"array task {task}: SLURM_ARRAY_TASK_ID/MIN/STEP/COUNT = {env_line}, expected {task} 1 1 2")
        check(read(os.path.join(jobs_dir, "after.out")).split() == ["1", "1", "1", "2", "2", "1", "1", "2"],
              f"the afterok job did not see both tasks' files: {read(os.path.join(jobs_dir, 'after.out'))!r}")

        failing = cluster.sbatch(common + ["--output", "false.out", "--wrap", "false"])
        never = cluster.sbatch(common + ["--dependency", f"afterok:{failing}", "--output", "never.out", "--wrap",
                                         "touch never-ran"])
        try:
            cluster.wait_for_jobs([failing, never], timeout_s=60)
            check(False, "wait_for_jobs accepted a job that ran `false`")
        except JobFailed as error:
            check("FAILED" in str(error), f"the failing job was not reported FAILED: {error}")
        check(not os.path.exists(os.path.join(jobs_dir, "never-ran")), "a job ran after its afterok dependency failed")
    check(not [pid for pid in daemon_pids if pid_alive(pid)], f"daemons still alive after stop: {daemon_pids}")
    marker = f"SLURM_CONF={cluster.conf}".encode()
    leftovers = []
    for entry in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{entry}/environ", "rb") as f:
                if marker in f.read().split(b"\0") and int(entry) != os.getpid():
                    leftovers.append(int(entry))
        except OSError:
            pass
    check(not leftovers, f"processes of the cluster's jobs still alive: {leftovers}")
except Unavailable as reason:
    print(f"SKIPPED: the single-node Slurm cluster cannot start here: {reason}")
    sys.exit(SKIP)

for failure in failures:
    print("FAIL:", failure)
print(f"slurm cluster harness: {len(failures)} failures")
sys.exit(1 if failures else 0)
