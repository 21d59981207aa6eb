#!/usr/bin/python3
"""The numbers docs/paper.md quotes, one row per run and time: agglomerates, spheres in them,
the largest, particle temperatures, ΔP/(W/A), bubble fraction and defluidization index (means
over the second up to each time), the median cohesion and repulsion force, the median contact
time, and when the defluidization index first reached the alarm threshold.

usage: summary.py RUN_DIR... -o summary.csv [--times 2,6,12,20,30]
"""
import argparse
import csv
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "client", "python"))
from hotbed.report import load_run  # noqa: E402

ALARM = 0.5  # stats/defluidization.h kAlarmThreshold
BOTTOM = 0.005  # m: the layer above the distributor where the paper sees hot zones
CORNER = 0.005  # m: from a side wall


def hot_zones(run, t):
    """Mean particle temperature of the whole bed, of the bottom layer, of its two corners and
    of its middle, at the snapshot nearest t [K]."""
    if not run.snapshots:
        return [float("nan")] * 4
    t_snap, group = min(run.snapshots, key=lambda s: abs(s[0] - t))
    width = float(run.case.get("geometry", {}).get("width_m", 0.06))
    with h5py.File(run.path, "r") as f:
        x = np.asarray(f["snapshots"][group]["position"])
        temp = np.asarray(f["snapshots"][group]["temperature"])
    low = x[:, 2] < BOTTOM
    corner = low & ((x[:, 0] < CORNER) | (x[:, 0] > width - CORNER))
    middle = low & ~corner
    return [float(temp.mean()), float(temp[low].mean()), float(temp[corner].mean()),
            float(temp[middle].mean())]


def heated_height(run, t):
    """Over the second up to t: the lowest height at which the gas has given up 90 % of its
    excess temperature over the bed's mean particle temperature [m]."""
    if "gas_temperature" not in run.profiles:
        return float("nan")
    z, gas = run.profiles["gas_temperature"]
    on = run.gas_on()
    pick = on[: gas.shape[0]] & (run.time[: gas.shape[0]] > t - 1.0) & \
        (run.time[: gas.shape[0]] <= t + 1e-9)
    profile = gas[pick].mean(axis=0)
    bed = float(np.mean(run.timeseries["mean_particle_temperature"][: gas.shape[0]][pick]))
    inlet = float(run.case.get("gas", {}).get("inlet_temperature_k", profile[0]))
    excess = (profile - bed) / max(inlet - bed, 1e-9)
    below = np.nonzero(excess < 0.1)[0]
    return float(z[below[0]]) if below.size else float("nan")


def median_of(run, name, k, cumulative=False, since=None):
    """The median of a log-binned distribution at frame k (or summed over frames)."""
    if name not in run.distributions:
        return float("nan")
    edges, counts = run.distributions[name]
    if cumulative:
        c = counts[: k + 1].sum(axis=0)
    elif since is not None:
        pick = (run.time[: counts.shape[0]] > since) & (np.arange(counts.shape[0]) <= k)
        c = counts[pick].sum(axis=0)
    else:
        c = counts[k]
    if c.sum() == 0:
        return float("nan")
    centres = np.sqrt(edges[:-1] * edges[1:])
    cdf = np.cumsum(c) / c.sum()
    return float(centres[np.searchsorted(cdf, 0.5)])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--times", default="2,6,12,20,30")
    args = parser.parse_args(argv)
    times = [float(t) for t in args.times.split(",")]
    header = ["run", "label", "wall_s", "end_s", "time_s", "agglomerates", "in_agglomerates",
              "largest", "mean_t_k", "max_t_k", "dp_ratio", "bubble_fraction",
              "defluidization_index", "index_max", "alarm_at_s", "cohesion_median_n",
              "repulsion_median_n", "contact_time_median_s", "snapshot_mean_t_k",
              "bottom_t_k", "bottom_corner_t_k", "bottom_middle_t_k", "gas_heated_height_mm"]
    rows = []
    for path in args.runs:
        run = load_run(path)
        ts = run.timeseries
        on = run.gas_on()
        index = ts.get("defluidization_index", np.full(len(run.time), np.nan))
        above = np.nonzero(on & (index >= ALARM))[0]
        alarm = f"{run.time[above[0]]:.2f}" if above.size else ""
        end = float(run.time[-1])
        for t in times:
            if t > end + 1e-6:
                continue
            k = run.frame_at(t)
            last = on & (run.time > t - 1.0) & (run.time <= t + 1e-9)
            rows.append([
                run.key, run.label, f"{float(run.attrs.get('wall_seconds', float('nan'))):.0f}",
                f"{end:.2f}", f"{run.time[k]:.2f}", int(ts["agglomerate_count"][k]),
                int(ts["particles_in_agglomerates"][k]), int(ts["largest_agglomerate"][k]),
                f"{ts['mean_particle_temperature'][k]:.2f}",
                f"{ts['max_particle_temperature'][k]:.2f}",
                f"{np.nanmean(ts['pressure_drop_ratio'][last]):.3f}",
                f"{np.nanmean(ts['bubble_fraction'][last]):.3f}",
                f"{np.nanmean(index[last]):.3f}", f"{np.nanmax(index[on & (run.time <= t + 1e-9)]):.3f}",
                alarm, f"{median_of(run, 'cohesion_force', k):.3g}",
                f"{median_of(run, 'repulsion_force', k, cumulative=True):.3g}",
                f"{median_of(run, 'contact_time', k, since=t - 1.0):.3g}",
                *(f"{v:.2f}" for v in hot_zones(run, t)),
                f"{1e3 * heated_height(run, t):.1f}"])
    with open(args.output, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
    for r in [header] + rows:
        print("  ".join(str(v).ljust(w) for v, w in zip(r, widths) if v is not r[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
