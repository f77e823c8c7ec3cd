#!/usr/bin/python3
"""A single-node Slurm cluster on this machine, started and stopped by a test (issue 18).

Debian's `munge` and `slurm-wlm` (tools/setup.sh installs them). Everything the daemons write lives
under one work directory, so nothing system-wide is read or changed:
  munge/    key (made here with mungekey), socket, pid, seed; munged runs in the foreground (-F)
  etc/      slurm.conf: this host as the only node with the CPUs and memory `slurmd -C` reports,
            proctrack/linuxproc and task/none (no cgroups), no accounting, auth/munge over the
            socket above, a free port pair on 127.0.0.1
  state/ spool/ log/   slurmctld's state, slurmd's spool, the daemons' logs and pid files
slurmctld and slurmd run in the foreground (-D) as children of this process. SLURM_CONF in
`env()` points the client commands (sbatch, squeue, scontrol) at the generated slurm.conf.

    with SlurmCluster(work_dir) as cluster:   # raises Unavailable when it cannot start
        job = cluster.sbatch(["--wrap", "hostname"])
        cluster.wait_for_jobs([job], timeout_s=60)

Stopping (also on exceptions, SIGTERM from CTest's timeout and Ctrl-C): cancel the cluster's jobs,
wait for them to leave, then each daemon by its pid: SIGTERM, wait, SIGKILL after a grace period.
Job processes are not our children (slurmstepd detaches); any still alive after that are found by
their SLURM_CONF (ours) and killed by pid too.

Standalone, for trying things by hand:
    slurm_cluster.py WORK_DIR [COMMAND ...]   start, run COMMAND with SLURM_CONF set (default:
                                              sinfo), stop; exit 77 when the cluster cannot start
"""
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

SKIP = 77  # CTest SKIP_RETURN_CODE of the cluster tests
TIME_SCALE = float(os.environ.get("STORESEP_TEST_TIMEOUT_SCALE", "1"))
STOP_GRACE_S = 10.0
DAEMONS = ("munged", "mungekey", "slurmctld", "slurmd")
CLIENTS = ("munge", "unmunge", "sbatch", "squeue", "scontrol", "scancel", "sinfo")


class Unavailable(Exception):
    """The cluster cannot run here (not root, a program missing, a daemon that does not come up)."""


class JobFailed(Exception):
    pass


def _free_ports(count):
    """Ports the kernel hands out for binding now; held together so they differ."""
    sockets = []
    try:
        for _ in range(count):
            s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            s.bind(("127.0.0.1", 0))
            sockets.append(s)
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def _node_line():
    """`slurmd -C` prints this host as slurm.conf would describe it (NodeName=... CPUs=... RealMemory=...)."""
    result = subprocess.run(["slurmd", "-C"], capture_output=True, text=True, timeout=30)
    for line in result.stdout.splitlines():
        if line.startswith("NodeName="):
            return line.strip()
    raise Unavailable(f"`slurmd -C` printed no NodeName line: {result.stdout}{result.stderr}")


def _tail(path, lines=40):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError as error:
        return f"({path}: {error})"


