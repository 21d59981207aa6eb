#!/usr/bin/python3
"""Convergence of the agglomerate count with the DEM step (docs/paper.md §2): runs of one case
at several steps, several seeds each, compared by their window means from gas-on.

usage: step_convergence.py --run DT=DIR [--run DT=DIR ...] -o OUT_DIR [--window 1.5:2.0]
                           [--reference 5e-7] [--floor 0.10] [--name NAME] [--previous CSV]

--previous takes the rows of an earlier table's CSV (same window) as runs too, so that a table
grows as its runs finish without keeping the earlier results files; a --run of the same run
folder name replaces its row.

For each step: the mean, smallest and largest over its seeds of the agglomerates and the spheres
in agglomerates averaged over the window (seconds from gas-on). A step is converged when its
mean lies within the reference step's seed scatter of the reference mean (the largest distance
of a reference seed from the reference mean) or within FLOOR of it, whichever is larger. Writes
OUT_DIR/NAME.csv (one row per run) and NAME.md (the table with the verdicts), prints the table;
exits 1 when a step is not converged.
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "client", "python"))
from hotbed.report import load_run  # noqa: E402

QUANTITIES = [("agglomerate_count", "agglomerates"),
              ("particles_in_agglomerates", "spheres in agglomerates")]


def window_means(path, start, end):
    run = load_run(path)
    on = run.gas_on()
    t = run.time - run.time[on][0] if on.any() else run.time
    pick = on & (t > start + 1e-9) & (t <= end + 1e-9)
    if not pick.any():
        raise SystemExit(f"{path}: no frame between {start} and {end} s after gas-on")
    return {name: float(np.mean(run.timeseries[name][pick])) for name, _ in QUANTITIES}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="append", default=[], help="DT=DIR")
    parser.add_argument("--previous", action="append", default=[],
                        help="an earlier table's CSV whose rows count as runs")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--window", default="1.5:2.0", help="FROM:TO seconds after gas-on")
    parser.add_argument("--reference", default="5e-7", help="the step the others are judged by")
    parser.add_argument("--floor", type=float, default=0.10)
    parser.add_argument("--name", default="step_convergence")
    args = parser.parse_args(argv)
    start, end = (float(x) for x in args.window.split(":"))
    by_step = defaultdict(list)
    rows = []
    given = {os.path.basename(os.path.normpath(item.split("=", 1)[1])) for item in args.run}
    for table in args.previous:
        with open(table, newline="") as f:
            for row in csv.DictReader(f):
                if os.path.basename(os.path.normpath(row["run"])) in given:
                    continue
                means = {n: float(row[n]) for n, _ in QUANTITIES}
                by_step[row["dt_s"]].append(means)
                rows.append({"dt_s": row["dt_s"], "run": row["run"], **means})
    for item in args.run:
        dt, path = item.split("=", 1)
        means = window_means(path, start, end)
        by_step[dt].append(means)
        rows.append({"dt_s": dt, "run": path, **means})
    if not rows:
        raise SystemExit("no runs: give --run DT=DIR or --previous CSV")
    if args.reference not in by_step:
        raise SystemExit(f"--reference {args.reference}: no run at that step")
    os.makedirs(args.output, exist_ok=True)
    with open(os.path.join(args.output, args.name + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["dt_s", "run"] + [n for n, _ in QUANTITIES])
        w.writeheader()
        w.writerows(rows)
    ref = {n: np.array([m[n] for m in by_step[args.reference]]) for n, _ in QUANTITIES}
    allowed = {n: max(np.max(np.abs(v - v.mean())), args.floor * v.mean()) for n, v in ref.items()}
    lines = [f"| Δt [s] | seeds | " + " | ".join(f"{label}, {start:g}–{end:g} s: mean (range)"
                                                 for _, label in QUANTITIES) + " | verdict |",
             "|---|---|" + "---|" * len(QUANTITIES) + "---|"]
    all_ok = True
    for dt in sorted(by_step, key=float):
        cells, ok = [], True
        for name, _ in QUANTITIES:
            v = np.array([m[name] for m in by_step[dt]])
            diff = v.mean() - ref[name].mean()
            ok = ok and abs(diff) <= allowed[name]
            cells.append(f"{v.mean():.1f} ({v.min():.0f}–{v.max():.0f}), "
                         f"{100 * diff / ref[name].mean():+.0f} %")
        verdict = "reference" if dt == args.reference else ("converged" if ok else "**not**")
        all_ok = all_ok and ok
        lines.append(f"| {dt} | {len(by_step[dt])} | " + " | ".join(cells) + f" | {verdict} |")
    lines.append("")
    lines.append("Allowed distance from the reference mean: " + ", ".join(
        f"{label} {allowed[n]:.1f}" for n, label in QUANTITIES) +
        f" (the reference seeds' scatter or {100 * args.floor:.0f} %, whichever is larger).")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.output, args.name + ".md"), "w") as f:
        f.write(text)
    print(text)
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
