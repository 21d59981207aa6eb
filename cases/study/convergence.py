#!/usr/bin/python3
"""The time-step check of docs/paper.md §2: the same paper case over its first seconds of gas
at the paper's Δt and at the step the study uses, beside other seeds at the study's step (the
scatter that counts as "the same"). Compares, in windows of WINDOW seconds from gas-on:
agglomerate count, spheres in agglomerates, ΔP/(W/A), bubble fraction, mean particle
temperature, and the particle- and gas-temperature profiles in the bottom 10 mm.

usage: convergence.py REFERENCE_DIR STUDY_DIR SEED_DIR... -o OUT_DIR [--window 0.5] [--until 2]
Writes OUT_DIR/timestep_check.csv (one row per window and run) and timestep_check.png, and
prints for each quantity whether |study − reference| stays within the seed scatter, the
largest |seed − study| over the seeds (or within 5 % of the reference, of its rise above 368.15 K for a temperature,
where the scatter is smaller).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "client", "python"))
from hotbed.report import load_run  # noqa: E402

QUANTITIES = [("agglomerate_count", "agglomerates"),
              ("particles_in_agglomerates", "spheres in agglomerates"),
              ("pressure_drop_ratio", "ΔP/(W/A)"),
              ("bubble_fraction", "bubble fraction"),
              ("mean_particle_temperature", "mean particle temperature [K]")]
BOTTOM = 0.010  # m: the profiles are compared in the bottom 10 mm, where the gas gives its heat
START_K = 368.15  # the paper's spheres start at their softening point


def windows(run, width, until):
    """Window means of each quantity and of the bottom profiles, from gas-on."""
    out = []
    on = run.gas_on()
    z, gas = run.profiles["gas_temperature"]
    _, solid = run.profiles["particle_temperature"]
    low = z <= BOTTOM
    for start in np.arange(0.0, until - 1e-9, width):
        pick = on & (run.time > start) & (run.time <= start + width + 1e-9)
        row = {"from_s": start, "to_s": start + width}
        for name, _ in QUANTITIES:
            row[name] = float(np.nanmean(run.timeseries[name][pick]))
        row["gas_temperature_bottom"] = float(np.nanmean(gas[pick][:, low]))
        held = solid[pick][:, low]
        row["particle_temperature_bottom"] = float(np.nanmean(np.where(held > 0, held, np.nan)))
        out.append(row)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reference")
    parser.add_argument("study")
    parser.add_argument("seeds", nargs="+")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--window", type=float, default=0.5)
    parser.add_argument("--until", type=float, default=2.0)
    args = parser.parse_args(argv)
    runs = {"reference": load_run(args.reference), "study": load_run(args.study)}
    seed_keys = ["seed"] + [f"seed {i + 2}" for i in range(len(args.seeds) - 1)]
    for key, path in zip(seed_keys, args.seeds):
        runs[key] = load_run(path)
    until = min(args.until, *(float(r.time[-1]) for r in runs.values()))
    table = {k: windows(r, args.window, until) for k, r in runs.items()}
    os.makedirs(args.output, exist_ok=True)
    names = [n for n, _ in QUANTITIES] + ["gas_temperature_bottom", "particle_temperature_bottom"]
    with open(os.path.join(args.output, "timestep_check.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "label", "from_s", "to_s"] + names)
        for key, rows in table.items():
            for row in rows:
                w.writerow([key, runs[key].label, f"{row['from_s']:.2f}", f"{row['to_s']:.2f}"]
                           + [f"{row[n]:.6g}" for n in names])
    labels = dict(QUANTITIES, gas_temperature_bottom="gas temperature, z < 10 mm [K]",
                  particle_temperature_bottom="particle temperature, z < 10 mm [K]")
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 2.1 * len(names)), sharex=True)
    verdicts = []
    for ax, name in zip(axes, names):
        for key, rows in table.items():
            mid = [0.5 * (r["from_s"] + r["to_s"]) for r in rows]
            ax.plot(mid, [r[name] for r in rows], "o-", label=runs[key].label)
        ax.set_ylabel(labels[name], fontsize=8)
        ax.grid(alpha=0.3)
        ref = np.array([r[name] for r in table["reference"]])
        study = np.array([r[name] for r in table["study"]])
        scatter = np.max([np.abs(np.array([r[name] for r in table[k]]) - study)
                          for k in seed_keys], axis=0)
        # 5 % of the quantity, or for a temperature of its rise since the start
        scale = np.abs(ref - START_K) if "temperature" in name else np.abs(ref)
        allowed = np.maximum(scatter, 0.05 * scale)
        ok = bool(np.all(np.abs(study - ref) <= allowed))
        verdicts.append((name, ok, np.abs(study - ref), allowed))
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("time since gas-on [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "timestep_check.png"), dpi=110)
    for name, ok, diff, allowed in verdicts:
        print(f"{name:30s} {'within' if ok else 'OUTSIDE'}  |study-ref| = "
              f"{np.array2string(diff, precision=3)}  allowed = "
              f"{np.array2string(allowed, precision=3)}")
    return 0 if all(ok for _, ok, _, _ in verdicts) else 1


if __name__ == "__main__":
    sys.exit(main())
