#!/usr/bin/python3
"""A shortened study on a reduced bed (docs/paper.md): the bed settled once, two inlet
temperatures and the translation-only variant started from it (start_state.checkpoint_path),
then `python3 -m hotbed.report` over the three. Checks that every figure the runs hold data
for is written as PNG and CSV, that the three runs share their first frame, and that the hotter
inlet heats the bed more.

usage: study_report.py HOTBED_CLI SOURCE_DIR OUT_DIR
"""
import csv
import os
import shutil
import subprocess
import sys

CLI, SOURCE, OUT = sys.argv[1:4]
PAPER = os.path.join(SOURCE, "cases", "paper_110C.json")
# 800 spheres in a 20 mm slice of the paper's bed, 7 × 30 cells.
REDUCED = ["particles.species[0].count=400", "particles.species[1].count=400",
           "geometry.width_m=0.02", "geometry.height_m=0.09", "gas.cells_x=7", "gas.cells_z=30",
           "numerics.dem_time_step_s=4e-6", "settling.duration_s=0.5",
           "output.snapshot_interval_s=0.25", "output.checkpoint_interval_s=0"]
DURATION = 1.5  # s of gas


def run(name, *sets):
    out = os.path.join(OUT, name)
    command = [CLI, "run", PAPER, "-o", out, "--threads", "2"]
    for s in REDUCED + list(sets):
        command += ["--set", s]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{name}: {done.stdout}{done.stderr}")
    return out


def main():
    settled = run("settled", "numerics.duration_s=0")
    start = ["settling.enabled=false", f"numerics.duration_s={DURATION}",
             f"start_state.checkpoint_path={os.path.join(settled, 'checkpoint.h5')}"]
    runs = [run("t110", *start), run("t130", *start, "gas.inlet_temperature_k=403.15"),
            run("t130_frozen", *start, "gas.inlet_temperature_k=403.15",
                "agglomerates.frozen_rotation=true")]
    figures = os.path.join(OUT, "figures")
    shutil.rmtree(figures, ignore_errors=True)  # only this run's figures are counted
    env = dict(os.environ, PYTHONPATH=os.path.join(SOURCE, "client", "python"))
    done = subprocess.run([sys.executable, "-m", "hotbed.report", *runs, "-o", figures,
                           "--snapshot-times", "0.5,1.5", "--mass-time", "1.5", "--force-time",
                           "1.5", "--contact-time-at", "1.5", "--window", "0.5"],
                          capture_output=True, text=True, env=env)
    if done.returncode != 0:
        sys.exit(f"report: {done.stdout}{done.stderr}")
    written = set(os.listdir(figures))
    expected = {f"{name}.{ext}" for ext in ("png", "csv") for name in [
        "fig2_temperature_profiles", "fig3_agglomerate_count", "fig4_mass_distribution",
        "fig5_force_distributions", "fig6_contact_time", "fig7_fluidization"]}
    missing = expected - written
    snapshots = [f for f in written if f.startswith("fig1_snapshots_") and f.endswith(".png")]
    failures = []
    if missing:
        failures.append(f"missing figures: {sorted(missing)}")
    if len(snapshots) != 3:
        failures.append(f"expected 3 snapshot figures, got {sorted(snapshots)}")
    with open(os.path.join(figures, "fig2_temperature_profiles.csv")) as f:
        rows = list(csv.DictReader(f))
    by_run = {}
    for r in rows:
        if r["particle_temperature_k"]:
            by_run.setdefault(r["run"], []).append(float(r["particle_temperature_k"]))
    means = {k: sum(v) / len(v) for k, v in by_run.items()}
    hot = [v for k, v in means.items() if k == "t130"]
    cold = [v for k, v in means.items() if k == "t110"]
    print("mean particle temperature of the profiles [K]:", means)
    if not (hot and cold and hot[0] > cold[0]):
        failures.append(f"the 130 °C bed is not hotter than the 110 °C one: {means}")
    with open(os.path.join(figures, "fig3_agglomerate_count.csv")) as f:
        first = {}
        for r in csv.DictReader(f):
            first.setdefault(r["run"], r["agglomerate_count"])
    if len(set(first.values())) != 1:
        failures.append(f"the runs do not share their start: {first}")
    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(written)} files in {figures}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
