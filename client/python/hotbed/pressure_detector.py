"""What a plant's pressure-based detector of defluidization would have seen in a run: the
standard deviation σ and the average cycle frequency f_c of the pressure drop across the bed,
over a sliding window, from results.h5 /pressure_signal/ (ΔP sampled every
output.pressure_sample_interval_s, 200 Hz by default, as a plant's transducer samples it).

    σ   = the standard deviation of ΔP over the window [Pa]
    f_c = (crossings of the window's mean ΔP) / (2 T)      T the window's length [s]

(van Ommen, Sasic, van der Schaaf, Gheorghiu, Johnsson & Coppens 2011, Int. J. Multiphase
Flow 37, 403: time-series analysis of pressure fluctuations in gas–solid fluidized beds,
§3.1 standard deviation and §3.3 average cycle frequency.) A bubbling bed's ΔP swings with its
bubbles; as agglomerates lock the bed and the bubbles die, σ falls. The warning here is the
simplest rule a plant runs: σ below `fraction` of its reference (the median σ of the windows
in `reference` seconds after gas-on) for `hold_s` seconds on end.

usage: python3 -m hotbed.pressure_detector RESULTS_H5 [--window 2] [--step 0.25]
           [--reference 1:4] [--fraction 0.5] [--hold 1]
"""
import argparse
import sys
from typing import Optional, Tuple

import numpy as np


def average_cycle_frequency(values: np.ndarray, duration_s: float) -> float:
    """Crossings of the mean, per second, halved (a full cycle crosses twice) [Hz]."""
    if len(values) < 2 or duration_s <= 0:
        return float("nan")
    above = values > np.mean(values)
    return float(np.count_nonzero(above[1:] != above[:-1])) / (2.0 * duration_s)


def sliding_statistics(time: np.ndarray, dp: np.ndarray, window_s: float,
                       step_s: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Window ends [s], σ [Pa] and f_c [Hz] of windows `window_s` long, every `step_s`."""
    time, dp = np.asarray(time, float), np.asarray(dp, float)
    ends, sigma, cycles = [], [], []
    if len(time) == 0:
        return np.array(ends), np.array(sigma), np.array(cycles)
    end = time[0] + window_s
    while end <= time[-1] + 1e-12:
        pick = (time > end - window_s - 1e-12) & (time <= end + 1e-12)
        if np.count_nonzero(pick) >= 2:
            ends.append(end)
            sigma.append(float(np.std(dp[pick])))
            cycles.append(average_cycle_frequency(dp[pick], window_s))
        end += step_s
    return np.array(ends), np.array(sigma), np.array(cycles)


def first_warning(time, dp, *, gas_on_s: float = None, window_s: float = 2.0,
                  step_s: float = 0.25, reference=(1.0, 4.0), fraction: float = 0.5,
                  hold_s: float = 1.0) -> Optional[float]:
    """The first window end [s] at which σ has stayed below `fraction` × the reference σ for
    `hold_s`; None if it never does. `reference` is counted from `gas_on_s` (default: the
    first sample)."""
    time = np.asarray(time, float)
    if len(time) == 0:
        return None
    start = time[0] if gas_on_s is None else gas_on_s
    ends, sigma, _ = sliding_statistics(time, dp, window_s, step_s)
    in_reference = (ends >= start + reference[0] + window_s) & (ends <= start + reference[1])
    if not in_reference.any():
        return None
    threshold = fraction * float(np.median(sigma[in_reference]))
    low_since = None
    for end, s in zip(ends, sigma):
        if end <= start + reference[1]:
            continue  # the reference itself is not judged
        if s < threshold:
            low_since = end if low_since is None else low_since
            if end - low_since >= hold_s - 1e-9:
                return float(end)
        else:
            low_since = None
    return None


def load_pressure_signal(path) -> Tuple[np.ndarray, np.ndarray]:
    """(time [s], ΔP [Pa]) of results.h5 /pressure_signal/."""
    import h5py
    with h5py.File(path, "r") as f:
        if "pressure_signal" not in f:
            raise SystemExit(f"{path}: no /pressure_signal/ (a run of an earlier version, or "
                             "output.pressure_sample_interval_s = 0)")
        return f["pressure_signal/time"][:], f["pressure_signal/pressure_drop"][:]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results")
    parser.add_argument("--window", type=float, default=2.0)
    parser.add_argument("--step", type=float, default=0.25)
    parser.add_argument("--reference", default="1:4", help="START:END [s] after gas-on")
    parser.add_argument("--fraction", type=float, default=0.5)
    parser.add_argument("--hold", type=float, default=1.0)
    args = parser.parse_args(argv)
    try:
        ref = tuple(float(x) for x in args.reference.split(":"))
        if len(ref) != 2 or not ref[0] < ref[1]:
            raise ValueError
    except ValueError:
        parser.error(f"--reference: START:END with START < END expected, got {args.reference!r}")
    time, dp = load_pressure_signal(args.results)
    warning = first_warning(time, dp, window_s=args.window, step_s=args.step, reference=ref,
                            fraction=args.fraction, hold_s=args.hold)
    ends, sigma, cycles = sliding_statistics(time, dp, args.window, args.step)
    print(f"{len(time)} samples, {time[0]:.3f}–{time[-1]:.3f} s" if len(time) else "no samples")
    if len(ends):
        print(f"σ {sigma.min():.2f}–{sigma.max():.2f} Pa, f_c {np.nanmin(cycles):.2f}–"
              f"{np.nanmax(cycles):.2f} Hz over {len(ends)} windows")
    print("warning: " + (f"at {warning:.2f} s" if warning is not None else "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
