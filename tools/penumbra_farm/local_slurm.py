"""A private single-node Slurm on this machine, for tests and measurements: munged, slurmctld and
slurmd that live entirely in one folder (their own munge key and socket, slurm.conf, state,
spool, logs, pid files, and TCP ports the OS picks on loopback), needing no systemd and touching
nothing under /etc. Every Slurm command and job finds it through SLURM_CONF alone (env()).

    cluster = LocalSlurm(folder)
    cluster.up()                  # raises Unavailable(reason) where Slurm cannot run here
    ... subprocess.run(["sbatch", ...], env=cluster.env()) ...
    cluster.down()                # returns the processes that would not die (none, normally)

Needs root (slurmd starts jobs as their users) and Debian's slurm-wlm and munge
(ensure_installed() installs them with apt-get when missing). Lessons behind the settings:
DependencyParameters=kill_invalid_depend (the 22.05 spelling; SchedulerParameters' is ignored) so
an afterok job whose dependency failed is cancelled, not pending forever; RealMemory and CPUs no
more than `slurmd -C` reports, or the node drains; slurmstepd and job processes outlive
`scontrol shutdown` and slurmstepd ignores SIGTERM without slurmd, so down() finds them by
SLURM_CONF in /proc/*/environ and kills them.
"""
import os
import re
import shutil
import signal
import socket
import subprocess
import time

BINARIES = ("munged", "munge", "unmunge", "slurmctld", "slurmd", "sinfo", "sbatch", "squeue", "scontrol", "scancel")


class Unavailable(Exception):
    """Slurm cannot run here; the message says why."""


def ensure_installed():
    """apt-get installs slurm-wlm and munge when a binary is missing (as root); Unavailable if not."""
    if all(shutil.which(b) for b in BINARIES):
        return
    if os.geteuid() != 0:
        raise Unavailable("slurm-wlm and munge are not installed and this is not root (apt-get install slurm-wlm munge)")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for command in (["apt-get", "update", "-qq"],
                    ["apt-get", "install", "-y", "-qq", "--no-install-recommends", "slurm-wlm", "munge"]):
        p = subprocess.run(command, capture_output=True, text=True, env=env)
        if p.returncode != 0:
            raise Unavailable(f"{' '.join(command)} failed: {(p.stderr or p.stdout).strip().splitlines()[-1:]}")
    missing = [b for b in BINARIES if not shutil.which(b)]
    if missing:
        raise Unavailable(f"installed slurm-wlm and munge, but {', '.join(missing)} not on PATH")


def _free_ports(n):
    sockets = [socket.socket() for _ in range(n)]
    try:
        for s in sockets:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"  # a zombie holds no port or file
    except OSError:
        return False


