#!/usr/bin/python3
"""A case whose spheres come from a particle file runs on a server as a new user submits it:

- `hotbed submit` and the Python client send the file's content with the case (a relative
  path from the case file's folder, the working directory elsewhere); the job ends SUCCEEDED
  with the file's spheres, and the stored case carries the content and its SHA-256;
- the server reads no client path: a case with only a path is refused, naming
  case_spec.particles.file.content; content that does not match its sha256 is refused;
- a file whose sphere lies outside the bed is refused by validate and by submit alike, naming
  the file and the line.

usage: test_particle_file_jobs.py SERVER_BINARY CLI_BINARY
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import unittest

import grpc
import h5py

from hotbed.client import HotbedError, load_case
from hotbed.pb import service_pb2
from hotbed_server import ServerProcess

SERVER, CLI = map(os.path.abspath, sys.argv[1:3] if len(sys.argv) > 2 else (
    "build/server/hotbed-server", "build/client/hotbed"))
# Two spheres that fall onto the distributor of a small bed, gas off: a few hundred steps.
SPHERES = "x,y,z,diameter\n0.002,0.0005,0.003,0.001\n0.006,0.0005,0.004,0.001\n"
CASE = {
    "name": "two_spheres",
    "geometry": {"width_m": 0.008, "height_m": 0.01},
    "particles": {"file": {"path": "spheres/two.csv"}},
    "gas": {"enabled": False},
    "energy": {"enabled": False},
    "bridges": {"enabled": False},
    "settling": {"enabled": False},
    "numerics": {"dem_time_step_s": 1e-5, "duration_s": 0.005},
    "output": {"stats_interval_s": 0.001, "snapshot_interval_s": 0.005},
}


class ParticleFileJobs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.server = ServerProcess(SERVER, os.path.join(cls.tmp.name, "data"), "--threads", "1")
        cls.client = cls.server.client
        cases = os.path.join(cls.tmp.name, "cases")
        os.makedirs(os.path.join(cases, "spheres"))
        with open(os.path.join(cases, "spheres", "two.csv"), "w") as out:
            out.write(SPHERES)
        cls.case_file = os.path.join(cases, "two.json")
        with open(cls.case_file, "w") as out:
            json.dump(CASE, out)
        # Somewhere else, so that the relative path only works from the case file's folder.
        cls.elsewhere = os.path.join(cls.tmp.name, "elsewhere")
        os.makedirs(cls.elsewhere)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.tmp.cleanup()

    def cli(self, *args):
        return subprocess.run([CLI, *args, "--server", self.server.address], capture_output=True,
                              text=True, timeout=300, cwd=self.elsewhere)

    def expect_two_spheres(self, job_id):
        self.assertEqual(self.client.wait(job_id, timeout_s=300), service_pb2.JOB_STATE_SUCCEEDED,
                         self.client.get(job_id).error_message)
        stored = self.client.get(job_id).case_spec.particles.file
        self.assertEqual(stored.content, SPHERES)
        self.assertEqual(stored.sha256, hashlib.sha256(SPHERES.encode()).hexdigest())
        out = os.path.join(self.tmp.name, "fetched", job_id)
        self.client.fetch(job_id, out, names=["results.h5"])
        with h5py.File(os.path.join(out, "results.h5"), "r") as f:
            last = sorted(f["snapshots"])[-1]
            self.assertEqual(len(f["snapshots"][last]["radius"]), 2)

    def test_cli_submit_of_a_file_case_succeeds(self):
        run = self.cli("submit", self.case_file, "--json")
        self.assertEqual(run.returncode, 0, run.stderr)
        self.expect_two_spheres(json.loads(run.stdout.splitlines()[-1])["id"])

    def test_python_submit_of_a_file_case_succeeds(self):
        cwd = os.getcwd()
        os.chdir(self.elsewhere)
        try:
            job = self.client.submit(self.case_file)
        finally:
            os.chdir(cwd)
        self.expect_two_spheres(job.id)

    def test_the_server_reads_no_client_path(self):
        bare = load_case(CASE | {"particles": {"file": {"path": "/etc/hostname"}}})
        bare.particles.file.ClearField("content")
        bare.particles.file.ClearField("sha256")
        request = service_pb2.SubmitJobRequest(case_spec=bare)
        with self.assertRaises(HotbedError) as caught:
            self.client._call(self.client._stub.SubmitJob, request)
        self.assertEqual(caught.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
        fields = {v.field for v in caught.exception.field_violations}
        self.assertIn("case_spec.particles.file.content", fields)

    def test_content_that_does_not_match_its_hash_is_refused(self):
        spec = load_case(self.case_file)
        spec.particles.file.sha256 = "0" * 64
        with self.assertRaises(HotbedError) as caught:
            self.client.submit(spec)
        self.assertEqual(caught.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("case_spec.particles.file.sha256",
                      {v.field for v in caught.exception.field_violations})

    def test_a_sphere_outside_the_bed_is_refused_by_validate_and_submit_alike(self):
        bad = os.path.join(self.tmp.name, "cases", "spheres", "far.csv")
        with open(bad, "w") as out:
            out.write(SPHERES + "1.0,0.0005,0.005,0.001\n")
        overrides = {"particles.file.path": "spheres/far.csv"}
        answer = self.client.validate(self.case_file, overrides)
        messages = [f"{v.field}: {v.description}" for v in answer.violations]
        self.assertTrue(any("far.csv line 4 (particle id 3)" in m and "outside the bed" in m
                            for m in messages), messages)
        self.assertFalse(answer.HasField("estimate"), "no cost for a case that cannot run")
        with self.assertRaises(HotbedError) as caught:
            self.client.submit(self.case_file, overrides)
        self.assertIn("far.csv line 4", str(caught.exception))
        run = self.cli("validate", self.case_file, "--set", "particles.file.path=spheres/far.csv")
        self.assertNotEqual(run.returncode, 0)
        self.assertIn("far.csv line 4", run.stdout + run.stderr)
        self.assertNotIn("particle-steps", run.stdout, "no cost line for a case that cannot run")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
