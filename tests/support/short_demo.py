"""The demo bed made short for the tests that restart, kill or move jobs (gas, heat and
bridges on; 0.05 s of settling and 0.05 s with gas; a checkpoint every 10 ms), and its results'
time series read back for bit-for-bit comparisons."""
import h5py
import numpy as np

SHORT_DEMO = {"settling.duration_s": 0.05, "numerics.duration_s": 0.05,
              "output.checkpoint_interval_s": 0.01, "output.snapshot_interval_s": 0.025}

# The columns compared between a run and its reference.
COMPARED_COLUMNS = ("time", "kinetic_energy", "contacts", "agglomerate_count",
                    "mean_particle_temperature", "pressure_drop")


def series(path, name):
    """/timeseries/<name> of a results.h5 as an array."""
    with h5py.File(path, "r") as f:
        return np.asarray(f["timeseries"][name])
