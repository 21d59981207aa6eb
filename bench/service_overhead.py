#!/usr/bin/python3
"""The service's cost, measured side by side on one case:

- engine throughput through hotbed-server (submit, 20 watchers attached) against `hotbed run`
  of the same case with the same thread count: the overhead in percent;
- frame latency: the time from a stats frame's event time (stamped by the worker when the
  engine reported it) to its arrival at each of 20 watchers, over the frames reported after
  the watcher started (earlier ones reach it as history, which is not live latency).

Watchers are `hotbed watch --json` processes (--watcher cli, the default: what a user runs) or
streams of the Python client, one thread each in this process (--watcher python: fewer
processes competing with the engine for the cores of a small machine).

usage: bench/service_overhead.py [--build build] [--rounds 2] [--watchers 20]
                                 [--watcher cli|python]
"""
import argparse
import datetime as dt
import json
import os
import socket
import statistics
import subprocess
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CASE = os.path.join(HERE, "..", "cases", "demo.json")
# The demo bed as DEM alone (the engine part the service overhead is measured against),
# shortened to about 15 s of work, a frame every 5 ms of simulated time.
SETS = ["--set", "gas.enabled=false", "--set", "energy.enabled=false",
        "--set", "bridges.enabled=false", "--set", "numerics.dem_time_step_s=5e-7",
        "--set", "settling.duration_s=0.1", "--set", "numerics.duration_s=0.05",
        "--set", "output.snapshot_interval_s=0.05", "--set", "output.checkpoint_interval_s=0.05"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def local_rate(cli, tmp):
    out = subprocess.run([cli, "run", CASE, "-o", os.path.join(tmp, "local"), "--threads", "1",
                          "--json", *SETS], capture_output=True, text=True, check=True).stdout
    done = json.loads(out.splitlines()[-1])
    return done["particle_steps_per_s"]


def parse_time(text):
    return dt.datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()


def watch(cli, address, job, latencies, rates):
    started = time.time()
    proc = subprocess.Popen([cli, "watch", job, "--json", "--server", address],
                            stdout=subprocess.PIPE, text=True, bufsize=1)
    for line in proc.stdout:
        arrived = time.time()
        event = json.loads(line)
        if "stats_frame" in event and "time" in event:
            stamped = parse_time(event["time"])
            if stamped >= started:  # older frames come as history, not live
                latencies.append(arrived - stamped)
            rate = event["stats_frame"].get("progress", {}).get("particle_steps_per_s")
            if rate:
                rates.append(float(rate))
    proc.wait()


def watch_python(address, job, latencies, rates):
    from hotbed.client import Client  # needs PYTHONPATH=client/python:BUILD/python
    started = time.time()
    with Client(address) as client:
        for event in client.watch(job):
            arrived = time.time()
            if event.HasField("stats_frame"):
                stamped = event.time.ToNanoseconds() * 1e-9
                if stamped >= started:  # older frames come as history, not live
                    latencies.append(arrived - stamped)
                rate = event.stats_frame.progress.particle_steps_per_s
                if rate:
                    rates.append(rate)


def server_rate(server, cli, tmp, watchers, watcher_kind):
    address = f"127.0.0.1:{free_port()}"
    data = tempfile.mkdtemp(dir=tmp)
    proc = subprocess.Popen([server, "--listen", address, "--data", data, "--threads", "1",
                             "--max-concurrent", "1"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if subprocess.run([cli, "list", "--server", address],
                              capture_output=True).returncode == 0:
                break
            time.sleep(0.1)
        job = subprocess.run([cli, "submit", CASE, *SETS, "--server", address],
                             capture_output=True, text=True, check=True).stdout.split()[0]
        latencies, rates = [], []
        if watcher_kind == "python":
            threads = [threading.Thread(target=watch_python,
                                        args=(address, job, latencies, rates))
                       for _ in range(watchers)]
        else:
            threads = [threading.Thread(target=watch, args=(cli, address, job, latencies, rates))
                       for _ in range(watchers)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        # The engine's own measure of its stepping rate, as on the local run's last line.
        return rates[-1], latencies
    finally:
        proc.terminate()
        proc.wait()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(HERE, "..", "build"))
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--watchers", type=int, default=20)
    parser.add_argument("--watcher", choices=["cli", "python"], default="cli")
    args = parser.parse_args()
    cli = os.path.join(args.build, "client", "hotbed")
    server = os.path.join(args.build, "server", "hotbed-server")
    local, served, latencies = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            local.append(local_rate(cli, tmp))
            rate, lat = server_rate(server, cli, tmp, args.watchers, args.watcher)
            served.append(rate)
            latencies.extend(lat)
            print(f"round {r + 1}: hotbed run {local[-1]:.4g}, through the server "
                  f"{served[-1]:.4g} particle-steps/s")
    lo, sv = statistics.median(local), statistics.median(served)
    lat = sorted(latencies)
    print(f"throughput: hotbed run {lo:.4g}, server with {args.watchers} {args.watcher} watchers {sv:.4g} "
          f"particle-steps/s; overhead {100 * (lo - sv) / lo:+.1f} %")
    print(f"frame latency over {len(lat)} deliveries: median {1e3 * lat[len(lat) // 2]:.1f} ms, "
          f"p99 {1e3 * lat[int(0.99 * (len(lat) - 1))]:.1f} ms, max {1e3 * lat[-1]:.1f} ms")


if __name__ == "__main__":
    main()
