#!/usr/bin/python3
"""PHYSICS.md §9 item 13: on the reduced bed (cases/trend_100C.json … trend_130C.json: 600 PE
spheres at the inlet temperature, settled, fluidized for 3 s at 1.05 m/s by gas at 100, 110,
120 and 130 °C, bridges growing from 0.25 s after gas-on) the agglomerate count at the end
rises with the inlet temperature, 100 < 110 < 120 < 130 °C, for each of several seeds.
docs/validation.md §13 gives the design and the counts. Writes temperature_trend.csv and prints
the counts; exits 1 when the order fails for a seed.

usage: temperature_trend.py HOTBED_CLI SOURCE_DIR OUT_DIR [--seeds 7 11 23 5] [--jobs 2]
"""
import argparse
import concurrent.futures
import csv
import os
import subprocess
import sys

import h5py

TEMPERATURES = [100, 110, 120, 130]  # °C


def run(cli, source, out, seed, celsius):
    case = os.path.join(source, "cases", f"trend_{celsius}C.json")
    target = os.path.join(out, f"seed{seed}_{celsius}C")
    done = subprocess.run([cli, "run", case, "-o", target, "--threads", "1", "--json",
                           "--set", f"seed={seed}", "--set", "output.snapshot_interval_s=0"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{case} (seed {seed}) failed:\n{done.stdout[-2000:]}{done.stderr}")
    with h5py.File(os.path.join(target, "results.h5")) as f:
        ts = f["timeseries"]
        return (seed, celsius, int(ts["agglomerate_count"][-1]),
                int(ts["particles_in_agglomerates"][-1]), int(ts["sintered_pairs"][-1]),
                float(ts["mean_particle_temperature"][-1]))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("source")
    parser.add_argument("out")
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 11, 23, 5])
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(lambda st: run(args.cli, args.source, args.out, *st),
                             [(s, t) for s in args.seeds for t in TEMPERATURES]))
    with open(os.path.join(args.out, "temperature_trend.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["seed", "inlet_temperature_c", "agglomerates", "particles_in_agglomerates",
                    "sintered_pairs", "mean_particle_temperature_k"])
        w.writerows(rows)
    failed = False
    for seed in args.seeds:
        counts = [r[2] for r in rows if r[0] == seed]
        rising = all(a < b for a, b in zip(counts, counts[1:]))
        failed = failed or not rising
        print(f"seed {seed}: agglomerates at 100/110/120/130 °C = {counts}"
              f"{'' if rising else '  NOT RISING'}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
