#!/usr/bin/python3
"""The defluidization alarm of docs/paper.md §5 recomputed from the frames the figures hold
(the CSVs of Figs. 7–9: run, time_s, pressure_drop_ratio, bubble_fraction,
defluidization_index), as stats/defluidization.h and stats/pressure_spread.h compute it now:
for each run, when the alarm fires with the index as stored and with the no-bubbles indicator
raised to the still-pressure one (the spread of ΔP/(W/A) over the last 0.5 s of frames).

Runs made before the index counted a ΔP above 1.25 W/A (docs/paper.md §5) are named with
--add-overload, which adds that indicator's quarter to their stored index.

usage: alarm_from_frames.py CSV... [--add-overload RUN,RUN] [--bubbling-spread 0.01]
"""
import argparse
import collections
import csv
import sys

import numpy as np

WINDOW = 0.5  # s, stats/pressure_spread.h kSpreadWindow
TOLERANCE = 1e-6  # s
THRESHOLD, REARM, GRACE = 0.5, 0.4, 0.05  # stats/defluidization.h
BUBBLING_FRACTION = 0.05


def spreads(t, ratio):
    """The spread after each frame, NaN until the window spans WINDOW."""
    out = np.full(len(t), np.nan)
    first = 0
    for k in range(len(t)):
        while t[first] <= t[k] - WINDOW + TOLERANCE:
            first += 1
        if t[k] - t[0] >= WINDOW - TOLERANCE:
            out[k] = ratio[first:k + 1].std()
    return out


def armed_after(t, index):
    """Whether the alarm is armed after each frame: it fires when the index rises through
    THRESHOLD (not in the first GRACE of gas) and is re-armed once it falls below REARM."""
    out, armed = np.ones(len(t), bool), True
    for k, (tk, ik) in enumerate(zip(t, index)):
        if not (np.isnan(ik) or tk < GRACE):
            if armed and ik >= THRESHOLD:
                armed = False
            elif not armed and ik < REARM:
                armed = True
        out[k] = armed
    return out


def alarms(t, index):
    """The times at which the alarm fires."""
    armed = armed_after(t, index)
    was_armed = np.concatenate(([True], armed[:-1]))
    return list(np.asarray(t)[was_armed & ~armed])


def show(times):
    return " ".join(f"{x:.2f}" for x in times) or "-"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--add-overload", default="", help="runs made before the overload term")
    parser.add_argument("--bubbling-spread", type=float, default=0.01)
    args = parser.parse_args(argv)
    overload = set(filter(None, args.add_overload.split(",")))
    frames = collections.defaultdict(dict)
    for path in args.csv:
        with open(path) as f:
            for row in csv.DictReader(f):
                frames[row["run"]][float(row["time_s"])] = (
                    float(row["pressure_drop_ratio"]), float(row["bubble_fraction"]),
                    float(row["defluidization_index"]))
    print("run,alarms_stored_s,alarms_with_still_pressure_s,first_spread_below_0.005_s")
    for run, by_time in frames.items():
        t = np.array(sorted(by_time))
        ratio, bubbles, index = np.array([by_time[x] for x in t]).T
        if run in overload:
            index = index + 0.25 * np.clip((ratio - 1.25) / 0.75, 0, 1)
        spread = spreads(t, ratio)
        no_bubbles = np.clip(1 - bubbles / BUBBLING_FRACTION, 0, 1)
        still = np.where(np.isnan(spread), 0.0, np.clip(1 - spread / args.bubbling_spread, 0, 1))
        with_still = index + (np.maximum(no_bubbles, still) - no_bubbles) / 4
        quiet = np.nonzero(spread < 0.005)[0]
        still_from = f"{t[quiet[0]]:.2f}" if quiet.size else "-"
        print(f"{run},{show(alarms(t, index))},{show(alarms(t, with_still))},{still_from}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
