#!/usr/bin/python3
"""A single bubble injected into a 3-D bed at minimum fluidization (docs/validation.md §16): its
rise velocity against Davidson & Harrison's u_b = 0.711 √(g D_b), the classic check of 3-D
CFD-DEM codes.

The case (cases/validation/bubble_rise_3d.json): 30,000 spheres of 2 mm in a 60 × 60 mm column,
settled (ε = 0.404), then gas at 0.65 m/s, about U_mf: the model's own Ergun gives 0.640 m/s
at that voidage (0.62–0.70 m/s for ε_mf 0.40–0.42). 0.1 s later a jet of 6 m/s through a
9 mm orifice (3 × 3 cells) in the middle of the distributor blows for 0.03 s. Below U_mf
(0.6 m/s) a weaker jet (4 m/s, 6 mm, 0.04 s) made no bubble: the packed bed took its gas.
Snapshots every 0.01 s hold the gas voidage of every cell.

In each snapshot the bubble is the largest 6-connected set of cells with ε > 0.8 below the bed
surface (the mean height of the top of the spheres' layer); its volume V is the cells' volume,
D_b = (6 V/π)^(1/3) its equivalent diameter. The rise velocity is the slope of the bubble's
nose (the top of its highest cell), as experiments track a bubble, over the snapshots from
its detachment (its lowest cell above the second layer) until the nose comes within 4 cells of
the surface; D_b is the mean over the same snapshots. Fails (exit 1) when the nose's velocity
is not within 20 % of 0.711 √(g D_b). The centroid's velocity is printed beside it: the bubble
loses gas to the emulsion as it rises (its D_b falls from about 16 to 7 mm), its bottom
closes faster than its nose moves, and the centroid runs ahead of the nose (docs/validation.md
§16 has both, and their change with the ε threshold).
The wall correction of Wallis (1.2 exp(−1.49 D_b/D_t), D_t the column width) is printed beside
it: at D_b/D_t ≈ 0.25 it is 0.83, so the unbounded value is still the one to meet within 20 %.

usage: bubble_rise.py HOTBED_CLI SOURCE_DIR OUT_DIR [--threads 2] [--analyse-only]
Writes bubble_rise.csv (time, centroid height, equivalent diameter) and bubble_rise.png.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np

THRESHOLD = 0.8  # ε above which a cell is bubble (the statistics' bubble_fraction threshold)
G = 9.81


def run(cli, source, out, threads):
    case = os.path.join(source, "cases", "validation", "bubble_rise_3d.json")
    done = subprocess.run([cli, "run", case, "-o", os.path.join(out, "run"), "--threads",
                           str(threads), "--json"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"the bubble run failed:\n{done.stdout[-2000:]}{done.stderr}")


def largest_component(mask):
    """The largest 6-connected set of True cells of a (nz, ny, nx) mask, as a mask."""
    label = np.zeros(mask.shape, dtype=np.int32)
    best, best_size, current = 0, 0, 0
    for start in zip(*np.nonzero(mask)):
        if label[start]:
            continue
        current += 1
        stack, size = [start], 0
        label[start] = current
        while stack:
            k, j, i = stack.pop()
            size += 1
            for dk, dj, di in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)):
                n = (k + dk, j + dj, i + di)
                if all(0 <= n[a] < mask.shape[a] for a in range(3)) and mask[n] and not label[n]:
                    label[n] = current
                    stack.append(n)
        if size > best_size:
            best, best_size = current, size
    return label == best if best else np.zeros(mask.shape, dtype=bool)


def analyse(results):
    rows = []
    with h5py.File(results) as f:
        case = json.loads(f.attrs["case_json"])
        jet = case["gas"]["jet"]
        settling = case["settling"]
        gas_on = settling["duration_s"] if settling.get("enabled", True) else 0.0
        width = case["geometry"]["width_m"]
        for name in sorted(f["snapshots"]):
            snap = f["snapshots"][name]
            t = float(snap.attrs["time"]) - gas_on
            if "gas" not in snap or t < jet["start_s"]:
                continue
            g = snap["gas"]
            nx, ny, nz = (int(g.attrs[k]) for k in ("nx", "ny", "nz"))
            dx, dy, dz = g.attrs["width"] / nx, g.attrs["thickness"] / ny, g.attrs["height"] / nz
            eps = g["voidage"][:].reshape(nz, ny, nx)  # index i + nx (j + ny k)
            # The bed surface: the mean height of the spheres' top 2 %.
            z = snap["position"][:, 2]
            surface = float(np.mean(np.sort(z)[-max(1, len(z) // 50):]))
            below = (np.arange(nz) + 1) * dz <= surface
            mask = (eps > THRESHOLD) & below[:, None, None]
            bubble = largest_component(mask)
            cells = int(bubble.sum())
            if cells == 0:
                continue
            ks = np.nonzero(bubble)[0]
            centroid = float(np.mean((ks + 0.5) * dz))
            diameter = (6 * cells * dx * dy * dz / math.pi) ** (1 / 3)
            rows.append({"time_s": t, "centroid_m": centroid, "diameter_m": diameter,
                         "bottom_m": float(ks.min() * dz), "top_m": float((ks.max() + 1) * dz),
                         "surface_m": surface, "dz": dz})
    # From detachment until the top nears the surface.
    window = [r for r in rows if r["bottom_m"] >= 2 * r["dz"] - 1e-12
              and r["top_m"] <= r["surface_m"] - 4 * r["dz"] + 1e-12]  # the nose's window
    return rows, window, width


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("source")
    parser.add_argument("out")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--analyse-only", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if not args.analyse_only:
        run(args.cli, args.source, args.out, args.threads)
    rows, window, column = analyse(os.path.join(args.out, "run", "results.h5"))
    with open(os.path.join(args.out, "bubble_rise.csv"), "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["time_s", "nose_m", "centroid_m", "diameter_m", "in_fit"])
        for r in rows:
            w.writerow([f"{r['time_s']:.4f}", f"{r['top_m']:.5f}", f"{r['centroid_m']:.5f}",
                        f"{r['diameter_m']:.5f}", int(r in window)])
    if len(window) < 3:
        print(json.dumps({"error": "fewer than three snapshots of a detached bubble",
                          "snapshots": len(rows), "in_window": len(window)}))
        sys.exit(1)
    t = np.array([r["time_s"] for r in window])
    nose = np.array([r["top_m"] for r in window])
    zc = np.array([r["centroid_m"] for r in window])
    velocity = float(np.polyfit(t, nose, 1)[0])
    centroid_velocity = float(np.polyfit(t, zc, 1)[0])
    diameter = float(np.mean([r["diameter_m"] for r in window]))
    davidson = 0.711 * math.sqrt(G * diameter)
    wallis = 1.2 * math.exp(-1.49 * diameter / column) if diameter / column > 0.125 else 1.0

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot([r["time_s"] for r in rows], [r["top_m"] * 1e3 for r in rows], "o",
            color="0.6", label="bubble nose")
    ax.plot(t, nose * 1e3, "o", color="tab:blue", label="detached (fitted)")
    fit = np.polyfit(t, nose, 1)
    ax.plot(t, np.polyval(fit, t) * 1e3, "-", color="tab:blue",
            label=f"fit: {velocity:.3f} m/s")
    ax.plot([r["time_s"] for r in rows], [r["centroid_m"] * 1e3 for r in rows], ".",
            color="tab:gray", label=f"centroid ({centroid_velocity:.3f} m/s detached)")
    ax.plot(t, (nose[0] + davidson * (t - t[0])) * 1e3, "--", color="tab:red",
            label=f"0.711 √(g D_b) = {davidson:.3f} m/s (D_b {diameter * 1e3:.1f} mm)")
    ax.set_xlabel("time since gas-on [s]")
    ax.set_ylabel("height [mm]")
    ax.set_title("A bubble injected into a 3-D bed at U ≈ U_mf")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "bubble_rise.png"), dpi=120)

    summary = {"rise_velocity_m_per_s": velocity, "centroid_velocity_m_per_s": centroid_velocity,
               "bubble_diameter_m": diameter,
               "davidson_harrison_m_per_s": davidson, "ratio": velocity / davidson,
               "wallis_wall_factor": wallis, "snapshots_fitted": len(window)}
    print(json.dumps(summary))
    sys.exit(0 if abs(velocity / davidson - 1) <= 0.20 else 1)


if __name__ == "__main__":
    main()
