#!/usr/bin/python3
"""The defluidization forecast (docs/model.md §22, stats/defluidization_forecast.h) calibrated
on the study's frames and judged by leave-one-run-out (docs/paper.md §7), beside a plant's
pressure detector on the same frames (client/python/hotbed/pressure_detector.py).

For each run the index is recomputed as stats/defluidization.h computes it now
(alarm_from_frames.py: the overload term and the still pressure), and the forecast is replayed
frame by frame exactly as the engine makes it. The calibration is three factors on the raw
extrapolation r, the median and the 10 % and 90 % quantiles of (true time to the alarm) / r over
the frames before each alarm, each run weighted equally. Leave-one-run-out: each defluidizing
run is judged with the factors of the others; each run that stays silent with the factors of
all the defluidizing runs.

Runs of the present engine join by their results.h5 (--results NAME=PATH): their index is
the engine's own, time counts from gas-on, and the pressure detector reads their ΔP signal
(/pressure_signal/, 200 Hz) where they have one. They are judged, not calibrated on (the
factors stay those of the CSV runs), so that adding a run never moves the engine's constants.

usage: forecast_calibration.py CSV... -o DIR [--name forecast] [--results NAME=PATH ...]
"""
import argparse
import collections
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import alarm_from_frames  # noqa: E402

# stats/defluidization_forecast.h
START = 1.0  # s of gas flow before frames are fitted
MEMORY = 15.0  # s, the fit's exponential forgetting
EVIDENCE = 2.0  # s of fitted frames before a forecast is made
HORIZON = 12.0  # s; no forecast beyond it
THRESHOLD = alarm_from_frames.THRESHOLD  # stats/defluidization.h kAlarmThreshold
COVERAGE = (0.1, 0.9)  # the interval's quantiles


def raw_extrapolation(t, index):
    """r [s] after each frame (NaN where none is made), replaying the engine's fit."""
    out = np.full(len(t), np.nan)
    sums = np.zeros(5)  # Σw, Σw x, Σw y, Σw x², Σw x y
    first = last = None
    for k, (tk, yk) in enumerate(zip(t, index)):
        if tk < START or not math.isfinite(yk):
            continue
        if last is not None:
            sums *= math.exp(-(tk - last) / MEMORY)
        first = tk if first is None else first
        last = tk
        x = tk - START
        sums += (1.0, x, yk, x * x, x * yk)
        if tk - first < EVIDENCE:
            continue
        n, sx, sy, sxx, sxy = sums
        det = n * sxx - sx * sx
        if det <= 0.0:
            continue
        slope = (n * sxy - sx * sy) / det
        if slope <= 0.0:
            continue
        level = (sy - slope * sx) / n + slope * x
        out[k] = max(0.0, (THRESHOLD - level) / slope)
    return out


def weighted_quantiles(groups, qs):
    """Quantiles of the values of `groups` (lists), each group weighing the same."""
    values = np.concatenate(groups)
    weights = np.concatenate([np.full(len(g), 1.0 / len(g)) for g in groups])
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order]) / weights.sum()
    return [float(values[order][min(np.searchsorted(cumulative, q), len(values) - 1)])
            for q in qs]


def ratios(run):
    """(true time to the alarm) / r over the run's frames before its alarm, within reach."""
    t, r, alarm = run["t"], run["raw"], run["alarm"]
    pick = (t < alarm) & np.isfinite(r) & (r > 0)
    return (alarm - t[pick]) / r[pick]


def calibrate(runs):
    groups = [np.log(ratios(run)) for run in runs]
    groups = [g for g in groups if len(g)]
    med, lo, hi = weighted_quantiles(groups, (0.5, *COVERAGE))
    return math.exp(med), math.exp(lo), math.exp(hi)


def forecasts(run, factors):
    """(expected, low, high) after each frame, NaN beyond the horizon, without a forecast or
    while the alarm has fired."""
    med, lo, hi = factors
    expected = run["raw"] * med
    # As the engine: none once the alarm has fired, until it is re-armed.
    armed = alarm_from_frames.armed_after(run["t"], run["index"])
    within = np.isfinite(expected) & (expected <= HORIZON) & armed
    nan = np.full(len(expected), np.nan)
    return (np.where(within, expected, nan), np.where(within, run["raw"] * lo, nan),
            np.where(within, run["raw"] * hi, nan))


def error_at(run, expected, fraction):
    """(forecast − remaining) / remaining at `fraction` of the way to the alarm; NaN if none."""
    t, alarm = run["t"], run["alarm"]
    k = min(np.searchsorted(t, fraction * alarm), len(t) - 1)
    remaining = alarm - t[k]
    return (expected[k] - remaining) / remaining if math.isfinite(expected[k]) else math.nan


