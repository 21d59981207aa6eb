#!/usr/bin/python3
"""The pressure-drop curve of the reference bed (PHYSICS.md §8, §9 item 9; docs/validation.md):
the settled bed is fluidized with a rising and then a falling superficial velocity, each held
for --segment seconds, one `hotbed run` per velocity, each started from the state the last one
left (its checkpoint as start state, the gas field with it).
Writes umf_curve.csv and umf_curve.png to OUT_DIR and prints the measured minimum fluidization
velocity: where the fixed-bed branch of the falling curve (ΔP = a U + b U², fitted to the
points below 90 % of the plateau) reaches the plateau: the mean ΔP of the falling branch from
0.6 m/s up. The plateau comes from the falling branch because the rising one carries the
overshoot of lifting a packed bed against its walls (and the start-up of each velocity step).

usage: umf_curve.py HOTBED_CLI SOURCE_DIR OUT_DIR [--segment 0.2] [--threads 2] [--analyse-only]
                   [--set FIELD=VALUE ...] [--case reference_bed_3d.json --rising 0.1,0.2,…
                   --falling …,0.1 --plateau-from 0.45 --tolerance 0.05]
--case names another bed of cases/validation/ (the 3-D reference bed, docs/validation.md §15);
its speeds, the plateau's start and the tolerance on plateau/(W/A) go with it.
--set passes case overrides to every segment, e.g. --set gas.voidage_model=VOIDAGE_MODEL_MONOLAYER_3D
for the curve with the monolayer's 3-D voidage.
Fails (exit 1) when the plateau is not within 10 % of the bed weight per area or the measured
Umf is outside 0.1–0.6 m/s.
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

RISING = [0.10, 0.20, 0.30, 0.40, 0.45, 0.50, 0.55, 0.60, 0.70, 0.80]
FALLING = [0.70, 0.60, 0.55, 0.50, 0.45, 0.40, 0.30, 0.20, 0.10]
PLATEAU_FROM = 0.60  # m/s: the falling branch is fluidized from here on
PAPER_UMF = 0.187   # m/s, the study's value
WEN_YU_UMF = 0.189  # m/s, PHYSICS.md §8 (hot air, Sauter diameter 0.922 mm)
SAUTER = 0.922e-3   # m
MU, RHO = 1.85e-5, 0.9213  # Pa s, kg/m³: the case's gas (table viscosity, ideal gas at 110 °C)


def speeds_list(text):
    return [float(u) for u in text.split(",")]


def run_segments(cli, case, out, segment, threads, overrides=(), speeds=RISING + FALLING):
    """One `hotbed run` per velocity, each in its own folder: the first settles the bed, each
    later one starts from the state the one before left (spheres and gas,
    start_state.checkpoint_path; a restart may not change the velocity). Returns the speeds and
    the segments' results files, in order."""
    results, previous = [], None
    for k, u in enumerate(speeds):
        run_dir = os.path.join(out, "run", f"segment_{k:02d}")
        command = [cli, "run", case, "-o", run_dir, "--threads", str(threads), "--json",
                   "--set", f"gas.inlet_superficial_velocity_m_per_s={u}",
                   "--set", f"numerics.duration_s={segment:.6f}",
                   "--set", "output.snapshot_interval_s=0"]
        for override in overrides:
            command += ["--set", override]
        if previous:
            command += ["--set", f"start_state.checkpoint_path={previous}",
                        "--set", "start_state.gas=true", "--set", "settling.enabled=false"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"segment {k} (U = {u} m/s) failed:\n{done.stdout[-2000:]}{done.stderr}")
        print(f"U = {u:.2f} m/s done ({k + 1}/{len(speeds)})", flush=True)
        # Absolute: a relative start state is read from the case file's folder.
        previous = os.path.abspath(os.path.join(run_dir, "checkpoint.h5"))
        results.append(os.path.join(run_dir, "results.h5"))
    return speeds, results