def _wait_gone(pids, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pids = [p for p in pids if _alive(p)]
        if not pids:
            return []
        time.sleep(0.1)
    return [p for p in pids if _alive(p)]


class LocalSlurm:
    def __init__(self, folder, cpus=None):
        self.dir = os.path.abspath(folder)
        self.conf = os.path.join(self.dir, "slurm.conf")
        self.socket = os.path.join(self.dir, "munge", "munge.socket")
        self.cpus = cpus
        self.node = socket.gethostname().split(".")[0]  # slurmctld insists on this machine's name

    def env(self):
        return dict(os.environ, SLURM_CONF=self.conf)

    def _path(self, *parts):
        return os.path.join(self.dir, *parts)

    def _run(self, argv, **kw):
        return subprocess.run(argv, capture_output=True, text=True, env=self.env(), **kw)

    def _output(self, argv):
        """stdout of a client command, or "" when it fails or hangs (a controller going away)."""
        try:
            return self._run(argv, timeout=10).stdout
        except subprocess.TimeoutExpired:
            return ""

    def _log_tail(self, *names):
        out = []
        for n in names:
            try:
                with open(self._path("log", n), errors="replace") as f:
                    out += f.read().strip().splitlines()[-3:]
            except OSError:
                pass
        return " | ".join(out)

    def _pid(self, name):
        try:
            with open(self._path("run", f"{name}.pid")) as f:
                pid = int(f.read().strip())
            return pid if _alive(pid) else None
        except (OSError, ValueError):
            return None

    def up(self, timeout=60):
        if os.geteuid() != 0:
            raise Unavailable("needs root: slurmd must run as root to start jobs")
        missing = [b for b in BINARIES if not shutil.which(b)]
        if missing:
            raise Unavailable(f"{', '.join(missing)} not found (Debian: apt-get install slurm-wlm munge)")
        if re.search(r"\s", self.dir):
            raise Unavailable(f"the folder must not contain white space: {self.dir}")
        try:
            self._start(timeout)
        except Unavailable:
            self.down()
            raise

    def _start(self, timeout):
        for d in ("munge", "state", "spool", "log", "run"):
            os.makedirs(self._path(d), exist_ok=True)
        os.chmod(self.dir, 0o755)  # munged wants others to reach its socket's folder
        os.chmod(self._path("munge"), 0o755)
        key = self._path("munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o600)  # munged refuses a key others can read
        # --force: below a 0700 folder (a test's temporary one) munged would refuse the socket's
        # path; root clients (the Slurm daemons here) still reach it.
        p = self._run(["munged", "--force", f"--key-file={key}", f"--socket={self.socket}",
                       f"--pid-file={self._path('run', 'munged.pid')}", f"--log-file={self._path('log', 'munged.log')}",
                       f"--seed-file={self._path('munge', 'munged.seed')}"])
        if p.returncode != 0:
            raise Unavailable(f"munged did not start: {p.stderr.strip()} {self._log_tail('munged.log')}")
        for _ in range(50):
            cred = self._run(["munge", "-n", "-S", self.socket])
            if cred.returncode == 0 and self._run(["unmunge", "-S", self.socket], input=cred.stdout).returncode == 0:
                break
            time.sleep(0.1)
        else:
            raise Unavailable(f"munge credential round trip failed: {self._log_tail('munged.log')}")

        hardware = self._run(["slurmd", "-C"]).stdout
        cpus = re.search(r"\bCPUs=(\d+)", hardware)
        memory = re.search(r"\bRealMemory=(\d+)", hardware)
        if not cpus or not memory:
            raise Unavailable(f"slurmd -C did not report CPUs and memory: {hardware.strip()[:200]}")
        real_cpus = int(cpus.group(1))
        node_cpus = self.cpus or real_cpus
        controller_port, node_port = _free_ports(2)
        d = self.dir
        with open(self.conf, "w") as f:
            f.write(f"""# a private single-node cluster (tools/penumbra_farm/local_slurm.py); only SLURM_CONF points here
ClusterName=penumbra
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={controller_port}
SlurmdPort={node_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.socket}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/run/slurmctld.pid
SlurmdPidFile={d}/run/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
DependencyParameters=kill_invalid_depend
SchedulerParameters=batch_sched_delay=0
MinJobAge=600
KillWait=5
InactiveLimit=0
{"SlurmdParameters=config_overrides" if node_cpus > real_cpus else ""}
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={node_cpus} RealMemory={min(int(memory.group(1)), 1024)} State=UNKNOWN
PartitionName=farm Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
""")
        for daemon in ("slurmctld", "slurmd"):
            p = self._run([daemon])
            if p.returncode != 0:
                raise Unavailable(f"{daemon} did not start: {p.stderr.strip()} {self._log_tail(daemon + '.log')}")
        end = time.monotonic() + timeout
        while True:
            state = self._run(["sinfo", "-h", "-n", self.node, "-o", "%T"]).stdout.strip()
            if state == "idle":
                return
            if time.monotonic() > end:
                raise Unavailable(f"node {self.node} not idle after {timeout} s (state {state or 'no answer'}): "
                                  f"{self._log_tail('slurmctld.log', 'slurmd.log')}")
            time.sleep(0.2)

    def _job_processes(self):
        """slurmstepd and job processes of this cluster: SLURM_CONF=ours in their environment."""
        mine, pid = set(), os.getpid()
        while pid > 1:  # never our own ancestors (a shell may have exported SLURM_CONF)
            mine.add(pid)
            try:
                with open(f"/proc/{pid}/stat") as f:
                    pid = int(f.read().rsplit(")", 1)[1].split()[1])
            except OSError:
                break
        found = []
        marker = f"SLURM_CONF={self.conf}".encode()
        for entry in os.listdir("/proc"):
            if not entry.isdigit() or int(entry) in mine or not _alive(int(entry)):
                continue
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    environ = f.read().split(b"\0")
                with open(f"/proc/{entry}/comm") as f:
                    comm = f.read().strip()
            except OSError:
                continue
            if marker in environ and (comm in ("slurmstepd", "slurmctld", "slurmd") or
                                      any(v.startswith(b"SLURM_JOB_ID=") for v in environ)):
                found.append(int(entry))
        return found

    def down(self):
        """Stops everything of this cluster; returns the pids still alive (normally none)."""
        if not os.path.exists(self.conf):
            daemons = []
        else:
            daemons = [p for p in (self._pid("slurmctld"), self._pid("slurmd")) if p]
            if self._pid("slurmctld"):
                jobs = self._output(["squeue", "-h", "-o", "%A"]).split()
                if jobs:
                    self._output(["scancel", *sorted(set(jobs))])
                    end = time.monotonic() + 15  # KillWait=5: SIGTERM, then SIGKILL
                    while self._output(["squeue", "-h", "-t", "R,CG,S", "-o", "%A"]).strip():
                        if time.monotonic() > end:
                            break
                        time.sleep(0.2)
                self._output(["scontrol", "shutdown"])
            for pid in _wait_gone(daemons, 15):
                os.kill(pid, signal.SIGKILL)
        rest = self._job_processes()
        for sig, seconds in ((signal.SIGTERM, 3), (signal.SIGKILL, 5)):
            for pid in rest:
                try:
                    os.kill(pid, sig)
                except ProcessLookupError:
                    pass
            rest = _wait_gone(rest, seconds)
        munged = self._pid("munged")
        if munged:
            self._run(["munged", "-s", f"--socket={self.socket}"])
            for pid in _wait_gone([munged], 5):
                os.kill(pid, signal.SIGKILL)
        return [p for p in self._job_processes() + [self._pid(n) for n in ("munged", "slurmctld", "slurmd")] if p]