class SlurmCluster:
    def __init__(self, work_dir, start_timeout_s=60.0):
        self.work_dir = os.path.abspath(work_dir)
        self.start_timeout_s = start_timeout_s * TIME_SCALE
        self.conf = os.path.join(self.work_dir, "etc", "slurm.conf")
        self.munge_socket = os.path.join(self.work_dir, "munge", "munge.socket")
        self.node = None
        self.cpus = None
        self._daemons = []  # (name, Popen, log path), in start order
        self._previous_handlers = {}

    # --- lifecycle -------------------------------------------------------------------------
    def __enter__(self):
        self._catch_signals()
        try:
            self.start()
        except BaseException:
            self.stop()
            self._restore_signals()
            raise
        return self

    def __exit__(self, *exc):
        try:
            self.stop()
        finally:
            self._restore_signals()
        return False

    def _catch_signals(self):
        # SIGTERM or SIGHUP (kill, a closed terminal) becomes an exception like Ctrl-C's, so the
        # finally blocks stop the daemons. (A CTest timeout ends the test's whole process tree, these
        # daemons with it: they are its children; none was left after a 15 s timeout here.)
        def handler(signum, _frame):
            raise KeyboardInterrupt(f"signal {signum}")
        for signum in (signal.SIGTERM, signal.SIGHUP):
            self._previous_handlers[signum] = signal.signal(signum, handler)

    def _restore_signals(self):
        for signum, previous in self._previous_handlers.items():
            signal.signal(signum, previous)
        self._previous_handlers.clear()

    def start(self):
        if os.geteuid() != 0:
            raise Unavailable("not root: slurmd runs jobs as their user and the config says SlurmUser=root")
        missing = [p for p in DAEMONS + CLIENTS if shutil.which(p) is None]
        if missing:
            raise Unavailable("not installed: " + ", ".join(missing) + " (Debian packages munge, slurm-wlm)")
        shutil.rmtree(self.work_dir, ignore_errors=True)
        for sub in ("munge", "etc", "state", "spool", "log"):
            os.makedirs(os.path.join(self.work_dir, sub))
        self._start_munged()
        self._write_slurm_conf()
        self._spawn("slurmctld", ["slurmctld", "-D", "-f", self.conf])
        self._spawn("slurmd", ["slurmd", "-D", "-f", self.conf, "-N", self.node])
        self._wait_until_idle()

    def _spawn(self, name, argv):
        log = os.path.join(self.work_dir, "log", f"{name}.out")
        with open(log, "w") as out:
            # Own session: a terminal's Ctrl-C reaches only this process, which stops them in order.
            process = subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                       env=self.env(), start_new_session=True)
        self._daemons.append((name, process, log))
        return process

    def _start_munged(self):
        munge_dir = os.path.join(self.work_dir, "munge")
        # munged refuses a socket directory that others cannot traverse and a readable key.
        os.chmod(munge_dir, 0o755)
        key = os.path.join(munge_dir, "munge.key")
        subprocess.run(["mungekey", "--create", "--keyfile", key], check=True, capture_output=True, timeout=30)
        os.chmod(key, 0o600)
        process = self._spawn("munged", [
            "munged", "--foreground", "--key-file", key, "--socket", self.munge_socket,
            "--pid-file", os.path.join(munge_dir, "munged.pid"),
            "--seed-file", os.path.join(munge_dir, "munged.seed"),
            "--log-file", os.path.join(munge_dir, "munged.log")])
        deadline = time.monotonic() + self.start_timeout_s
        while time.monotonic() < deadline:
            if process.poll() is not None:
                raise Unavailable(f"munged exited with {process.returncode}:\n" + _tail(self._daemons[-1][2]))
            probe = subprocess.run(f"munge -n -S {self.munge_socket} | unmunge -S {self.munge_socket}",
                                   shell=True, capture_output=True, text=True, timeout=30)
            if probe.returncode == 0:
                return
            time.sleep(0.2)
        raise Unavailable("munged did not answer on its socket:\n" + _tail(self._daemons[-1][2]))

    def _write_slurm_conf(self):
        node_line = _node_line()
        fields = dict(item.split("=", 1) for item in node_line.split() if "=" in item)
        self.node = fields["NodeName"]
        self.cpus = int(fields["CPUs"])
        ctld_port, slurmd_port = _free_ports(2)
        d = self.work_dir
        conf = f"""# Generated by tests/cluster/slurm_cluster.py: a one-node cluster for a test.
ClusterName=storesep-test
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.munge_socket}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/log/slurmctld.pid
SlurmdPidFile={d}/log/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups: processes tracked by parent pid, tasks not bound.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MailProg=/bin/true
PlugStackConfig={d}/etc/plugstack.conf
# Jobs stay visible to scontrol long enough for the test to read their final state.
MinJobAge=600
# A job whose dependency failed is cancelled instead of pending for ever.
DependencyParameters=kill_invalid_depend
{node_line.split(" UpTime")[0]} NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.conf, "w") as f:
            f.write(conf)
        with open(os.path.join(d, "etc", "plugstack.conf"), "w") as f:
            f.write("# no SPANK plugins\n")

    def _wait_until_idle(self):
        deadline = time.monotonic() + self.start_timeout_s
        state = ""
        while time.monotonic() < deadline:
            for name, process, log in self._daemons:
                if process.poll() is not None:
                    raise Unavailable(f"{name} exited with {process.returncode}:\n{_tail(log)}\n"
                                      + _tail(os.path.join(self.work_dir, "log", f"{name}.log")))
            result = self.run(["sinfo", "--noheader", "--nodes", self.node, "--format", "%T"], check=False)
            state = result.stdout.strip()
            if result.returncode == 0 and state == "idle":
                return
            time.sleep(0.5)
        raise Unavailable(f"node {self.node} not idle after {self.start_timeout_s:.0f} s (sinfo: {state!r}):\n"
                          + self.logs())

    def stop(self):
        try:
            if any(process.poll() is None for name, process, _ in self._daemons if name == "slurmctld"):
                self.run(["scancel", "--full", "--user", "root"], check=False)
                deadline = time.monotonic() + STOP_GRACE_S
                while time.monotonic() < deadline:
                    queue = self.run(["squeue", "--noheader", "--states", "all", "--format", "%i %T"], check=False)
                    if queue.returncode != 0 or not any(s in queue.stdout for s in ("RUNNING", "COMPLETING", "PENDING")):
                        break
                    time.sleep(0.5)
        except (OSError, subprocess.SubprocessError):
            pass
        # slurmd first (it owns the job steps), munged last (the others authenticate through it).
        for name, process, _ in reversed(self._daemons):
            self._stop_process(process)
        self._kill_leftover_job_processes()
        self._daemons.clear()

    @staticmethod
    def _stop_process(process):
        if process.poll() is not None:
            return
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=STOP_GRACE_S)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()

    def _kill_leftover_job_processes(self):
        """Job processes carry our SLURM_CONF in their environment; none should outlive the cluster."""
        marker = f"SLURM_CONF={self.conf}".encode()
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) == os.getpid():
                continue
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    if marker in f.read().split(b"\0"):
                        os.kill(int(entry), signal.SIGKILL)
            except (OSError, ProcessLookupError):
                pass

    # --- clients -----------------------------------------------------------------------------
    def env(self, extra=None):
        env = dict(os.environ)
        env["SLURM_CONF"] = self.conf
        # Settings of a surrounding Slurm job must not leak into this cluster's clients.
        for key in list(env):
            if key.startswith(("SLURM_", "SBATCH_", "SALLOC_", "SRUN_")) and key != "SLURM_CONF":
                del env[key]
        env.update(extra or {})
        return env

    def run(self, argv, check=True, **kwargs):
        result = subprocess.run(argv, capture_output=True, text=True, env=self.env(kwargs.pop("env", None)),
                                timeout=kwargs.pop("timeout", 60), **kwargs)
        if check and result.returncode != 0:
            raise RuntimeError(f"{' '.join(argv)} exited with {result.returncode}:\n{result.stdout}{result.stderr}")
        return result

    def sbatch(self, args, **kwargs):
        """Submits a job (`sbatch --parsable ARGS`) and returns its id."""
        result = self.run(["sbatch", "--parsable"] + list(args), **kwargs)
        return result.stdout.strip().split(";")[0]

    def job_states(self, job_id):
        """{job id (array tasks as 12_1): (state, exit code)} from `scontrol show job`; a job whose
        dependency can never be satisfied is reported as DEPENDENCY_NEVER_SATISFIED."""
        result = self.run(["scontrol", "--oneliner", "show", "job", job_id], check=False)
        states = {}
        for line in result.stdout.splitlines():
            fields = dict(item.split("=", 1) for item in line.split() if "=" in item)
            if "JobId" not in fields:
                continue
            name = fields["JobId"]
            if fields.get("ArrayTaskId") and fields.get("ArrayJobId"):
                name = f"{fields['ArrayJobId']}_{fields['ArrayTaskId']}"
            state = fields.get("JobState", "?")
            if state == "PENDING" and fields.get("Reason") == "DependencyNeverSatisfied":
                state = "DEPENDENCY_NEVER_SATISFIED"
            states[name] = (state, fields.get("ExitCode", "?"))
        return states

    def wait_for_jobs(self, job_ids, timeout_s):
        """Waits until every job (and array task) of job_ids has ended; returns their states.
        Raises JobFailed when one ended in a state other than COMPLETED, TimeoutError after timeout_s."""
        deadline = time.monotonic() + timeout_s * TIME_SCALE
        final = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL",
                 "DEADLINE", "PREEMPTED", "DEPENDENCY_NEVER_SATISFIED"}
        while True:
            states = {}
            for job_id in job_ids:
                states.update(self.job_states(job_id))
            pending_array = any("[" in name for name in states)  # tasks not yet split off
            done = states and not pending_array and all(
                state in final for state, _ in states.values())
            if done:
                bad = {k: v for k, v in states.items() if v[0] != "COMPLETED"}
                if bad:
                    raise JobFailed(f"jobs did not complete: {bad}\n" + self.logs())
                return states
            for name, process, log in self._daemons:
                if process.poll() is not None:
                    raise JobFailed(f"{name} exited with {process.returncode} while jobs ran:\n{_tail(log)}")
            if time.monotonic() > deadline:
                raise TimeoutError(f"jobs {job_ids} not done after {timeout_s * TIME_SCALE:.0f} s: {states}\n"
                                   + self.logs())
            time.sleep(0.5)

    def logs(self):
        parts = []
        for name in ("slurmctld", "slurmd"):
            parts.append(f"--- {name}.log (tail) ---\n" + _tail(os.path.join(self.work_dir, "log", f"{name}.log")))
        return "\n".join(parts)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    command = argv[2:] or ["sinfo"]
    try:
        with SlurmCluster(argv[1]) as cluster:
            return subprocess.run(command, env=cluster.env()).returncode
    except Unavailable as reason:
        print(f"SKIPPED: Slurm cluster cannot start here: {reason}")
        return SKIP


if __name__ == "__main__":
    sys.exit(main(sys.argv))
