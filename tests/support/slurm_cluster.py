"""A single-node Slurm cluster for the tests, in a temporary directory: munged with its own
key and socket, slurmctld and slurmd from Debian's slurm-wlm on private ports, the node named
after this host. Needs root (slurmd runs jobs as their user). `env` is the environment in which
sbatch, squeue and scancel (and a hotbed-server that calls them) talk to this cluster."""
import os
import shutil
import socket
import subprocess
import time


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SlurmCluster:
    def __init__(self, root, cpus=None, timeout_s=60.0):
        self.root = os.path.abspath(root)
        self.node = socket.gethostname().split(".")[0]
        self.cpus = cpus or os.cpu_count() or 1
        self.procs = []
        self.logs = []
        for d in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(self.root, d), exist_ok=True)
        # munged wants its directories owned by its user and not writable by others.
        os.chmod(self.root, 0o755)
        os.chmod(os.path.join(self.root, "munge"), 0o755)
        self.munge_socket = os.path.join(self.root, "munge", "munge.socket")
        self.conf = os.path.join(self.root, "slurm.conf")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        try:
            self._start_munge()
            self._write_conf()
            self._start_slurm(timeout_s)
        except Exception:
            self.stop()
            raise

    def _log(self, name):
        f = open(os.path.join(self.root, "log", name), "ab")
        self.logs.append(f)
        return f

    def _start_munge(self):
        key = os.path.join(self.root, "munge", "munge.key")
        subprocess.run(["mungekey", "--create", "--keyfile", key, "--force"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.chmod(key, 0o400)
        self.procs.append(subprocess.Popen(
            ["munged", "--foreground", "--force", f"--key-file={key}",
             f"--socket={self.munge_socket}",
             f"--pid-file={os.path.join(self.root, 'munge', 'munged.pid')}",
             f"--seed-file={os.path.join(self.root, 'munge', 'munged.seed')}",
             f"--log-file={os.path.join(self.root, 'log', 'munged.log')}"],
            stdout=self._log("munged.out"), stderr=subprocess.STDOUT))
        deadline = time.time() + 20
        while not os.path.exists(self.munge_socket):
            if time.time() > deadline or self.procs[-1].poll() is not None:
                raise RuntimeError("munged did not start; see " + self.root + "/log")
            time.sleep(0.05)

    def _write_conf(self):
        r = self.root
        lines = [
            "ClusterName=hotbedtest",
            f"SlurmctldHost={self.node}",
            f"SlurmctldPort={_free_port()}",
            f"SlurmdPort={_free_port()}",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            f"AuthInfo=socket={self.munge_socket}",
            "SlurmUser=root",
            "SlurmdUser=root",
            f"StateSaveLocation={r}/state",
            f"SlurmdSpoolDir={r}/spool",
            f"SlurmctldPidFile={r}/slurmctld.pid",
            f"SlurmdPidFile={r}/slurmd.pid",
            f"SlurmctldLogFile={r}/log/slurmctld.log",
            f"SlurmdLogFile={r}/log/slurmd.log",
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            "SchedulerType=sched/backfill",
            "JobAcctGatherType=jobacct_gather/none",
            "AccountingStorageType=accounting_storage/none",
            "MpiDefault=none",
            "ReturnToService=2",
            "KillWait=10",
            "MailProg=/bin/true",
            f"NodeName={self.node} CPUs={self.cpus} State=UNKNOWN",
            f"PartitionName=hotbed Nodes={self.node} Default=YES MaxTime=INFINITE State=UP",
        ]
        with open(self.conf, "w") as f:
            f.write("\n".join(lines) + "\n")

    def _start_slurm(self, timeout_s):
        for daemon in ("slurmctld", "slurmd"):
            self.procs.append(subprocess.Popen(
                [daemon, "-D", "-f", self.conf], env=self.env,
                stdout=self._log(daemon + ".out"), stderr=subprocess.STDOUT))
            time.sleep(0.3)
        deadline = time.time() + timeout_s
        while True:
            out = subprocess.run(["sinfo", "--noheader", "--format=%T", "--nodes", self.node],
                                 env=self.env, capture_output=True, text=True)
            if out.returncode == 0 and out.stdout.strip() in ("idle", "mixed", "allocated"):
                return
            for p in self.procs:
                if p.poll() is not None:
                    raise RuntimeError(f"{p.args[0]} exited {p.returncode}; see {self.root}/log")
            if time.time() > deadline:
                raise RuntimeError(f"the node is {out.stdout.strip()!r}, not idle; see "
                                   f"{self.root}/log")
            time.sleep(0.2)

    def run(self, *command, **kwargs):
        """A Slurm command (sbatch, squeue, srun, …) against this cluster."""
        return subprocess.run(list(command), env=self.env, capture_output=True, text=True,
                              **kwargs)

    def job_ids(self, name_prefix=""):
        """Ids of the jobs squeue lists (every state it remembers) whose name starts so."""
        out = self.run("squeue", "--noheader", "--states=all", "--format=%i|%j").stdout
        return [line.split("|")[0] for line in out.splitlines()
                if "|" in line and line.split("|", 1)[1].startswith(name_prefix)]

    def active_job_ids(self, name_prefix=""):
        """Ids of the jobs that are pending or running (not yet ended)."""
        out = self.run("squeue", "--noheader", "--states=PENDING,RUNNING,CONFIGURING,COMPLETING",
                       "--format=%i|%j").stdout
        return [line.split("|")[0] for line in out.splitlines()
                if "|" in line and line.split("|", 1)[1].startswith(name_prefix)]

    def stop(self):
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.procs = []
        for f in self.logs:
            f.close()
        self.logs = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        return False


if __name__ == "__main__":
    import sys
    import tempfile
    root = tempfile.mkdtemp(prefix="slurm-")
    with SlurmCluster(root) as cluster:
        print(cluster.run("srun", "hostname").stdout.strip())
        print(cluster.run("sinfo").stdout)
    shutil.rmtree(root, ignore_errors=True)
    sys.exit(0)
