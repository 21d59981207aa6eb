#!/usr/bin/python3
"""hotbed-server with its data directory on a full disk (a 16 MiB tmpfs, mounted here; the
test runs as root):

- a job that fills the disk ends FAILED with the reason in its status, and the server logs
  event=disk_full (the reserve of server/store/disk_reserve.h lets the failure be recorded);
- a new submit gets RESOURCE_EXHAUSTED naming the disk;
- nothing stored is lost: an earlier job's results are still fetched whole;
- once space is freed (the failed job deleted), submits are taken and run again.

usage: test_full_disk.py SERVER_BINARY
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import os
import subprocess
import sys
import tempfile
import unittest

import grpc
import h5py

from hotbed.client import HotbedError
from hotbed.pb import service_pb2
from hotbed_server import ServerProcess

SERVER = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/server/hotbed-server")
SMALL = {
    "name": "small",
    "particles": {"species": [{"count": 50, "diameter_m": 1e-3, "temperature_k": 368.15}]},
    "geometry": {"width_m": 0.01, "height_m": 0.02},
    "gas": {"enabled": False}, "energy": {"enabled": False}, "bridges": {"enabled": False},
    "settling": {"enabled": False},
    "numerics": {"dem_time_step_s": 1e-5, "duration_s": 0.01},
    "output": {"stats_interval_s": 0.001, "snapshot_interval_s": 0.005},
}
# 2000 spheres with a snapshot (about 0.2 MB) every millisecond: 100 MB over the run.
FILLING = SMALL | {
    "name": "filling",
    "particles": {"species": [{"count": 2000, "diameter_m": 1e-3, "temperature_k": 368.15}]},
    "geometry": {"width_m": 0.06, "height_m": 0.1},
    "numerics": {"dem_time_step_s": 1e-5, "duration_s": 0.5},
    "output": {"stats_interval_s": 0.001, "snapshot_interval_s": 0.001,
               "checkpoint_interval_s": 0.05},
}


@unittest.skipUnless(os.geteuid() == 0, "mounting a tmpfs needs root")
class FullDisk(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.mount = os.path.join(self.tmp.name, "disk")
        os.makedirs(self.mount)
        subprocess.run(["mount", "-t", "tmpfs", "-o", "size=16m", "tmpfs", self.mount],
                       check=True)
        self.log = os.path.join(self.tmp.name, "server.log")
        self.server = ServerProcess(SERVER, os.path.join(self.mount, "data"), "--threads", "1",
                                    log=self.log)
        self.client = self.server.client

    def tearDown(self):
        self.server.stop()
        subprocess.run(["umount", self.mount], check=False)
        self.tmp.cleanup()

    def test_a_full_disk_fails_the_job_refuses_new_ones_and_loses_nothing(self):
        small = self.client.submit(SMALL)
        self.assertEqual(self.client.wait(small.id, timeout_s=120),
                         service_pb2.JOB_STATE_SUCCEEDED)

        filling = self.client.submit(FILLING)
        try:
            state = self.client.wait(filling.id, timeout_s=120)
        except HotbedError:
            state = None
        with open(self.log) as f:
            log = f.read()
        self.assertEqual(state, service_pb2.JOB_STATE_FAILED,
                         f"the job ends instead of hanging: {self.client.get(filling.id)}\n{log}")
        reason = self.client.get(filling.id).error_message
        self.assertRegex(reason, "No space left on device|disk .* is full", reason)
        self.assertIn("event=disk_full", log)

        with self.assertRaises(HotbedError) as refused:
            self.client.submit(SMALL)
        self.assertEqual(refused.exception.code, grpc.StatusCode.RESOURCE_EXHAUSTED)
        self.assertIn("disk of the data directory", str(refused.exception))

        out = os.path.join(self.tmp.name, "fetched")
        self.client.fetch(small.id, out, names=["results.h5"])  # checked against its SHA-256
        with h5py.File(os.path.join(out, "results.h5"), "r") as f:
            self.assertEqual(f.attrs["status"].decode() if isinstance(f.attrs["status"], bytes)
                             else f.attrs["status"], "SUCCEEDED")
        self.assertEqual({j.id for j in self.client.list()}, {small.id, filling.id})

        self.client.delete(filling.id)  # frees its results
        again = self.client.submit(SMALL)
        self.assertEqual(self.client.wait(again.id, timeout_s=120),
                         service_pb2.JOB_STATE_SUCCEEDED)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
