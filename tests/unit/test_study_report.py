#!/usr/bin/python3
"""python3 -m hotbed.report on small results files written here by the contract of DESIGN.md
§4: every figure appears as PNG and CSV, the CSV holds the plotted numbers (times counted from
gas-on, the frame at or before the asked time, sums over the asked window), a run that ends
early is labelled so, and bad inputs are refused."""
import csv
import json
import os
import sys
import tempfile
import unittest

import h5py
import numpy as np

from hotbed import report

BINS = np.logspace(-7, -3, 5)  # 4 log bins


def write_results(path, inlet_k, frames, dt=5e-7, settling=1.0, frozen=False):
    """A results.h5 of `frames` stats frames 0.5 s apart after `settling` s, with known data."""
    case = {"name": "mini", "gas": {"inlet_temperature_k": inlet_k,
                                    "inlet_superficial_velocity_m_per_s": 0.75},
            "numerics": {"dem_time_step_s": dt},
            "settling": {"enabled": settling > 0, "duration_s": settling},
            "agglomerates": {"frozen_rotation": frozen},
            "particles": {"species": [{"count": 3, "temperature_k": 368.15}]}}
    t = settling + 0.5 * np.arange(frames)
    with h5py.File(path, "w") as f:
        f.attrs["case_json"] = json.dumps(case)
        ts = f.create_group("timeseries")
        ts["time"] = t
        ts["phase"] = np.where(np.arange(frames) == 0, 0, 1) if settling > 0 else np.ones(frames)
        ts["agglomerate_count"] = np.arange(frames) * (2 if inlet_k > 390 else 1)
        ts["pressure_drop_ratio"] = np.linspace(1.0, 0.5, frames)
        ts["bubble_fraction"] = np.linspace(0.2, 0.0, frames)
        ts["defluidization_index"] = np.linspace(0.0, 0.8, frames)
        pr = f.create_group("profiles")
        pr["z"] = np.array([0.001, 0.003])
        pr["gas_temperature"] = np.tile([inlet_k, 370.0], (frames, 1))
        pr["particle_temperature"] = np.tile([369.0, 0.0], (frames, 1))  # 0: no spheres there
        pr["voidage"] = np.tile([0.5, 1.0], (frames, 1))
        dist = f.create_group("distributions")
        for name, edges in [("agglomerate_mass", BINS), ("contact_time", np.logspace(-6, -2, 5)),
                            ("cohesion_force", np.logspace(-6, -2, 5)),
                            ("repulsion_force", np.logspace(-6, -2, 5))]:
            g = dist.create_group(name)
            g["bin_edges"] = edges
            # frame k holds k in bin 0 and 1 in bin 3
            g["counts"] = np.array([[k, 0, 0, 1] for k in range(frames)])
        snaps = f.create_group("snapshots")
        for k in range(frames):
            s = snaps.create_group(f"{k:06d}")
            s.attrs["time"] = t[k]
            s["position"] = np.array([[0.01, 0.0005, 0.002], [0.02, 0.0005, 0.004],
                                      [0.03, 0.0005, 0.006]])
            s["radius"] = np.full(3, 5e-4)
            s["temperature"] = np.array([368.15, 370.0, 372.0 + k])
            s["body"] = np.array([-1, 0, 0])


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class StudyReport(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.hot = os.path.join(self.tmp.name, "hot")
        self.cold = os.path.join(self.tmp.name, "cold.h5")
        os.makedirs(self.hot)
        write_results(os.path.join(self.hot, "results.h5"), 403.15, frames=9)  # to 4 s
        write_results(self.cold, 373.15, frames=5, frozen=True)                # to 2 s
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def test_every_figure_is_written_as_png_and_csv(self):
        written = report.report([self.hot, self.cold], self.out, snapshot_times=(1.0, 3.0),
                                mass_time=3.0, force_time=3.0, contact_time_at=3.0,
                                contact_window=1.0)
        names = sorted(os.path.basename(p) for p in written)
        for fig in ["fig2_temperature_profiles", "fig3_agglomerate_count",
                    "fig4_mass_distribution", "fig5_force_distributions", "fig6_contact_time",
                    "fig7_fluidization"]:
            self.assertIn(fig + ".png", names)
            self.assertIn(fig + ".csv", names)
        snapshots = [n for n in names if n.startswith("fig1_snapshots_") and n.endswith(".png")]
        self.assertEqual(len(snapshots), 2)
        for p in written:
            self.assertGreater(os.path.getsize(p), 0, p)

    def test_the_csv_holds_the_plotted_numbers(self):
        report.report([self.hot, self.cold], self.out, snapshot_times=(1.0, 3.0), mass_time=3.0,
                      force_time=3.0, contact_time_at=3.0, contact_window=1.0)
        count = rows(os.path.join(self.out, "fig3_agglomerate_count.csv"))
        hot = [r for r in count if r["run"] == "hot"]
        # gas-on frames only, counted from gas-on: 0.5 … 4.0 s, twice the frame index
        self.assertEqual([float(r["time_s"]) for r in hot][:2], [0.5, 1.0])
        self.assertEqual(int(hot[-1]["agglomerate_count"]), 16)

        mass = rows(os.path.join(self.out, "fig4_mass_distribution.csv"))
        hot_mass = [r for r in mass if r["run"] == "hot"]
        cold_mass = [r for r in mass if r["run"] == "cold"]
        # frame at 3 s after gas-on is frame 6 (hot); the cold run ends at 2 s: its frame 4
        self.assertEqual(int(hot_mass[0]["count"]), 6)
        self.assertEqual(float(hot_mass[0]["time_s"]), 3.0)
        self.assertEqual(int(cold_mass[0]["count"]), 4)
        self.assertEqual(float(cold_mass[0]["time_s"]), 2.0)

        forces = rows(os.path.join(self.out, "fig5_force_distributions.csv"))
        repulsion = [r for r in forces if r["force"] == "repulsion" and r["run"] == "hot"]
        self.assertEqual(int(repulsion[0]["count"]), sum(range(7)))  # judged up to frame 6
        cohesion = [r for r in forces if r["force"] == "cohesion" and r["run"] == "hot"]
        self.assertEqual(int(cohesion[0]["count"]), 6)  # the bridges at that frame only

        contact = rows(os.path.join(self.out, "fig6_contact_time.csv"))
        hot_contact = [r for r in contact if r["run"] == "hot"]
        self.assertEqual(int(hot_contact[0]["count"]), 5 + 6)  # frames in (2, 3] s
        self.assertEqual(int(hot_contact[3]["count"]), 2)

        profiles = rows(os.path.join(self.out, "fig2_temperature_profiles.csv"))
        hot_profile = [r for r in profiles if r["run"] == "hot"]
        self.assertAlmostEqual(float(hot_profile[0]["gas_temperature_k"]), 403.15)
        self.assertAlmostEqual(float(hot_profile[0]["particle_temperature_k"]), 369.0)
        self.assertEqual(hot_profile[1]["particle_temperature_k"], "")  # no spheres: no value

        report.report([self.hot, self.cold], self.out, profile_time=1.0, profile_window=0.5)
        early = [r for r in rows(os.path.join(self.out, "fig2_temperature_profiles.csv"))
                 if r["run"] == "hot"]
        self.assertEqual((float(early[0]["from_s"]), float(early[0]["to_s"])), (0.5, 1.0))

        fluid = rows(os.path.join(self.out, "fig7_fluidization.csv"))
        self.assertAlmostEqual(float(fluid[-1]["defluidization_index"]), 0.8)

    def test_runs_are_labelled_by_their_case_and_named_by_their_folder(self):
        self.assertEqual(report.load_run(self.hot).key, "hot")
        run = report.load_run(self.cold)
        self.assertEqual(run.key, "cold")
        self.assertIn("100 °C", run.label)
        self.assertIn("no rotation", run.label)
        self.assertIn("5.0e-07", run.label)

    def test_a_3d_run_gets_a_slice_and_a_side_view_of_its_gas(self):
        # 3 × 2 × 4 cells; the voidage is 0.4 + 0.1 k + 0.01 j + 0.001 i, stored i + nx (j + ny k).
        nx, ny, nz = 3, 2, 4
        eps = np.array([0.4 + 0.1 * k + 0.01 * j + 0.001 * i
                        for k in range(nz) for j in range(ny) for i in range(nx)])
        with h5py.File(os.path.join(self.hot, "results.h5"), "a") as f:
            last = sorted(f["snapshots"])[-1]
            g = f["snapshots"][last].create_group("gas")
            g["voidage"] = eps
            for name, value in (("nx", nx), ("ny", ny), ("nz", nz)):
                g.attrs[name] = np.int64(value)
            for name, value in (("width", 0.03), ("thickness", 0.002), ("height", 0.008)):
                g.attrs[name] = value
        written = report.report([self.hot, self.cold], self.out)
        names = {os.path.basename(str(w)) for w in written}
        self.assertIn("gas_slices_hot.png", names)
        self.assertNotIn("gas_slices_cold.png", names, "no gas grid, no figure")
        back = {(int(r["k"]), int(r["j"]), int(r["i"])): float(r["voidage"])
                for r in rows(os.path.join(self.out, "gas_slices_hot.csv"))}
        self.assertEqual(len(back), nx * ny * nz)
        self.assertAlmostEqual(back[(3, 1, 2)], 0.4 + 0.3 + 0.01 + 0.002)
        self.assertAlmostEqual(back[(0, 1, 0)], 0.41)

    def test_bad_inputs_are_refused(self):
        with self.assertRaises(FileNotFoundError):
            report.report([os.path.join(self.tmp.name, "nothing")], self.out)
        with self.assertRaises(ValueError):
            report.report(["j-0123456789abcdef"], self.out)  # a job id needs a server
        self.assertEqual(report.main([os.path.join(self.tmp.name, "nothing"), "-o", self.out]), 1)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
