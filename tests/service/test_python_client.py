#!/usr/bin/python3
"""The Python client package (client/python/hotbed) against a real hotbed-server on a free
loopback port: validate, submit, watch, fetch, idempotent submits, rich errors and sweeps.

usage: test_python_client.py SERVER_BINARY SOURCE_DIR
(with client/python and the generated stubs' folder on PYTHONPATH)
"""
import importlib
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import grpc
import h5py
from google.protobuf import descriptor_pb2

from hotbed.client import Client, HotbedError, load_case, state_name
from hotbed.pb import service_pb2
from hotbed.sweep import all_succeeded, sweep, wait_all

SERVER, SOURCE = sys.argv[1:3] if len(sys.argv) > 2 else ("build/server/hotbed-server", ".")
TWO_SPHERES = os.path.join(SOURCE, "cases", "validation", "two_sphere_collision.json")
# Half the collision run, to keep the sweep short.
SHORT = {"numerics.duration_s": 0.0015}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def reflection_messages(tmp: str):
    """The reflection protocol's messages, compiled from the copy in tests/support."""
    out = os.path.join(tmp, "reflection_pb")
    os.makedirs(out, exist_ok=True)
    root = os.path.join(SOURCE, "tests", "support")
    subprocess.run([shutil.which("protoc") or "protoc", f"-I{root}", f"--python_out={out}",
                    os.path.join(root, "reflection", "v1alpha", "reflection.proto")],
                   check=True)
    sys.path.insert(0, out)
    return importlib.import_module("reflection.v1alpha.reflection_pb2")


