"""Plots of a hotbed results.h5 (DESIGN.md §4) with matplotlib.

    python3 -m hotbed.plots results.h5 -o overview.png

draws the time series the engine writes today: contacts, kinetic energy, agglomerates and the
largest agglomerate, with the settling phase shaded.
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_timeseries(path):
    """The /timeseries datasets of a results file as a dict of numpy arrays."""
    with h5py.File(path, "r") as f:
        return {name: np.asarray(f["timeseries"][name]) for name in f["timeseries"]}


def plot_overview(results, output, title=None):
    """Writes an overview figure of results.h5 to `output` (PNG, PDF, …): contacts, kinetic
    energy and agglomerates, and with gas the pressure-drop ratio and the bubble fraction."""
    ts = read_timeseries(results)
    t = ts["time"]
    panels = [
        ("contacts", "sphere–sphere contacts", "linear"),
        ("kinetic_energy", "kinetic energy [J]", "log"),
        ("agglomerate_count", "agglomerates (≥ 2 spheres)", "linear"),
        ("largest_agglomerate", "largest agglomerate [spheres]", "linear"),
    ]
    if "pressure_drop_ratio" in ts:  # a case with gas: how well the bed is fluidized
        panels += [
            ("pressure_drop_ratio", "ΔP / (bed weight / area)", "linear"),
            ("bubble_fraction", "bubble fraction (ε > 0.8 in the bed)", "linear"),
        ]
    rows = len(panels) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(10, 3.25 * rows), sharex=True)
    settling = ts["phase"] == 0 if "phase" in ts else np.zeros_like(t, dtype=bool)
    for ax, (name, label, scale) in zip(axes.flat, panels):
        values = ts[name]
        if scale == "log":
            values = np.where(values > 0, values, np.nan)
        ax.plot(t, values, lw=1.2)
        ax.set_yscale(scale)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if settling.any():
            ax.axvspan(t[settling].min(), t[settling].max(), color="0.9", zorder=0)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title or str(results))
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", help="results.h5")
    parser.add_argument("-o", "--output", default="overview.png", help="image file to write")
    parser.add_argument("--title", default=None)
    args = parser.parse_args(argv)
    plot_overview(args.results, args.output, args.title)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
