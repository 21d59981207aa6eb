#!/usr/bin/python3
"""The paper's bed one sphere thick beside the same bed 10 mm thick (docs/paper.md §8): at each
time since gas-on, agglomerates per 1000 spheres, the share of spheres in them, the largest,
ΔP/(W/A) and the bubble fraction (means over the half second up to the time), and the mean
particle temperature's rise since gas-on.

The bed one sphere thick is read from the study's figure tables (docs/figures/paper/
fig3_agglomerate_count.csv, fig7_fluidization.csv and run_summary.csv, run p110); the 3-D bed
from its results.h5 (cases/paper3d_110C.json, `hotbed run` in RUN_DIR).

usage: thickness_comparison.py RUN_DIR FIGURES_DIR -o OUT_PREFIX [--times 0.5,1,2,3]
writes OUT_PREFIX.csv and OUT_PREFIX.md
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "client", "python"))
from hotbed.report import load_run  # noqa: E402

FLAT_RUN = "p110"
FLAT_SPHERES = 5000
WINDOW = 0.5  # s: ΔP/(W/A) and bubbles are means over this long up to each time


def table(path, run):
    """The rows of a figure table for one run, as columns of floats."""
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["run"] == run]
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k not in ("run", "label")}


def flat_at(figures, t):
    count = table(os.path.join(figures, "fig3_agglomerate_count.csv"), FLAT_RUN)
    fluid = table(os.path.join(figures, "fig7_fluidization.csv"), FLAT_RUN)
    k = int(np.searchsorted(count["time_s"], t + 1e-9)) - 1
    pick = (fluid["time_s"] > t - WINDOW + 1e-9) & (fluid["time_s"] <= t + 1e-9)
    summary = table(os.path.join(figures, "run_summary.csv"), FLAT_RUN)
    at = np.nonzero(np.abs(summary["time_s"] - t) < 1e-6)[0]
    start = 368.15  # the spheres start at their softening point
    return {"agglomerates_per_1000": 1000 * count["agglomerate_count"][k] / FLAT_SPHERES,
            "in_agglomerates_share": (summary["in_agglomerates"][at[0]] / FLAT_SPHERES
                                      if at.size else float("nan")),
            "largest": summary["largest"][at[0]] if at.size else float("nan"),
            "dp_ratio": float(np.mean(fluid["pressure_drop_ratio"][pick])),
            "bubble_fraction": float(np.mean(fluid["bubble_fraction"][pick])),
            "mean_t_rise_k": summary["mean_t_k"][at[0]] - start if at.size else float("nan")}


def thick_at(run, t):
    ts = run.timeseries
    time = run.time
    spheres = sum(s["count"] for s in run.case["particles"]["species"])
    k = int(np.searchsorted(time, t + 1e-9)) - 1
    pick = run.gas_on() & (time > t - WINDOW + 1e-9) & (time <= t + 1e-9)
    return {"agglomerates_per_1000": 1000 * ts["agglomerate_count"][k] / spheres,
            "in_agglomerates_share": ts["particles_in_agglomerates"][k] / spheres,
            "largest": float(ts["largest_agglomerate"][k]),
            "dp_ratio": float(np.mean(ts["pressure_drop_ratio"][pick])),
            "bubble_fraction": float(np.mean(ts["bubble_fraction"][pick])),
            "mean_t_rise_k": float(ts["mean_particle_temperature"][k]) - 368.15}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run")
    parser.add_argument("figures")
    parser.add_argument("-o", "--out", required=True)
    parser.add_argument("--times", default="0.5,1,2,3")
    args = parser.parse_args()
    run = load_run(args.run)
    end = float(run.time[-1])
    times = [float(t) for t in args.times.split(",") if float(t) <= end + 1e-9]
    keys = ["agglomerates_per_1000", "in_agglomerates_share", "largest", "dp_ratio",
            "bubble_fraction", "mean_t_rise_k"]
    rows = []
    for t in times:
        for bed, values in (("1 mm, one sphere thick", flat_at(args.figures, t)),
                            ("10 mm, 3-D grid", thick_at(run, t))):
            rows.append([f"{t:g}", bed] + [values[k] for k in keys])
    with open(args.out + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "bed"] + keys)
        for r in rows:
            w.writerow(r[:2] + [f"{v:.4g}" for v in r[2:]])
    with open(args.out + ".md", "w") as f:
        f.write("| t [s] | bed | agglomerates per 1000 spheres | share in agglomerates | "
                "largest | ΔP/(W/A) | bubble fraction | mean T rise [K] |\n")
        f.write("|---|---|---|---|---|---|---|---|\n")
        def cell(value, text):
            return "—" if np.isnan(value) else text.format(value)

        for r in rows:
            f.write(f"| {r[0]} | {r[1]} | {r[2]:.1f} | {cell(100 * r[3], '{:.1f} %')} | "
                    f"{cell(r[4], '{:.0f}')} | {r[5]:.3f} | {r[6]:.3f} | "
                    f"{cell(r[7], '{:.2f}')} |\n")
    print(open(args.out + ".md").read())


if __name__ == "__main__":
    main()
