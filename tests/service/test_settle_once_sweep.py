#!/usr/bin/python3
"""Settle once, then fan out (CaseSpec.start_state) against a real hotbed-server:

- sweep_from_settled runs the settling in one job and four combinations from its state; each
  combination's results equal, bit for bit, a local `hotbed run` of the same case started from
  that settling job's checkpoint.h5 (start_state.checkpoint_path);
- `hotbed sweep --settle-once` does the same from the CLI, and refuses a swept path that would
  change the shared bed;
- the server refuses a start job that does not exist or was made on another bed, naming the
  field; a combination whose settling job is cancelled FAILS, naming it.

usage: test_settle_once_sweep.py SERVER_BINARY CLI_BINARY SOURCE_DIR
(with client/python and the generated stubs' folder on PYTHONPATH)
"""
import json
import os
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import grpc
import h5py
import numpy as np

from hotbed.client import Client, HotbedError, case_to_dict, load_case
from hotbed.pb import service_pb2
from hotbed.sweep import sweep_from_settled, wait_all

SERVER, CLI, SOURCE = sys.argv[1:4] if len(sys.argv) > 3 else (
    "build/server/hotbed-server", "build/client/hotbed", ".")
PAPER = os.path.join(SOURCE, "cases", "paper_110C.json")
# A narrow slice of the paper's bed: 240 spheres, 4 × 16 cells, 0.1 s of settling.
SMALL = {
    "particles.species[0].count": 120, "particles.species[1].count": 120,
    "geometry.width_m": 0.012, "geometry.height_m": 0.048,
    "gas.cells_x": 4, "gas.cells_z": 16,
    "numerics.dem_time_step_s": 2e-6, "numerics.duration_s": 0.03,
    "settling.duration_s": 0.1,
    "output.stats_interval_s": 0.005, "output.snapshot_interval_s": 0.01,
    "output.checkpoint_interval_s": 0,
}
GRID = {"gas.inlet_temperature_k": [383.15, 403.15],
        "gas.inlet_superficial_velocity_m_per_s": [0.75, 1.1]}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def read_results(path):
    with h5py.File(path, "r") as f:
        series = {k: np.asarray(f["timeseries"][k]) for k in f["timeseries"]}
        last = sorted(f["snapshots"])[-1]
        position = np.asarray(f["snapshots"][last]["position"])
        start = f.attrs.get("start_state", b"")
    return series, position, start.decode() if isinstance(start, bytes) else start


class SettleOnceSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.address = f"127.0.0.1:{free_port()}"
        cls.client = Client(cls.address)
        cls.server = subprocess.Popen(
            [SERVER, "--listen", cls.address, "--data", os.path.join(cls.tmp.name, "data"),
             "--threads", "2", "--max-concurrent", "2"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while True:
            try:
                cls.client.server_info()
                break
            except HotbedError as error:
                if error.code != grpc.StatusCode.UNAVAILABLE or time.time() > deadline:
                    cls.tearDownClass()
                    raise
                time.sleep(0.1)
        cls.case_file = os.path.join(cls.tmp.name, "small.json")
        with open(cls.case_file, "w") as out:
            json.dump(case_to_dict(load_case(PAPER, SMALL)), out)

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        cls.server.terminate()
        cls.server.wait(timeout=60)
        cls.tmp.cleanup()

    def cli(self, *args):
        return subprocess.run([CLI, *args, "--server", self.address], capture_output=True,
                              text=True, timeout=600)

    def test_combinations_from_one_settled_bed_equal_runs_restarted_from_its_checkpoint(self):
        settle, jobs = sweep_from_settled(self.client, self.case_file, GRID, sweep_id="fan")
        self.assertEqual(len(jobs), 4)
        states = wait_all(self.client, [settle] + jobs, timeout_s=600)
        self.assertTrue(all(s == service_pb2.JOB_STATE_SUCCEEDED for s in states.values()),
                        {k: service_pb2.JobState.Name(v) for k, v in states.items()})
        # The settling job ran settling alone; the combinations none.
        settle_dir = os.path.join(self.tmp.name, "settle")
        self.client.fetch(settle.id, settle_dir, names=["checkpoint.h5", "results.h5"])
        with h5py.File(os.path.join(settle_dir, "results.h5"), "r") as f:
            self.assertAlmostEqual(float(f["timeseries"]["time"][-1]), 0.1, places=9)

        for k, job in enumerate(jobs):
            full = self.client.get(job.id)
            self.assertEqual(full.labels["start_state"], settle.id)
            self.assertEqual(full.case_spec.start_state.job_id, settle.id)
            served_dir = os.path.join(self.tmp.name, f"served{k}")
            self.client.fetch(job.id, served_dir, names=["results.h5"])
            served, served_x, source = read_results(os.path.join(served_dir, "results.h5"))
            self.assertTrue(source.startswith(f"job {settle.id} at t = 0.1 s"), source)

            # The same case, run here from the settling job's checkpoint file.
            case = case_to_dict(full.case_spec)
            case.pop("startState", None)
            case["start_state"] = {"checkpoint_path": os.path.join(settle_dir, "checkpoint.h5")}
            case_file = os.path.join(self.tmp.name, f"local{k}.json")
            with open(case_file, "w") as out:
                json.dump(case, out)
            local_dir = os.path.join(self.tmp.name, f"local{k}")
            run = subprocess.run([CLI, "run", case_file, "-o", local_dir, "--threads", "1"],
                                 capture_output=True, text=True, timeout=600)
            self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
            local, local_x, _ = read_results(os.path.join(local_dir, "results.h5"))

            self.assertAlmostEqual(float(served["time"][0]), 0.0)
            self.assertAlmostEqual(float(served["time"][-1]), 0.03, places=9)
            self.assertEqual(sorted(served), sorted(local))
            for name in served:
                np.testing.assert_array_equal(served[name], local[name], err_msg=name)
            np.testing.assert_array_equal(served_x, local_x)
        # The four combinations differ from one another: the sweep's values reached them.
        outlets = set()
        for k in range(4):
            series, _, _ = read_results(os.path.join(self.tmp.name, f"served{k}", "results.h5"))
            outlets.add(round(float(series["gas_outlet_temperature"][-1]), 6))
        self.assertEqual(len(outlets), 4)

        # The study's report takes job ids and fetches their results through the client.
        figures = os.path.join(self.tmp.name, "figures")
        report = subprocess.run(
            [sys.executable, "-m", "hotbed.report", jobs[0].id, jobs[3].id, "--server",
             self.address, "-o", figures, "--snapshot-times", "0.01,0.03"],
            capture_output=True, text=True, timeout=300)
        self.assertEqual(report.returncode, 0, report.stdout + report.stderr)
        with open(os.path.join(figures, "fig3_agglomerate_count.csv")) as f:
            named = {line.split(",")[0] for line in f.read().splitlines()[1:]}
        self.assertEqual(named, {jobs[0].id, jobs[3].id})
        self.assertTrue(os.path.exists(os.path.join(figures, "fig7_fluidization.png")))

    def test_the_cli_sweeps_from_one_settled_bed_and_refuses_a_path_that_changes_it(self):
        done = self.cli("sweep", self.case_file, "--set", "gas.inlet_temperature_k=383.15,393.15",
                        "--settle-once", "--watch", "--json")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        lines = [json.loads(line) for line in done.stdout.splitlines()]
        submitted = [e for e in lines if "sweep" in e]
        self.assertEqual([e["set"] for e in submitted][0], "settling")
        self.assertEqual(len(submitted), 3)
        settle_id = submitted[0]["job_id"]
        for e in submitted[1:]:
            self.assertEqual(self.client.get(e["job_id"]).case_spec.start_state.job_id, settle_id)
        self.assertEqual({e["state"] for e in lines if "state" in e}, {"SUCCEEDED"})

        refused = self.cli("sweep", self.case_file, "--set", "particles.species[0].count=100,110",
                           "--settle-once")
        self.assertNotEqual(refused.returncode, 0)
        self.assertIn("particles.species[0].count", refused.stdout + refused.stderr)

    def test_the_server_refuses_a_start_job_that_is_absent_or_made_on_another_bed(self):
        with self.assertRaises(HotbedError) as absent:
            self.client.submit(self.case_file, overrides={
                "settling.enabled": False, "start_state.job_id": "j-00000000000000ff"})
        self.assertIn("case_spec.start_state.job_id",
                      [v.field for v in absent.exception.field_violations])

        settle = self.client.submit(self.case_file, overrides={"numerics.duration_s": 0})
        with self.assertRaises(HotbedError) as other_bed:
            self.client.submit(self.case_file, overrides={
                "settling.enabled": False, "start_state.job_id": settle.id,
                "geometry.width_m": 0.014, "particles.species[1].count": 100})
        fields = [v.field for v in other_bed.exception.field_violations]
        self.assertIn("case_spec.geometry.width_m", fields)
        self.assertIn("case_spec.particles", fields)
        with self.assertRaises(HotbedError) as client_path:
            self.client.submit(self.case_file, overrides={
                "start_state.checkpoint_path": "/tmp/checkpoint.h5"})
        self.assertIn("case_spec.start_state.checkpoint_path",
                      [v.field for v in client_path.exception.field_violations])
        self.client.wait(settle.id, timeout_s=600)

    def test_a_combination_fails_naming_its_settling_job_when_that_is_cancelled(self):
        # Long enough a settling to cancel while it runs or waits.
        settle = self.client.submit(self.case_file, overrides={
            "numerics.duration_s": 0, "settling.duration_s": 20})
        point = self.client.submit(self.case_file, overrides={
            "settling.enabled": False, "start_state.job_id": settle.id})
        self.assertEqual(self.client.get(point.id).state, service_pb2.JOB_STATE_QUEUED)
        self.client.cancel(settle.id)
        self.assertEqual(self.client.wait(point.id, timeout_s=120), service_pb2.JOB_STATE_FAILED)
        message = self.client.get(point.id).error_message
        self.assertIn(settle.id, message)
        self.assertIn("CANCELLED", message)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
