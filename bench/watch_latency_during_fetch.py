#!/usr/bin/python3
"""Watchers' frame latency while large artifacts are fetched (the service's shared threads):

A finished job's results.h5 is replaced by a large file (--artifact-mb of random bytes; the
server serves and hashes whatever is there). A second job then runs the demo bed as DEM alone,
a frame every 5 ms of simulated time, followed by --watchers Python watchers; the latency of a
frame is its arrival minus the event time the worker stamped on it. The same run is measured
once quiet and once with --fetchers threads fetching the large artifact over and over (each
fetch hashes the whole file first, then streams it in 1 MiB chunks). Prints p50, p99 and the
maximum of each.

usage: PYTHONPATH=client/python:build/python bench/watch_latency_during_fetch.py
           [--build build] [--artifact-mb 400] [--watchers 4] [--fetchers 2]
"""
import argparse
import os
import sys
import tempfile
import threading

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "tests", "support")]
from hotbed.client import Client, load_case  # noqa: E402
from hotbed.pb import service_pb2  # noqa: E402
from hotbed_server import ServerProcess  # noqa: E402
from service_overhead import watch_python  # noqa: E402  (the same watcher and latency)

CASE = os.path.join(HERE, "..", "cases", "demo.json")
DEM_ONLY = {"gas.enabled": False, "energy.enabled": False, "bridges.enabled": False,
            "numerics.dem_time_step_s": 5e-7, "settling.duration_s": 0.05,
            "numerics.duration_s": 0.05, "output.stats_interval_s": 0.005,
            "output.snapshot_interval_s": 0.05, "output.checkpoint_interval_s": 0.05}
TINY = DEM_ONLY | {"settling.duration_s": 0.001, "numerics.duration_s": 0.001}


def fetch_forever(address, job, out, stop):
    with Client(address) as client:
        while not stop.is_set():
            client.fetch(job, out, names=["results.h5"])
            os.remove(os.path.join(out, "results.h5"))


def measure(server, big_job, watchers, fetchers, tmp):
    latencies, stop = [], threading.Event()
    job = server.client.submit(CASE, overrides=DEM_ONLY)
    threads = [threading.Thread(target=watch_python, args=(server.address, job.id, latencies, []))
               for _ in range(watchers)]
    pullers = [threading.Thread(target=fetch_forever,
                                args=(server.address, big_job, os.path.join(tmp, f"f{k}"), stop))
               for k in range(fetchers)]
    for t in pullers + threads:
        t.start()
    for t in threads:
        t.join()
    stop.set()
    for t in pullers:
        t.join()
    return sorted(latencies)


def summary(name, lat):
    p = lambda q: lat[min(len(lat) - 1, int(q * len(lat)))] * 1e3  # noqa: E731
    print(f"{name}: {len(lat)} frames, p50 {p(0.5):.1f} ms, p99 {p(0.99):.1f} ms, "
          f"max {lat[-1] * 1e3:.1f} ms")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(HERE, "..", "build"))
    parser.add_argument("--artifact-mb", type=int, default=400)
    parser.add_argument("--watchers", type=int, default=4)
    parser.add_argument("--fetchers", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "data")
        server = ServerProcess(os.path.join(args.build, "server", "hotbed-server"), data,
                               "--threads", "1", "--max-concurrent", "1")
        try:
            big = server.client.submit(load_case(CASE, TINY))
            assert server.client.wait(big.id, timeout_s=300) == service_pb2.JOB_STATE_SUCCEEDED
            with open(os.path.join(data, "jobs", big.id, "results.h5"), "wb") as out:
                for _ in range(args.artifact_mb):
                    out.write(os.urandom(1 << 20))
            summary("quiet", measure(server, big.id, args.watchers, 0, tmp))
            summary(f"{args.fetchers} fetches of {args.artifact_mb} MB",
                    measure(server, big.id, args.watchers, args.fetchers, tmp))
        finally:
            server.stop()


if __name__ == "__main__":
    main()
