#!/usr/bin/python3
"""Identity isolation through a real hotbed-server with three tokens: alice, bob, and alice's
read-only dashboard. Each identity sees only its own jobs, in every call that names a job or
lists them; another identity's job reads as NOT_FOUND, never as PERMISSION_DENIED; the
read-only token reads alice's jobs, events and results, and gets PERMISSION_DENIED on submit,
cancel and delete, which change nothing; a wrong token is UNAUTHENTICATED.

usage: test_identity_isolation.py SERVER_BINARY
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import os
import sys
import tempfile
import unittest

import grpc

from hotbed.client import Client, HotbedError
from hotbed.pb import service_pb2
from hotbed_server import ServerProcess

SERVER = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/server/hotbed-server")
CASE = {
    "name": "tiny",
    "particles": {"species": [{"count": 20, "diameter_m": 1e-3, "temperature_k": 368.15}]},
    "geometry": {"width_m": 0.01, "height_m": 0.02},
    "gas": {"enabled": False}, "energy": {"enabled": False}, "bridges": {"enabled": False},
    "settling": {"enabled": False},
    "numerics": {"dem_time_step_s": 1e-5, "duration_s": 0.005},
    "output": {"stats_interval_s": 0.001, "snapshot_interval_s": 0.005},
}


class IdentityIsolation(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        tokens = os.path.join(self.tmp.name, "tokens")
        with open(tokens, "w") as out:
            out.write("tok-alice alice\ntok-bob bob\ntok-dash alice read-only\n")
        self.server = ServerProcess(SERVER, os.path.join(self.tmp.name, "data"), "--threads",
                                    "1", "--tokens", tokens, token="tok-alice")
        self.alice = self.server.client
        self.bob = Client(self.server.address, token="tok-bob")
        self.dash = Client(self.server.address, token="tok-dash")

    def tearDown(self):
        self.bob.close()
        self.dash.close()
        self.server.stop()
        self.tmp.cleanup()

    def code(self, call, *args, **kwargs):
        try:
            result = call(*args, **kwargs)
            if hasattr(result, "__next__"):
                list(result)
        except HotbedError as error:
            return error.code
        return grpc.StatusCode.OK

    def test_three_tokens(self):
        job = self.alice.submit(CASE)
        self.assertEqual(self.alice.wait(job.id, timeout_s=120), service_pb2.JOB_STATE_SUCCEEDED)
        bobs = self.bob.submit(CASE)

        # bob: alice's job does not exist for him, in every call that names it.
        for call, args in ((self.bob.get, (job.id,)), (self.bob.cancel, (job.id,)),
                           (self.bob.delete, (job.id,)), (self.bob.watch, (job.id,)),
                           (self.bob.fetch, (job.id, os.path.join(self.tmp.name, "b"),
                                             ["results.h5"]))):
            self.assertEqual(self.code(call, *args), grpc.StatusCode.NOT_FOUND, call.__name__)
        self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "b", "results.h5")))
        self.assertEqual({j.id for j in self.bob.list()}, {bobs.id})

        # the dashboard: alice's jobs, events and results; nothing of bob's; no changes.
        self.assertEqual({j.id for j in self.dash.list()}, {job.id})
        self.assertEqual(self.dash.get(job.id).owner, "alice")
        self.assertTrue(any(e.HasField("stats_frame") for e in self.dash.watch(job.id)))
        self.dash.fetch(job.id, os.path.join(self.tmp.name, "d"), names=["results.h5"])
        self.assertEqual(self.code(self.dash.get, bobs.id), grpc.StatusCode.NOT_FOUND)
        self.assertEqual(self.code(self.dash.submit, CASE), grpc.StatusCode.PERMISSION_DENIED)
        self.assertEqual(self.code(self.dash.cancel, bobs.id),
                         grpc.StatusCode.PERMISSION_DENIED)
        self.assertEqual(self.code(self.dash.delete, job.id), grpc.StatusCode.PERMISSION_DENIED)
        self.assertEqual(self.alice.get(job.id).state, service_pb2.JOB_STATE_SUCCEEDED)
        self.assertEqual(len(list(self.alice.list())), 1, "the dashboard submitted nothing")

        # a wrong token is nobody.
        with Client(self.server.address, token="tok-wrong") as nobody:
            self.assertEqual(self.code(nobody.list), grpc.StatusCode.UNAUTHENTICATED)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
