#!/usr/bin/python3
"""What running a job through Slurm costs (docs/scaling.md): the wall time of one short case
from submission to SUCCEEDED through hotbed-server with --executor slurm, beside the same case
run by `hotbed run` and through --executor local, all on one engine thread, in alternating
rounds on this machine. The cluster is a single-node Slurm started in a temporary directory
(tests/support/slurm_cluster.py; needs root, munge and slurm-wlm). Prints each round and the
medians, and the overheads as differences and ratios against `hotbed run`.

usage: PYTHONPATH=client/python:build/python bench/slurm_overhead.py [--build build]
           [--rounds 3] [--duration 0.2]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "tests", "support")]
from hotbed.client import case_to_dict, load_case  # noqa: E402
from hotbed.pb import service_pb2  # noqa: E402
from hotbed_server import ServerProcess  # noqa: E402
from slurm_cluster import SlurmCluster  # noqa: E402

CASE = os.path.join(HERE, "..", "cases", "demo.json")


def through_server(server, case_file):
    start = time.time()
    job = server.client.submit(case_file).id
    state = server.client.wait(job, timeout_s=3600)
    assert state == service_pb2.JOB_STATE_SUCCEEDED, server.client.get(job)
    return time.time() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--duration", type=float, default=0.2,
                        help="simulated time with gas after 0.05 s of settling [s]")
    args = parser.parse_args()
    cli = os.path.join(args.build, "client", "hotbed")
    server_binary = os.path.join(args.build, "server", "hotbed-server")
    with tempfile.TemporaryDirectory() as tmp:
        case_file = os.path.join(tmp, "case.json")
        with open(case_file, "w") as out:
            json.dump(case_to_dict(load_case(CASE, {
                "settling.duration_s": 0.05, "numerics.duration_s": args.duration})), out)
        with SlurmCluster(os.path.join(tmp, "slurm")) as cluster:
            local = ServerProcess(server_binary, os.path.join(tmp, "local"), "--threads", "1")
            slurm = ServerProcess(server_binary, os.path.join(tmp, "slurm-data"),
                                  "--executor", "slurm", "--threads", "1", "--slurm-poll", "0.5",
                                  env=cluster.env)
            times = {"hotbed run": [], "--executor local": [], "--executor slurm": []}
            try:
                for r in range(args.rounds):
                    start = time.time()
                    subprocess.run([cli, "run", case_file, "-o", os.path.join(tmp, f"run{r}"),
                                    "--threads", "1"], check=True, capture_output=True)
                    times["hotbed run"].append(time.time() - start)
                    times["--executor local"].append(through_server(local, case_file))
                    times["--executor slurm"].append(through_server(slurm, case_file))
                    print(f"round {r + 1}: " + ", ".join(f"{k} {v[-1]:.2f} s"
                                                         for k, v in times.items()), flush=True)
            finally:
                local.stop()
                slurm.stop()
    base = statistics.median(times["hotbed run"])
    for name, values in times.items():
        m = statistics.median(values)
        print(f"{name:18s} median {m:6.2f} s  +{m - base:5.2f} s  ({m / base:.3f}x)")


if __name__ == "__main__":
    main()
