"""Writes the calibration bed of the cost model (src/hotbed/sim/cost_model.cpp): the last
snapshot of `hotbed run cases/calibration/settle_2000.json -o DIR` as a particle CSV.

usage: /usr/bin/python3 cases/calibration/make_packed_bed.py DIR/results.h5 > packed_2000.csv
"""
import sys

import h5py

with h5py.File(sys.argv[1], "r") as f:
    last = sorted(f["snapshots"].keys())[-1]
    snap = f["snapshots"][last]
    x, r = snap["position"][()], snap["radius"][()]
    print("# 2000 spheres settled 0.4 s in a 30 x 1 x 90 mm bed (settle_2000.json), t = %.4f s"
          % snap.attrs["time"])
    print("x,y,z,diameter")
    for p, radius in zip(x, r):
        print("%.9e,%.9e,%.9e,%.6e" % (p[0], p[1], p[2], 2 * radius))