def ergun_umf(weight_per_area, height, eps):
    """The model's own Ergun estimate: ΔP/H of the packed bed equals W/(A H) at U."""
    a = 150 * MU * (1 - eps) ** 2 / (eps ** 3 * SAUTER ** 2)
    b = 1.75 * RHO * (1 - eps) / (eps ** 3 * SAUTER)
    g = weight_per_area / height
    return (-a + math.sqrt(a * a + 4 * b * g)) / (2 * b)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("source")
    parser.add_argument("out")
    parser.add_argument("--segment", type=float, default=0.2)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--set", action="append", default=[], dest="overrides",
                        help="a case override for every segment (repeatable)")
    parser.add_argument("--analyse-only", action="store_true",
                        help="use OUT_DIR/run/results.h5 of an earlier run")
    parser.add_argument("--case", default="reference_bed_fluidization.json",
                        help="a case of cases/validation/")
    parser.add_argument("--rising", type=speeds_list, default=RISING)
    parser.add_argument("--falling", type=speeds_list, default=FALLING)
    parser.add_argument("--plateau-from", type=float, default=PLATEAU_FROM)
    parser.add_argument("--tolerance", type=float, default=0.10,
                        help="on plateau/(W/A) - 1")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    case = os.path.join(args.source, "cases", "validation", args.case)
    with open(case) as f:
        spec = json.load(f)
    rising, falling = args.rising, args.falling
    if args.analyse_only:
        speeds = rising + falling
        results = [os.path.join(args.out, "run", f"segment_{k:02d}", "results.h5")
                   for k in range(len(speeds))]
    else:
        speeds, results = run_segments(args.cli, case, args.out, args.segment, args.threads,
                                       args.overrides, rising + falling)

    rows, weights = [], []
    for k, (u, path) in enumerate(zip(speeds, results)):
        with h5py.File(path) as f:
            t = f["timeseries/time"][:]
            dp = f["timeseries/pressure_drop"][:]
            ratio = f["timeseries/pressure_drop_ratio"][:]
            height = f["timeseries/bed_height"][:]
            if k == 0:  # the packed bed: the first segment's height at the end of settling
                settle = json.loads(f.attrs["case_json"])["settling"]["duration_s"]
                packed = float(height[np.searchsorted(t, settle)])
        weights.append(np.nanmedian(dp / ratio))
        # The last two thirds of the segment: the start-up of the new velocity is over.
        window = t > t[-1] - 2 * args.segment / 3 + 1e-9
        rows.append((u, "rising" if k < len(rising) else "falling", float(np.mean(dp[window])),
                     float(np.mean(height[window]))))
    weight = float(np.median(weights))  # W/A [Pa] of this bed
    with open(os.path.join(args.out, "umf_curve.csv"), "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["superficial_velocity_m_per_s", "branch", "pressure_drop_pa", "bed_height_m"])
        w.writerows(rows)

    plateau = float(np.mean([r[2] for r in rows
                             if r[1] == "falling" and r[0] >= args.plateau_from - 1e-9]))
    fixed = [(r[0], r[2]) for r in rows if r[1] == "falling" and r[2] < 0.9 * plateau]
    us = np.array([x[0] for x in fixed])
    dps = np.array([x[1] for x in fixed])
    coef, *_ = np.linalg.lstsq(np.stack([us, us * us], axis=1), dps, rcond=None)
    a, b = coef
    umf = (-a + math.sqrt(a * a + 4 * b * plateau)) / (2 * b) if b > 0 else plateau / a
    # Packed-bed voidage from the settled height: solid volume over the box below it.
    solid = sum(s["count"] * math.pi / 6 * s["diameter_m"] ** 3
                for s in spec["particles"]["species"])
    geometry = spec["geometry"]
    eps = 1 - solid / (geometry["width_m"] * geometry["thickness_m"] * packed)
    umf_ergun = ergun_umf(weight, packed, eps)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for branch, marker in (("rising", "o-"), ("falling", "s--")):
        pts = [(r[0], r[2]) for r in rows if r[1] == branch]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker, label=f"{branch} velocity")
    ax.axhline(weight, color="k", lw=0.8, label=f"W/A = {weight:.1f} Pa")
    ax.axhline(plateau, color="gray", lw=0.8, ls="--", label=f"plateau (falling) {plateau:.1f} Pa")
    grid = np.linspace(0, umf, 50)
    ax.plot(grid, a * grid + b * grid ** 2, ":", color="gray", label="fixed-bed fit (falling)")
    marks = ((WEN_YU_UMF, "Wen–Yu", "tab:green", 0.45), (umf_ergun, "model Ergun", "tab:purple",
             0.04), (umf, "measured", "tab:blue", 0.45))
    if args.case == "reference_bed_fluidization.json":  # the paper's bed, one sphere thick
        marks = ((PAPER_UMF, "paper", "tab:red", 0.04),) + marks
    for value, text, color, height in marks:  # neighbours labelled at two heights
        ax.axvline(value, color=color, lw=0.9, ls="-.")
        ax.text(value, height * weight, f" {text} {value:.3f}", rotation=90, color=color,
                va="bottom", fontsize=8)
    ax.set_xlabel("superficial gas velocity U [m/s]")
    ax.set_ylabel("pressure drop ΔP [Pa]")
    spheres = sum(s["count"] for s in spec["particles"]["species"])
    cells_y = spec["gas"].get("cells_y", 1)
    ax.set_title(f"{spec['name']}: ΔP–U, {spheres} PE spheres, "
                 f"{geometry['width_m'] * 1e3:g} × {geometry['thickness_m'] * 1e3:g} mm"
                 + (f", {cells_y} cells thick" if cells_y > 1 else ""))
    ax.set_ylim(0, 1.25 * max(weight, max(r[2] for r in rows)))
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "umf_curve.png"), dpi=120)

    summary = {"weight_per_area_pa": weight, "plateau_pa": plateau, "packed_height_m": packed,
               "packed_voidage": eps, "umf_measured_m_per_s": umf, "umf_ergun_m_per_s": umf_ergun,
               "umf_paper_m_per_s": PAPER_UMF, "umf_wen_yu_m_per_s": WEN_YU_UMF}
    print(json.dumps(summary))
    ok = abs(plateau / weight - 1) < args.tolerance and 0.1 < umf < 0.6
    if args.case != "reference_bed_fluidization.json":  # against the model's own Ergun
        ok = ok and abs(umf / umf_ergun - 1) <= 0.10
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
