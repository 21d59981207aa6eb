#!/usr/bin/python3
"""`hotbed run` end to end: the results-file contract of DESIGN.md §4, the XDMF index,
JSON output and exit codes, field-path errors for a bad case, and a restart through the CLI
(refused when the case or the version differs from the checkpoint's run).

usage: test_hotbed_run.py HOTBED_BINARY SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

HOTBED = sys.argv[1] if len(sys.argv) > 1 else "build/client/hotbed"
SOURCE = sys.argv[2] if len(sys.argv) > 2 else "."
TWO_SPHERES = os.path.join(SOURCE, "cases", "validation", "two_sphere_collision.json")


def run(*args):
    return subprocess.run([HOTBED, *args], capture_output=True, text=True, timeout=600)


class RunCommand(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "two")
        cls.result = run("run", TWO_SPHERES, "-o", cls.out, "--json", "--threads", "1")

    def test_exit_code_and_json_lines(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        events = [json.loads(line) for line in self.result.stdout.splitlines()]
        frames = [e for e in events if e["event"] == "frame"]
        self.assertEqual(events[-1]["event"], "done")
        self.assertEqual(events[-1]["state"], "SUCCEEDED")
        self.assertEqual(len(frames), 301)  # 0.003 s every 1e-5 s, plus t = 0
        self.assertEqual(frames[-1]["step"], 6000)

    def test_results_contract(self):
        with h5py.File(os.path.join(self.out, "results.h5"), "r") as f:
            for attr in ("hotbed_version", "case_json", "seed", "threads", "wall_seconds",
                         "particle_steps", "status"):
                self.assertIn(attr, f.attrs, attr)
            self.assertEqual(f.attrs["status"], "SUCCEEDED")
            self.assertEqual(json.loads(f.attrs["case_json"])["name"], "two_sphere_collision")
            self.assertEqual(int(f.attrs["particle_steps"]), 2 * 6000)
            ts = f["timeseries"]
            for name in ("time", "contacts", "kinetic_energy", "largest_agglomerate",
                         "agglomerate_count", "particles_in_agglomerates"):
                self.assertEqual(ts[name].shape, (301,), name)
            self.assertEqual(ts["contacts"].dtype, np.int64)
            self.assertAlmostEqual(ts["time"][-1], 0.003, places=12)
            # Head-on impact at 0.2 m/s with e = 0.9: the kinetic energy drops to e².
            self.assertAlmostEqual(ts["kinetic_energy"][-1] / ts["kinetic_energy"][0], 0.81,
                                   delta=0.81 * 0.02)
            self.assertEqual(ts["contacts"][:].max(), 1)
            dist = f["distributions/agglomerate_size"]
            self.assertEqual(dist["counts"].shape[0], 301)
            self.assertEqual(dist["bin_edges"].shape[0], dist["counts"].shape[1] + 1)
            snaps = sorted(f["snapshots"])
            self.assertEqual(len(snaps), 31)
            last = f["snapshots"][snaps[-1]]
            self.assertEqual(last["position"].shape, (2, 3))
            self.assertEqual(last["velocity"].shape, (2, 3))
            for name in ("radius", "temperature", "body"):
                self.assertEqual(last[name].shape, (2,), name)
            self.assertEqual(list(last["body"][:]), [-1, -1])
            # Snapshots list spheres in case order: sphere 0 started on the left, moving right
            # and bounced back.
            self.assertLess(last["velocity"][0, 0], 0.0)
            self.assertGreater(last["velocity"][1, 0], 0.0)

    def test_xdmf_indexes_existing_datasets(self):
        tree = ET.parse(os.path.join(self.out, "results.xmf"))
        items = [d.text.strip() for d in tree.iter("DataItem")]
        self.assertGreater(len(items), 0)
        with h5py.File(os.path.join(self.out, "results.h5"), "r") as f:
            for item in items:
                name, path = item.split(":", 1)
                self.assertEqual(name, "results.h5")
                self.assertIn(path, f, path)
        grids = [g for g in tree.iter("Grid") if g.get("GridType") != "Collection"]
        self.assertEqual(len(grids), 31)

    def test_checkpoint_written(self):
        with h5py.File(os.path.join(self.out, "checkpoint.h5"), "r") as f:
            self.assertEqual(int(f.attrs["step"]), 6000)
            self.assertEqual(f["particles/position"].shape, (2, 3))


    def test_overview_plot(self):
        sys.path.insert(0, os.path.join(SOURCE, "client", "python"))
        from hotbed import plots
        png = os.path.join(self.out, "overview.png")
        plots.plot_overview(os.path.join(self.out, "results.h5"), png)
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        self.assertGreater(os.path.getsize(png), 10000)


class Errors(unittest.TestCase):
    def test_bad_case_names_every_field(self):
        with tempfile.TemporaryDirectory() as tmp:
            case = json.load(open(TWO_SPHERES))
            case["contact"]["restitution"] = 1.7
            case["contact"]["friction"] = -0.1
            case["numerics"]["dem_time_step_s"] = -1
            case["colour"] = "blue"
            path = os.path.join(tmp, "bad.json")
            json.dump(case, open(path, "w"))
            r = run("run", path, "-o", os.path.join(tmp, "out"))
            self.assertEqual(r.returncode, 1)
            self.assertIn("colour", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "out", "results.h5")))
            case.pop("colour")
            json.dump(case, open(path, "w"))
            r = run("run", path, "-o", os.path.join(tmp, "out"))
            self.assertEqual(r.returncode, 1)
            for field in ("contact.restitution", "contact.friction", "numerics.dem_time_step_s"):
                self.assertIn(field, r.stderr)
            self.assertIn("1.7", r.stderr)

    def test_bad_override_names_path_and_value(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = run("run", TWO_SPHERES, "-o", tmp, "--set", "contact.restitutoin=0.5")
            self.assertEqual(r.returncode, 1)
            self.assertIn("contact.restitutoin", r.stderr)
            r = run("run", TWO_SPHERES, "-o", tmp, "--set", "contact.restitution=abc")
            self.assertEqual(r.returncode, 1)
            self.assertIn("abc", r.stderr)


class Restart(unittest.TestCase):
    def test_restart_through_the_cli_matches(self):
        with tempfile.TemporaryDirectory() as tmp:
            whole, split = os.path.join(tmp, "whole"), os.path.join(tmp, "split")
            self.assertEqual(run("run", TWO_SPHERES, "-o", whole, "--threads", "1").returncode, 0)
            half = run("run", TWO_SPHERES, "-o", split, "--threads", "1",
                       "--set", "numerics.duration_s=0.0015")
            self.assertEqual(half.returncode, 0, half.stderr)
            rest = run("run", TWO_SPHERES, "-o", split, "--threads", "1",
                       "--restart", os.path.join(split, "checkpoint.h5"))
            self.assertEqual(rest.returncode, 0, rest.stderr)
            with h5py.File(os.path.join(whole, "results.h5"), "r") as a, \
                    h5py.File(os.path.join(split, "results.h5"), "r") as b:
                for name in ("time", "kinetic_energy", "contacts"):
                    np.testing.assert_array_equal(a["timeseries"][name][:],
                                                  b["timeseries"][name][:])
                self.assertEqual(sorted(a["snapshots"]), sorted(b["snapshots"]))


    def test_a_restart_with_another_case_is_refused_naming_the_fields(self):
        with tempfile.TemporaryDirectory() as tmp:
            split = os.path.join(tmp, "split")
            half = run("run", TWO_SPHERES, "-o", split, "--threads", "1",
                       "--set", "numerics.duration_s=0.0015")
            self.assertEqual(half.returncode, 0, half.stderr)
            checkpoint = os.path.join(split, "checkpoint.h5")
            other = run("run", TWO_SPHERES, "-o", split, "--threads", "1", "--json",
                        "--restart", checkpoint, "--set", "contact.restitution=0.5",
                        "--set", "seed=9", "--set", "output.stats_interval_s=2e-5")
            self.assertEqual(other.returncode, 1, other.stdout)
            error = json.loads(other.stdout.splitlines()[-1])
            fields = {f["field"]: f["message"] for f in error["fields"]}
            self.assertEqual(set(fields), {"contact.restitution", "seed"}, error)
            self.assertIn("is 0.5, the checkpoint's run had", fields["contact.restitution"])
            self.assertIn("is 9, the checkpoint's run had", fields["seed"])
            self.assertIn("2 fields", error["message"])
            with h5py.File(checkpoint, "r+") as f:  # as if written by another build
                f.attrs["hotbed_version"] = "0.0.1"
            older = run("run", TWO_SPHERES, "-o", split, "--threads", "1",
                        "--restart", checkpoint)
            self.assertEqual(older.returncode, 1)
            self.assertIn("written by hotbed 0.0.1", older.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
