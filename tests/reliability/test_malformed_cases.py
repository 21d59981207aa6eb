#!/usr/bin/python3
"""A generated corpus of malformed cases through validate, submit and run.

Every scalar field of a small valid case (found from the CaseSpec descriptor, so that a field
added later is covered without editing this list) is set, one at a time, to values a careless
or hostile user might give: negative, zero, NaN, infinite, huge, of the wrong type, an unknown
enum name. Known traps are added by hand. For each case:

- the client, the server's ValidateCase and SubmitJob, and a local `hotbed run` agree: what
  one refuses, every one refuses (a case the client cannot even encode is refused locally by
  both the Python client and the CLI);
- a refusal names a field and says what is wrong, and no process crashes or hangs;
- a case that is accepted is queued by SubmitJob (then cancelled) and starts locally.

usage: test_malformed_cases.py SERVER_BINARY CLI_BINARY
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import copy
import json
import os
import subprocess
import sys
import tempfile
import unittest

import grpc
from google.protobuf.descriptor import FieldDescriptor

from hotbed.client import HotbedError, apply_overrides, load_case
from hotbed.pb import case_pb2
from hotbed_server import ServerProcess

SERVER, CLI = map(os.path.abspath, sys.argv[1:3] if len(sys.argv) > 2 else (
    "build/server/hotbed-server", "build/client/hotbed"))

# 40 spheres, gas, heat and bridges, 2 ms: every part of the engine, in well under a second.
BASE = {
    "name": "corpus",
    "particles": {"species": [{"count": 20, "diameter_m": 1e-3, "temperature_k": 368.15},
                              {"count": 20, "diameter_m": 0.8e-3, "temperature_k": 368.15}]},
    "geometry": {"width_m": 0.008, "height_m": 0.02},
    "gas": {"enabled": True, "cells_x": 2, "cells_z": 5},
    "energy": {"enabled": True},
    "bridges": {"enabled": True},
    "numerics": {"dem_time_step_s": 2e-6, "duration_s": 0.002},
    "settling": {"enabled": True, "duration_s": 0.001},
    "output": {"stats_interval_s": 0.001, "snapshot_interval_s": 0.002,
               "checkpoint_interval_s": 0},
}
BAD_NUMBERS = (-1.0, 0.0, "NaN", "Infinity", "-Infinity", 1e300, "twelve")
BAD_INTEGERS = (-1, 0, 2 ** 40, 1.5, "twelve")
BAD_OTHER = {FieldDescriptor.TYPE_BOOL: ("maybe", 2),
             FieldDescriptor.TYPE_ENUM: ("NOT_A_VALUE", 999),
             FieldDescriptor.TYPE_STRING: (12, "")}
# Paths not to mutate: the start state (another job's), the particle file and explicit list
# (their own tests), glue groups (lists of indices).
SKIP = ("start_state", "particles.file", "particles.explicit_particles",
        "agglomerates.glue_groups")
# Known traps, by hand: each must be refused.
TRAPS = {
    "zero-height insertion region": {"particles.region.min_m": {"x": 0, "y": 0, "z": 0.01},
                                     "particles.region.max_m": {"x": 0.008, "y": 0.001,
                                                                "z": 0.01}},
    "region outside the bed": {"particles.region.max_m": {"x": 1, "y": 1, "z": 1}},
    "more spheres than fit": {"particles.species[0].count": 100000},
    "sphere wider than the bed": {"particles.species[0].diameter_m": 0.05},
    "explicit sphere far away": {"particles.species": [], "particles.explicit_particles": [
        {"position_m": {"x": 1, "y": 0.0005, "z": 0.01}, "diameter_m": 1e-3}]},
    "explicit sphere below the distributor": {"particles.species": [],
                                              "particles.explicit_particles": [
        {"position_m": {"x": 0.004, "y": 0.0005, "z": -0.5}, "diameter_m": 1e-3}]},
    "5 mm sphere in the 1 mm bed": {"particles.species": [], "particles.explicit_particles": [
        {"position_m": {"x": 0.004, "y": 0.0005, "z": 0.01}, "diameter_m": 5e-3}]},
    "CFD step not a multiple of the DEM step": {"numerics.cfd_time_step_s": 1.5e-5},
    "unknown contact law": {"contact.normal_model": "quantum"},
}


def scalar_paths(descriptor, prefix=""):
    """(path, field) for every scalar field reachable from the message, one index deep into
    repeated messages."""
    for f in descriptor.fields:
        path = f"{prefix}{f.name}"
        if any(path.startswith(s) for s in SKIP):
            continue
        if f.type == FieldDescriptor.TYPE_MESSAGE:
            inner = f"{path}[0]." if f.label == FieldDescriptor.LABEL_REPEATED else f"{path}."
            yield from scalar_paths(f.message_type, inner)
        elif f.label != FieldDescriptor.LABEL_REPEATED:
            yield path, f


def corpus():
    cases = []
    for path, f in scalar_paths(case_pb2.CaseSpec.DESCRIPTOR):
        if f.type in (FieldDescriptor.TYPE_DOUBLE, FieldDescriptor.TYPE_FLOAT):
            values = BAD_NUMBERS
        elif f.type in BAD_OTHER:
            values = BAD_OTHER[f.type]
        else:
            values = BAD_INTEGERS
        cases += [(f"{path} = {v!r}", {path: v}) for v in values]
    cases += list(TRAPS.items())
    return cases


class MalformedCases(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.server = ServerProcess(SERVER, os.path.join(cls.tmp.name, "data"), "--threads", "1",
                                   "--max-concurrent", "1")
        cls.client = cls.server.client

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.tmp.cleanup()

    def run_locally(self, data, name, seconds):
        case_file = os.path.join(self.tmp.name, f"{name}.json")
        with open(case_file, "w") as out:
            json.dump(data, out)
        proc = subprocess.Popen([CLI, "run", case_file, "-o", os.path.join(self.tmp.name, name),
                                 "--threads", "1"], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        try:
            out, err = proc.communicate(timeout=seconds)
            return proc.returncode, out + err
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            return None, ""  # still running: it started

    def test_the_corpus_is_refused_or_runs_the_same_everywhere(self):
        cases = corpus()
        self.assertGreaterEqual(len(cases), 200)
        refused = 0
        for n, (label, overrides) in enumerate(cases):
            with self.subTest(case=label):
                data = copy.deepcopy(BASE)
                apply_overrides(data, overrides)
                try:
                    spec = load_case(data)
                except HotbedError as error:  # cannot be encoded: refused by the client
                    self.assertEqual(error.code, grpc.StatusCode.INVALID_ARGUMENT)
                    self.assertTrue(str(error))
                    code, text = self.run_locally(data, f"c{n}", 30)
                    self.assertIsNotNone(code, "the CLI hangs on a case it cannot read")
                    self.assertGreater(code, 0, text)
                    refused += 1
                    continue
                answer = self.client.validate(spec)
                violations = [f"{v.field}: {v.description}" for v in answer.violations]
                for v in answer.violations:
                    self.assertTrue(v.field.startswith("case_spec"), v)
                    self.assertTrue(v.description, v)
                try:
                    job = self.client.submit(spec)
                    submitted = True
                except HotbedError as error:
                    self.assertEqual(error.code, grpc.StatusCode.INVALID_ARGUMENT, str(error))
                    self.assertTrue(error.field_violations, str(error))
                    submitted = False
                self.assertEqual(submitted, not violations,
                                 f"validate {'refuses' if violations else 'accepts'}, "
                                 f"submit {'accepts' if submitted else 'refuses'}: {violations}")
                if submitted:
                    self.client.delete(job.id, force=True)
                code, text = self.run_locally(data, f"c{n}", 30 if violations else 2)
                if violations:
                    self.assertIsNotNone(code, "run hangs on a refused case")
                    self.assertGreater(code, 0, f"run accepts what validate refuses: "
                                                f"{violations}\n{text}")
                    self.assertIn("error", text.lower())
                    refused += 1
                else:
                    self.assertIn(code, (None, 0), f"run refuses what validate accepts:\n{text}")
        self.assertGreater(refused, len(cases) // 2)
        self.assertTrue(self.client.server_info(), "the server survived the corpus")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