def load(paths):
    frames = collections.defaultdict(dict)
    for path in paths:
        with open(path) as f:
            for row in csv.DictReader(f):
                frames[row["run"]][float(row["time_s"])] = (
                    float(row["pressure_drop_ratio"]), float(row["bubble_fraction"]),
                    float(row["defluidization_index"]))
    runs = {}
    for name, by_time in frames.items():
        t = np.array(sorted(by_time))
        ratio, bubbles, index = np.array([by_time[x] for x in t]).T
        # As alarm_from_frames.py: the runs predate the overload term and the still pressure.
        index = index + 0.25 * np.clip((ratio - 1.25) / 0.75, 0, 1)
        spread = alarm_from_frames.spreads(t, ratio)
        no_bubbles = np.clip(1 - bubbles / alarm_from_frames.BUBBLING_FRACTION, 0, 1)
        still = np.where(np.isnan(spread), 0.0, np.clip(1 - spread / 0.01, 0, 1))
        index = index + (np.maximum(no_bubbles, still) - no_bubbles) / 4
        fired = alarm_from_frames.alarms(t, index)
        runs[name] = {"name": name, "t": t, "index": index, "ratio": ratio,
                      "alarm": fired[0] if fired else None, "raw": raw_extrapolation(t, index)}
    return runs


def load_results(name, path):
    """A run of the present engine from its results.h5 (time from gas-on)."""
    import h5py
    with h5py.File(path, "r") as f:
        ts = f["timeseries"]
        time, phase = ts["time"][:], ts["phase"][:]
        index, ratio = ts["defluidization_index"][:], ts["pressure_drop_ratio"][:]
        stored = ts["defluidization_forecast"][:] if "defluidization_forecast" in ts else None
        signal = None
        if "pressure_signal" in f:
            signal = (f["pressure_signal/time"][:], f["pressure_signal/pressure_drop"][:])
    # The engine counts from the step that ends settling, whose frame is the last of phase 0.
    first_main = np.nonzero(phase == 1)[0][0]
    gas_on = time[first_main - 1] if first_main > 0 else time[0]
    t = time - gas_on
    keep = t >= 0
    t, index, ratio = t[keep], index[keep], ratio[keep]
    if stored is not None:
        stored = stored[keep]
    fired = alarm_from_frames.alarms(t, index)
    run = {"name": name, "t": t, "index": index, "ratio": ratio, "alarm": fired[0] if fired else None,
           "raw": raw_extrapolation(t, index), "judged_only": True}
    if signal is not None:
        st, dp = signal
        run["signal"] = (st - gas_on, dp)
    if stored is not None:
        run["engine_forecast"] = stored
    return run


def check_replay(run, factors):
    """The largest difference [s] between the replay and the forecast the engine stored, and
    the frames where only one of them has one."""
    replay = forecasts(run, factors)[0]
    stored = run["engine_forecast"]
    both = np.isfinite(replay) & np.isfinite(stored)
    differ = int(np.count_nonzero(np.isfinite(replay) != np.isfinite(stored)))
    return (float(np.max(np.abs(replay[both] - stored[both]))) if both.any() else 0.0), differ


