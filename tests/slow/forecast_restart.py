#!/usr/bin/python3
"""The defluidization forecast survives a restart (docs/model.md §22): the demo bed made hot
(spheres and gas at 120 °C, bridges from 0.25 s after gas-on) agglomerates fast enough that
its index rises and the engine forecasts from about 3 s of gas. The run is made whole to 3.5 s
and split at 3.3 s, after the first forecasts, then resumed from its checkpoint; the resumed
frames' forecast, interval and index equal the whole run's bit for bit, so the fit's state
crossed the checkpoint.

usage: forecast_restart.py HOTBED_CLI SOURCE_DIR OUT_DIR
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

HOT = ["particles.species[0].temperature_k=393.15", "particles.species[1].temperature_k=393.15",
       "gas.initial_temperature_k=393.15", "gas.inlet_temperature_k=393.15",
       "bridges.start_delay_s=0.25", "numerics.dem_time_step_s=2e-6",
       "output.snapshot_interval_s=0"]
COLUMNS = ["defluidization_forecast", "defluidization_forecast_low",
           "defluidization_forecast_high", "defluidization_index", "bottom_particle_temperature"]


def run(cli, case, out, duration, restart=None):
    sets = [x for o in HOT + [f"numerics.duration_s={duration}"] for x in ("--set", o)]
    cmd = [cli, "run", case, "-o", out, "--threads", "2", *sets]
    if restart:
        cmd += ["--restart", restart]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def columns(path):
    with h5py.File(path, "r") as f:
        return {c: f["timeseries"][c][:] for c in COLUMNS + ["time"]}


def main():
    cli, source, out = sys.argv[1:4]
    case = os.path.join(source, "cases", "demo.json")
    shutil.rmtree(out, ignore_errors=True)
    whole, split = os.path.join(out, "whole"), os.path.join(out, "split")
    run(cli, case, whole, 3.5)
    run(cli, case, split, 3.3)
    before = columns(os.path.join(split, "results.h5"))
    forecasts_before = np.count_nonzero(np.isfinite(before["defluidization_forecast"]))
    assert forecasts_before > 0, "no forecast before the split: the check would prove nothing"
    run(cli, case, split, 3.5, restart=os.path.join(split, "checkpoint.h5"))
    a, b = columns(os.path.join(whole, "results.h5")), columns(os.path.join(split, "results.h5"))
    assert len(a["time"]) == len(b["time"]), (len(a["time"]), len(b["time"]))
    for c in COLUMNS:
        same = (a[c] == b[c]) | (np.isnan(a[c]) & np.isnan(b[c]))
        assert same.all(), f"{c} differs from t = {a['time'][~same][0]:.3f} s"
    after = np.count_nonzero(np.isfinite(a["defluidization_forecast"][len(before["time"]):]))
    assert after > 0, "no forecast after the split"
    print(f"{forecasts_before} frames with a forecast before the split, {after} after; the "
          "resumed run equals the whole one bit for bit")
    return 0


if __name__ == "__main__":
    sys.exit(main())