class PythonClient(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.address = f"127.0.0.1:{free_port()}"
        cls.client = Client(cls.address)
        cls.start_server()

    @classmethod
    def start_server(cls):
        cls.server = subprocess.Popen(
            [SERVER, "--listen", cls.address, "--data", os.path.join(cls.tmp.name, "data"),
             "--threads", "2", "--max-concurrent", "2"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while True:
            try:
                cls.info = cls.client.server_info()
                break
            except HotbedError as error:
                if error.code != grpc.StatusCode.UNAVAILABLE or time.time() > deadline:
                    cls.tearDownClass()
                    raise
                time.sleep(0.1)

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        cls.server.terminate()
        cls.server.wait(timeout=60)
        cls.tmp.cleanup()

    def test_server_info(self):
        self.assertTrue(self.info.version)
        self.assertIn("dem", self.info.capabilities)

    def test_round_trip_validate_submit_watch_fetch(self):
        validation = self.client.validate(TWO_SPHERES)
        self.assertEqual(list(validation.violations), [])
        self.assertEqual(validation.estimate.particles, 2)
        self.assertGreater(validation.estimate.dem_steps, 0)

        job = self.client.submit(TWO_SPHERES, name="round trip", labels={"test": "round-trip"})
        self.assertTrue(job.id.startswith("j-"))
        self.assertEqual(job.name, "round trip")
        self.assertEqual(dict(job.labels), {"test": "round-trip"})

        events = list(self.client.watch(job.id))
        seqs = [e.seq for e in events]
        self.assertEqual(seqs, list(range(1, len(seqs) + 1)))
        first = events[0].state_change
        self.assertEqual(first.from_state, service_pb2.JOB_STATE_UNSPECIFIED)
        self.assertEqual(first.to_state, service_pb2.JOB_STATE_QUEUED)
        self.assertEqual(events[-1].state_change.to_state, service_pb2.JOB_STATE_SUCCEEDED,
                         self.client.get(job.id).error_message)
        self.assertTrue(any(e.WhichOneof("event") == "stats_frame" for e in events))

        # A late watcher from the middle gets the rest of the history, nothing repeated.
        middle = len(events) // 2
        rest = [e.seq for e in self.client.watch(job.id, from_seq=middle)]
        self.assertEqual(rest, seqs[middle - 1:])
        self.assertEqual(self.client.wait(job.id), service_pb2.JOB_STATE_SUCCEEDED)

        out = os.path.join(self.tmp.name, "round-trip")
        fetched = self.client.fetch(job.id, out, names=("results.h5", "case.json"))
        with h5py.File(fetched["results.h5"], "r") as f:
            self.assertIn("timeseries", f)
            self.assertGreater(len(f["timeseries/time"]), 0)
            self.assertIn("kinetic_energy", f["timeseries"])
            status = f.attrs["status"]
            self.assertEqual(status.decode() if isinstance(status, bytes) else status,
                             "SUCCEEDED")
        self.assertFalse(os.path.exists(os.path.join(out, "results.h5.part")))
        # A partial download resumes from its size and ends with the same, checked file.
        with open(fetched["results.h5"], "rb") as f:
            whole = f.read()
        with open(os.path.join(out, "results.h5.part"), "wb") as f:
            f.write(whole[: len(whole) // 3])
        again = self.client.fetch(job.id, out, names=("results.h5",))
        with open(again["results.h5"], "rb") as f:
            self.assertEqual(f.read(), whole)

        final = self.client.get(job.id)
        self.assertEqual(state_name(final.state), "SUCCEEDED")
        self.assertEqual(len(final.case_spec.particles.explicit_particles), 2)
        self.assertAlmostEqual(final.case_spec.contact.restitution, 0.9)
        listed = list(self.client.list(states=["SUCCEEDED"], labels={"test": "round-trip"}))
        self.assertEqual([j.id for j in listed], [job.id])

    def test_watch_resumes_across_a_server_restart(self):
        job = self.client.submit(TWO_SPHERES, overrides={"numerics.duration_s": 0.03},
                                 labels={"test": "restart"})
        events = []
        restarted = False
        streams = []  # the requests of every WatchJob stream the client opens
        watch_job = self.client._stub.WatchJob
        self.client._stub.WatchJob = lambda request, **kw: (streams.append(request.from_seq)
                                                            or watch_job(request, **kw))
        self.addCleanup(setattr, self.client._stub, "WatchJob", watch_job)
        for event in self.client.watch(job.id, heartbeats=True, timeout_s=120):
            events.append(event)
            if not restarted and event.WhichOneof("event") == "stats_frame":
                # SIGTERM drains (checkpoint, then exit); the stream ends UNAVAILABLE and the
                # watch opens it again from the last seq + 1 once the server is back.
                self.server.send_signal(signal.SIGTERM)
                self.server.wait(timeout=60)
                self.start_server()
                restarted = True
        self.assertTrue(restarted)
        seqs = [e.seq for e in events if e.WhichOneof("event") != "heartbeat"]
        self.assertEqual(seqs, list(range(1, len(seqs) + 1)))
        self.assertEqual(events[-1].state_change.to_state, service_pb2.JOB_STATE_SUCCEEDED,
                         self.client.get(job.id).error_message)
        self.assertGreaterEqual(len(streams), 2, "the stream was never lost")
        self.assertEqual(streams[0], 0)
        self.assertGreater(streams[-1], 1)

    def test_same_request_id_gives_the_same_job(self):
        first = self.client.submit(TWO_SPHERES, overrides=SHORT, request_id="idem-1")
        second = self.client.submit(TWO_SPHERES, overrides=SHORT, request_id="idem-1")
        self.assertEqual(first.id, second.id)
        with self.assertRaises(HotbedError) as caught:
            self.client.submit(TWO_SPHERES, overrides={**SHORT, "contact.friction": 0.2},
                               request_id="idem-1")
        self.assertEqual(caught.exception.code, grpc.StatusCode.ALREADY_EXISTS)
        self.assertEqual(self.client.wait(first.id), service_pb2.JOB_STATE_SUCCEEDED)
        self.client.delete(first.id)
        with self.assertRaises(HotbedError) as caught:
            self.client.get(first.id)
        self.assertEqual(caught.exception.code, grpc.StatusCode.NOT_FOUND)

    def test_invalid_case_names_the_field(self):
        bad = {"contact.restitution": 1.7}
        validation = self.client.validate(TWO_SPHERES, overrides=bad)
        self.assertIn("case_spec.contact.restitution", [v.field for v in validation.violations])
        with self.assertRaises(HotbedError) as caught:
            self.client.submit(TWO_SPHERES, overrides=bad)
        error = caught.exception
        self.assertEqual(error.code, grpc.StatusCode.INVALID_ARGUMENT)
        fields = [v.field for v in error.field_violations]
        self.assertIn("case_spec.contact.restitution", fields, str(error))
        self.assertIn("1.7", " ".join(v.description for v in error.field_violations))

    def test_unknown_field_is_refused_locally(self):
        with self.assertRaises(HotbedError) as caught:
            load_case(TWO_SPHERES, overrides={"contact.no_such_field": 1})
        self.assertEqual(caught.exception.code, grpc.StatusCode.INVALID_ARGUMENT)

    def test_bad_job_id_is_invalid_argument(self):
        with self.assertRaises(HotbedError) as caught:
            self.client.get("not-a-job")
        self.assertEqual(caught.exception.code, grpc.StatusCode.INVALID_ARGUMENT)
        self.assertTrue(caught.exception.field_violations)

    def test_reflection_describes_the_service(self):
        """A reflection client (v1alpha, as gRPC 1.51 serves it) finds and describes the
        service without the protos: what grpcurl and other generic tools rely on."""
        reflection = reflection_messages(self.tmp.name)
        with grpc.insecure_channel(self.address) as channel:
            call = channel.stream_stream(
                "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo",
                request_serializer=reflection.ServerReflectionRequest.SerializeToString,
                response_deserializer=reflection.ServerReflectionResponse.FromString)
            requests = [reflection.ServerReflectionRequest(list_services=""),
                        reflection.ServerReflectionRequest(
                            file_containing_symbol="hotbed.v1.SimulationService"),
                        reflection.ServerReflectionRequest(
                            file_containing_symbol="hotbed.v1.NoSuchThing")]
            listed, described, unknown = list(call(iter(requests), timeout=30))
        names = {s.name for s in listed.list_services_response.service}
        self.assertIn("hotbed.v1.SimulationService", names)
        self.assertIn("grpc.health.v1.Health", names)
        files = [descriptor_pb2.FileDescriptorProto.FromString(b)
                 for b in described.file_descriptor_response.file_descriptor_proto]
        services = {f"{f.package}.{s.name}": s for f in files for s in f.service}
        methods = {m.name for m in services["hotbed.v1.SimulationService"].method}
        expected = {m.name for m in
                    service_pb2.DESCRIPTOR.services_by_name["SimulationService"].methods}
        self.assertEqual(methods, expected)
        self.assertEqual(len(methods), 9)
        self.assertEqual(unknown.error_response.error_code, grpc.StatusCode.NOT_FOUND.value[0])

    def test_sweep_over_restitution(self):
        jobs = sweep(self.client, TWO_SPHERES, {"contact.restitution": [0.5, 0.9]},
                     labels={"study": "e"}, overrides=SHORT)
        self.assertEqual(len(jobs), 2)
        sweep_id = jobs[0].labels["sweep"]
        self.assertEqual([j.labels["contact.restitution"] for j in jobs], ["0.5", "0.9"])
        self.assertTrue(all(j.labels["sweep"] == sweep_id and j.labels["study"] == "e"
                            for j in jobs))
        states = wait_all(self.client, jobs, timeout_s=60)
        self.assertTrue(all_succeeded(states), {k: state_name(v) for k, v in states.items()})
        listed = {j.id for j in self.client.list(labels={"sweep": sweep_id})}
        self.assertEqual(listed, {j.id for j in jobs})
        restitutions = sorted(self.client.get(j.id).case_spec.contact.restitution for j in jobs)
        self.assertEqual(restitutions, [0.5, 0.9])


class TlsAndTokens(unittest.TestCase):
    """A server with --tls-cert/--tls-key and --tokens: the token names the identity, a wrong
    token is UNAUTHENTICATED, and a plaintext client cannot talk to it."""

    def test_tls_with_tokens(self):
        with tempfile.TemporaryDirectory() as tmp:
            cert, key = os.path.join(tmp, "cert.pem"), os.path.join(tmp, "key.pem")
            subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes",
                            "-keyout", key, "-out", cert, "-days", "2", "-subj", "/CN=localhost",
                            "-addext", "subjectAltName=DNS:localhost,IP:127.0.0.1"],
                           check=True, capture_output=True)
            tokens = os.path.join(tmp, "tokens")
            with open(tokens, "w") as f:
                f.write("# token identity\nsecret-a alice\nsecret-b bob\n")
            address = f"127.0.0.1:{free_port()}"
            server = subprocess.Popen(
                [SERVER, "--listen", address, "--data", os.path.join(tmp, "data"),
                 "--tokens", tokens, "--tls-cert", cert, "--tls-key", key],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                with open(cert, "rb") as f:
                    root = f.read()
                # Wait for the port itself, so the client's first connection attempt succeeds.
                host, port = address.split(":")
                for _ in range(100):
                    with socket.socket() as probe:
                        if probe.connect_ex((host, int(port))) == 0:
                            break
                    time.sleep(0.1)
                alice = Client(address, token="secret-a", tls=True, root_certificates=root,
                               timeout_s=10)
                self.assertEqual(alice.server_info().caller_identity, "alice")
                with self.assertRaises(HotbedError) as wrong:
                    Client(address, token="nope", tls=True, root_certificates=root,
                           timeout_s=10).server_info()
                self.assertEqual(wrong.exception.code, grpc.StatusCode.UNAUTHENTICATED)
                with self.assertRaises(HotbedError):
                    Client(address, token="secret-a", timeout_s=3).server_info()
            finally:
                server.terminate()
                server.wait(timeout=60)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