def plant_warning(run):
    """The pressure detector's first warning: on the run's ΔP signal where it has one, else on
    its frames' ΔP/(W/A) (100 Hz); None if it never warns."""
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../../client/python"))
    from hotbed import pressure_detector
    if "signal" in run:
        t, dp = run["signal"]
    else:
        t, dp = run["t"], run["ratio"]
    pick = np.isfinite(dp) & (t > 0)
    return pressure_detector.first_warning(t[pick], dp[pick], gas_on_s=0.0)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("-o", "--out", required=True)
    parser.add_argument("--name", default="forecast")
    parser.add_argument("--results", action="append", default=[], metavar="NAME=PATH")
    args = parser.parse_args(argv)
    runs = load(args.csv)
    for spec in args.results:
        name, _, path = spec.partition("=")
        if not path:
            parser.error(f"--results: NAME=PATH expected, got {spec!r}")
        runs[name] = load_results(name, path)
    # A bed glued at gas-on (alarm within the grace) leaves nothing to forecast.
    runs = {k: v for k, v in runs.items() if v["alarm"] is None or v["alarm"] > 1.0}
    defluidizing = [r for r in runs.values() if r["alarm"] and not r.get("judged_only")]
    final = calibrate(defluidizing)
    rows, curves = [], []
    for run in runs.values():
        others = [r for r in defluidizing if r is not run]
        factors = calibrate(others)
        expected, low, high = forecasts(run, factors)
        t = run["t"]
        within = np.isfinite(expected)
        first = float(t[within][0]) if within.any() else None
        plant = plant_warning(run)
        row = {"run": run["name"], "alarm_s": run["alarm"], "factors": factors,
               "first_forecast_s": first, "plant_warning_s": plant}
        if run["alarm"]:
            alarm = run["alarm"]
            row["error_50"] = error_at(run, expected, 0.5)
            row["error_75"] = error_at(run, expected, 0.75)
            covered = within & (t < alarm) & (t + low <= alarm) & (t + high >= alarm)
            row["first_covered_s"] = float(t[covered][0]) if covered.any() else None
        rows.append(row)
        for k in range(0, len(t), 10):  # every 0.1 s
            curves.append((run["name"], t[k], run["index"][k], expected[k], low[k], high[k]))
    os.makedirs(args.out, exist_ok=True)
    write_table(rows, final, os.path.join(args.out, args.name + "_loo"))
    with open(os.path.join(args.out, args.name + "_runs.csv"), "w") as f:
        f.write("run,time_s,defluidization_index,forecast_s,forecast_low_s,forecast_high_s\n")
        for c in curves:
            f.write(f"{c[0]},{c[1]:.2f}," + ",".join(f"{x:.4g}" for x in c[2:]) + "\n")
    plot(runs, curves, os.path.join(args.out, args.name + "_runs.png"))
    for run in runs.values():
        if "engine_forecast" in run:
            gap, differ = check_replay(run, final)
            print(f"{run['name']}: replay against the engine's stored forecast: largest "
                  f"difference {gap:.3g} s, {differ} frames with only one of them")
    print(f"factors from every defluidizing run: median {final[0]:.4f}, "
          f"{COVERAGE[0]:.0%} {final[1]:.4f}, {COVERAGE[1]:.0%} {final[2]:.4f}")
    return 0


def fmt(x, spec="{:.2f}"):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else spec.format(x)


def write_table(rows, final, stem):
    with open(stem + ".csv", "w") as f:
        f.write("run,alarm_s,error_at_50pct,error_at_75pct,first_covered_s,first_forecast_s,"
                "plant_warning_s,factor_median,factor_low,factor_high\n")
        for r in rows:
            f.write(",".join([r["run"], fmt(r["alarm_s"]), fmt(r.get("error_50"), "{:.3f}"),
                              fmt(r.get("error_75"), "{:.3f}"), fmt(r.get("first_covered_s")),
                              fmt(r["first_forecast_s"]), fmt(r["plant_warning_s"]),
                              *(f"{x:.4f}" for x in r["factors"])]) + "\n")
    with open(stem + ".md", "w") as f:
        f.write("| run | alarm [s] | error at 50 % | error at 75 % | interval first holds the "
                "alarm [s] | first forecast [s] | plant detector warns [s] |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        for r in rows:
            pct = lambda x: fmt(None if x is None else 100 * x, "{:+.0f} %")  # noqa: E731
            f.write(f"| {r['run']} | {fmt(r['alarm_s'])} | {pct(r.get('error_50'))} | "
                    f"{pct(r.get('error_75'))} | {fmt(r.get('first_covered_s'))} | "
                    f"{fmt(r['first_forecast_s'])} | {fmt(r['plant_warning_s'])} |\n")
        f.write(f"\nFactors from every defluidizing run: median {final[0]:.4f}, "
                f"low {final[1]:.4f}, high {final[2]:.4f}.\n")


def plot(runs, curves, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = list(runs)
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 1.9 * len(names)), sharex=True)
    for ax, name in zip(np.atleast_1d(axes), names):
        c = [x for x in curves if x[0] == name]
        t = np.array([x[1] for x in c])
        e, lo, hi = (np.array([x[k] for x in c]) for k in (3, 4, 5))
        ax.fill_between(t, t + lo, t + hi, color="tab:orange", alpha=0.3, lw=0,
                        label="80 % interval")
        ax.plot(t, t + e, color="tab:orange", lw=1, label="forecast alarm time")
        alarm = runs[name]["alarm"]
        if alarm:
            ax.axhline(alarm, color="k", ls="--", lw=0.8, label="alarm")
            ax.axvline(alarm, color="k", ls=":", lw=0.6)
        ax.set_ylim(0, 35)
        ax.set_ylabel("s")
        ax.set_title(name + ("" if alarm else " (no alarm)"), fontsize=9, loc="left")
    np.atleast_1d(axes)[0].legend(fontsize=7, loc="upper left")
    np.atleast_1d(axes)[-1].set_xlabel("time after gas-on [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    sys.exit(main())
