#!/usr/bin/python3
"""hotbed-server as a process with the hotbed CLI: kill -9 during a run, restart, and the job
finishes with results equal to an uninterrupted local run; SIGTERM drains and the job resumes
the same way; a non-loopback listener without tokens is refused.

usage: test_server_process.py SERVER_BINARY CLI_BINARY SOURCE_DIR
"""
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import h5py
import numpy as np

SERVER, CLI, SOURCE = sys.argv[1:4] if len(sys.argv) > 3 else (
    "build/server/hotbed-server", "build/client/hotbed", ".")
DEMO = os.path.join(SOURCE, "cases", "demo.json")
# The demo bed, shortened to about five seconds of work, checkpointed every 0.01 s.
SHORT = ["--set", "settling.duration_s=0.05", "--set", "numerics.duration_s=0.03",
         "--set", "output.checkpoint_interval_s=0.01", "--set", "output.snapshot_interval_s=0.02"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, data, port):
        self.address = f"127.0.0.1:{port}"
        self.data = data
        self.proc = None

    def start(self):
        self.proc = subprocess.Popen(
            [SERVER, "--listen", self.address, "--data", self.data, "--threads", "1",
             "--max-concurrent", "1"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            if self.cli("list").returncode == 0:
                return
            time.sleep(0.1)
        raise RuntimeError("server did not start")

    def cli(self, *args):
        return subprocess.run([CLI, *args, "--server", self.address], capture_output=True,
                              text=True, timeout=300)

    def progress(self, job):
        job_info = json.loads(self.cli("status", job, "--json").stdout)
        p = job_info.get("progress", {})
        return int(p.get("step", 0)) / max(1, int(p.get("total_steps", 1)))

    def stop(self, sig):
        self.proc.send_signal(sig)
        self.proc.wait(timeout=60)


def kinetic_energy(path):
    with h5py.File(path, "r") as f:
        return np.asarray(f["timeseries/kinetic_energy"]), np.asarray(f["timeseries/time"])


class ServerProcess(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.reference = os.path.join(cls.tmp.name, "reference")
        r = subprocess.run([CLI, "run", DEMO, "-o", cls.reference, "--threads", "1", *SHORT],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr

    def interrupted_run(self, sig):
        data = tempfile.mkdtemp(dir=self.tmp.name)
        server = Server(data, free_port())
        server.start()
        submitted = server.cli("submit", DEMO, *SHORT)
        self.assertEqual(submitted.returncode, 0, submitted.stderr)
        job = submitted.stdout.split()[0]
        deadline = time.time() + 120
        while server.progress(job) < 0.5 and time.time() < deadline:
            time.sleep(0.2)
        self.assertGreaterEqual(server.progress(job), 0.5)
        server.stop(sig)
        server.start()  # the same data directory: the job resumes from its checkpoint
        watched = server.cli("watch", job)
        self.assertEqual(watched.returncode, 0, watched.stdout + watched.stderr)
        out = os.path.join(self.tmp.name, f"fetched-{sig}")
        fetched = server.cli("fetch", job, "-o", out)
        self.assertEqual(fetched.returncode, 0, fetched.stderr)
        status = json.loads(server.cli("status", job, "--json").stdout)
        server.stop(signal.SIGTERM)
        self.assertEqual(status["state"], "JOB_STATE_SUCCEEDED")
        ke, t = kinetic_energy(os.path.join(out, "results.h5"))
        ke_ref, t_ref = kinetic_energy(os.path.join(self.reference, "results.h5"))
        np.testing.assert_array_equal(t, t_ref)
        np.testing.assert_array_equal(ke, ke_ref)

    def test_kill_9_then_restart_finishes_with_identical_results(self):
        self.interrupted_run(signal.SIGKILL)

    def test_sigterm_drains_and_the_job_resumes_identically(self):
        self.interrupted_run(signal.SIGTERM)

    def test_sweep_submits_every_combination_and_waits(self):
        two = os.path.join(SOURCE, "cases", "validation", "two_sphere_collision.json")
        data = tempfile.mkdtemp(dir=self.tmp.name)
        server = Server(data, free_port())
        server.start()
        try:
            bad = server.cli("sweep", two, "--set", "contact.restitution=0.5,1.7")
            self.assertEqual(bad.returncode, 1)
            self.assertIn("contact.restitution", bad.stderr)
            self.assertEqual(server.cli("list").stdout, "", "a bad value submits nothing")
            r = server.cli("sweep", two, "--set", "contact.restitution=0.5,0.9",
                           "--set", "contact.friction=0.1,0.3", "--watch")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertEqual(r.stdout.count("SUCCEEDED"), 4)
            listed = server.cli("list", "--label", "contact.restitution=0.9").stdout
            self.assertEqual(len(listed.splitlines()), 2)
        finally:
            server.stop(signal.SIGTERM)

    def test_the_3d_cases_run_through_the_server(self):
        """bed3d_demo and paper3d_110C, shortened: their gas fields come back on the full
        nx × ny × nz grid and their profiles are layer means."""
        data = tempfile.mkdtemp(dir=self.tmp.name)
        server = Server(data, free_port())
        server.start()
        short = {"bed3d_demo.json": ["--set", "settling.duration_s=0.02",
                                     "--set", "numerics.duration_s=0.01",
                                     "--set", "output.snapshot_interval_s=0.01"],
                 "paper3d_110C.json": ["--set", "settling.enabled=false",
                                       "--set", "numerics.duration_s=0.0004",
                                       "--set", "output.stats_interval_s=0.0002",
                                       "--set", "output.snapshot_interval_s=0.0004"]}
        try:
            for name, overrides in short.items():
                submitted = server.cli("submit", os.path.join(SOURCE, "cases", name), *overrides)
                self.assertEqual(submitted.returncode, 0, submitted.stderr)
                job = submitted.stdout.split()[0]
                watched = server.cli("watch", job)
                self.assertEqual(watched.returncode, 0, watched.stdout + watched.stderr)
                out = os.path.join(self.tmp.name, f"fetched-{name}")
                fetched = server.cli("fetch", job, "-o", out)
                self.assertEqual(fetched.returncode, 0, fetched.stderr)
                with open(os.path.join(SOURCE, "cases", name)) as f:
                    gas = json.load(f)["gas"]
                with h5py.File(os.path.join(out, "results.h5"), "r") as f:
                    self.assertEqual(f.attrs["status"], "SUCCEEDED")
                    last = sorted(f["snapshots"])[-1]
                    g = f["snapshots"][last]["gas"]
                    self.assertEqual([int(g.attrs[k]) for k in ("nx", "ny", "nz")],
                                     [gas["cells_x"], gas["cells_y"], gas["cells_z"]], name)
                    cells = gas["cells_x"] * gas["cells_y"] * gas["cells_z"]
                    self.assertEqual(g["voidage"].shape, (cells,), name)
                    self.assertEqual(g["gas_velocity"].shape, (cells, 3), name)
                    self.assertEqual(f["profiles/voidage"].shape[1], gas["cells_z"], name)
                with open(os.path.join(out, "results.xmf")) as f:
                    mesh = (f'Dimensions="{gas["cells_z"] + 1} {gas["cells_y"] + 1} '
                            f'{gas["cells_x"] + 1}"')
                    self.assertIn(mesh, f.read(), name)
        finally:
            server.stop(signal.SIGTERM)

    def test_non_loopback_listener_needs_tokens(self):
        with tempfile.TemporaryDirectory() as data:
            r = subprocess.run([SERVER, "--listen", f"0.0.0.0:{free_port()}", "--data", data],
                               capture_output=True, text=True, timeout=30)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("tokens", (r.stdout + r.stderr).lower())


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
