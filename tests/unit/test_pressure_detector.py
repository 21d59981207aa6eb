#!/usr/bin/python3
"""The pressure-signal detector (hotbed.pressure_detector) on signals with a known answer: the
average cycle frequency of a sine is its frequency, a bed that keeps bubbling raises no
warning, and one whose swings die at a known time is warned of within the window and hold
after it, not before."""
import unittest

import numpy as np

from hotbed import pressure_detector as pd

RATE = 200.0  # Hz, the default sampling


def signal(seconds, amplitude, frequency=3.0, seed=1):
    """ΔP of a bubbling bed: 300 Pa, swinging at `frequency` with `amplitude(t)`, and noise."""
    t = np.arange(0.0, seconds, 1.0 / RATE)
    rng = np.random.default_rng(seed)
    return t, 300.0 + amplitude(t) * np.sin(2 * np.pi * frequency * t) + rng.normal(0, 1.0, len(t))


class PressureDetector(unittest.TestCase):
    def test_average_cycle_frequency_of_a_sine_is_its_frequency(self):
        t = np.arange(0.0, 10.0, 1.0 / RATE)
        for f in (1.0, 3.0, 7.0):
            x = np.sin(2 * np.pi * f * t + 0.3)
            self.assertAlmostEqual(pd.average_cycle_frequency(x, 10.0), f, delta=0.1)

    def test_a_bed_that_keeps_bubbling_raises_no_warning(self):
        t, dp = signal(30.0, lambda t: 30.0 + 5.0 * np.sin(0.3 * t))
        self.assertIsNone(pd.first_warning(t, dp))

    def test_swings_that_die_are_warned_of_after_they_die(self):
        # Full swings until 12 s, then down to a tenth over one second.
        t, dp = signal(30.0, lambda t: np.where(t < 12.0, 30.0,
                                                np.maximum(3.0, 30.0 - 27.0 * (t - 12.0))))
        warning = pd.first_warning(t, dp, window_s=2.0, step_s=0.25, hold_s=1.0)
        self.assertIsNotNone(warning)
        self.assertGreater(warning, 12.0)
        self.assertLess(warning, 12.0 + 1.0 + 2.0 + 1.0 + 0.5)  # the fall, window, hold, step
        ends, sigma, cycles = pd.sliding_statistics(t, dp, 2.0, 0.25)
        self.assertAlmostEqual(float(np.median(cycles[ends < 12.0])), 3.0, delta=0.3)
        self.assertAlmostEqual(float(np.median(sigma[ends < 12.0])), 30.0 / np.sqrt(2), delta=1.5)

    def test_too_short_a_signal_gives_no_verdict(self):
        t, dp = signal(3.0, lambda t: 30.0 + 0 * t)
        self.assertIsNone(pd.first_warning(t, dp))
        self.assertIsNone(pd.first_warning([], []))


if __name__ == "__main__":
    unittest.main(verbosity=2)
