#!/usr/bin/python3
"""The calibration's replay of the forecast (cases/study/forecast_calibration.py) makes the
engine's forecast (stats/defluidization_forecast.h): the same series give the numbers the C++
tests expect (tests/unit/stats_defluidization_forecast.cpp), its constants are the engine's,
and the calibration's factors and leave-one-out judgement come out as designed on runs with
a known answer."""
import os
import re
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(SOURCE, "cases", "study"))
import forecast_calibration as fc  # noqa: E402

FRAME = 0.01


def series(until, y):
    t = np.arange(0.0, until + 1e-9, FRAME)
    return t, np.array([y(x) for x in t])


class Replay(unittest.TestCase):
    def test_a_linear_rise_gives_the_time_it_reaches_the_threshold(self):
        t, y = series(6.0, lambda x: 0.1 + 0.02 * x)
        self.assertAlmostEqual(fc.raw_extrapolation(t, y)[-1], 14.0, places=6)

    def test_old_frames_are_forgotten_as_in_the_engine(self):
        t, y = series(34.0, lambda x: 0.1 if x < 30 else 0.1 + 0.04 * (x - 30))
        self.assertAlmostEqual(fc.raw_extrapolation(t, y)[-1], 118.28, delta=0.05)

    def test_nothing_before_the_evidence_and_none_for_a_flat_bed(self):
        t, y = series(2.9, lambda x: 0.1 + 0.05 * x)
        self.assertTrue(np.isnan(fc.raw_extrapolation(t, y)).all())
        # A bed that bubbles on: no rise, so no forecast within the horizon (a rounding-level
        # slope may leave a raw extrapolation of ages).
        t, y = series(15.0, lambda x: 0.12 + (0.06 if round(x / FRAME) % 2 else -0.06))
        run = {"t": t, "index": y, "raw": fc.raw_extrapolation(t, y)}
        self.assertTrue(np.isnan(fc.forecasts(run, (0.4643, 0.1245, 1.1346))[0]).all())

    def test_its_constants_are_the_engines(self):
        header = open(os.path.join(SOURCE, "src", "hotbed", "stats",
                                   "defluidization_forecast.h")).read()
        const = dict(re.findall(r"kForecast(\w+) = (\d+\.\d+);", header))
        self.assertEqual(float(const["Start"]), fc.START)
        self.assertEqual(float(const["Memory"]), fc.MEMORY)
        self.assertEqual(float(const["Evidence"]), fc.EVIDENCE)
        self.assertEqual(float(const["Horizon"]), fc.HORIZON)
        alarm = open(os.path.join(SOURCE, "src", "hotbed", "stats", "defluidization.h")).read()
        self.assertEqual(float(re.search(r"kAlarmThreshold = (\d+\.\d+);", alarm).group(1)),
                         fc.THRESHOLD)
        # The factors the engine uses are those the calibration prints for the study's runs.
        table = open(os.path.join(SOURCE, "docs", "figures", "paper", "forecast_loo.md")).read()
        printed = re.search(r"median (\d+\.\d+), low (\d+\.\d+), high (\d+\.\d+)", table).groups()
        self.assertEqual([float(x) for x in printed],
                         [float(const["Median"]), float(const["Low"]), float(const["High"])])


class Calibration(unittest.TestCase):
    def run_of(self, name, alarm, rate):
        """A run whose index rises at `rate` from 0.1 at gas-on and alarms at `alarm`."""
        t, y = series(alarm, lambda x: 0.1 + rate * x)
        return {"name": name, "t": t, "index": y, "alarm": alarm, "raw": fc.raw_extrapolation(t, y)}

    def test_runs_that_rise_straight_need_no_correction(self):
        runs = [self.run_of("a", 20.0, 0.02), self.run_of("b", 10.0, 0.04)]
        median, low, high = fc.calibrate(runs)
        self.assertAlmostEqual(median, 1.0, places=6)
        self.assertLessEqual(low, median)
        self.assertGreaterEqual(high, median)
        expected, _, _ = fc.forecasts(runs[0], (median, low, high))
        self.assertAlmostEqual(fc.error_at(runs[0], expected, 0.5), 0.0, places=6)

    def test_a_forecast_twice_too_long_is_halved(self):
        # The index of a run that accelerates: the straight line says twice the true time.
        run = self.run_of("c", 20.0, 0.02)
        run["raw"] = 2.0 * run["raw"]
        median, _, _ = fc.calibrate([run])
        self.assertAlmostEqual(median, 0.5, places=6)


if __name__ == "__main__":
    unittest.main()
