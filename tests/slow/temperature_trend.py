#!/usr/bin/python3
"""PHYSICS.md §9 item 13: on the reduced bed (cases/trend_100C.json … trend_130C.json: 2400 PE
spheres at the inlet temperature, settled, fluidized for 3 s at 1.05 m/s by gas at 100, 110,
120 and 130 °C, bridges growing from 0.25 s after gas-on) the agglomerate count at the end
rises with the inlet temperature, 100 < 110 < 120 < 130 °C, for each of several seeds.

With --server, the first seed's four cases run as jobs of a hotbed-server on a free loopback
port (two at a time): the count of that seed is the one the last streamed frame carries, and it
must equal the count in the job's fetched results.h5. The other seeds run with the CLI.

docs/validation.md §13 gives the design and the counts. Writes temperature_trend.csv and prints
the counts; exits 1 when the order fails for a seed or the stream disagrees with the file.

usage: temperature_trend.py HOTBED_CLI SOURCE_DIR OUT_DIR [--seeds 5 7 11 23] [--jobs 2]
                            [--server HOTBED_SERVER]
(with --server: client/python and the generated stubs' folder on PYTHONPATH)
"""
import argparse
import concurrent.futures
import csv
import os
import socket
import subprocess
import sys
import time

import h5py

TEMPERATURES = [100, 110, 120, 130]  # °C


def case_path(source, celsius):
    return os.path.join(source, "cases", f"trend_{celsius}C.json")


def counts_at_end(results):
    """(agglomerates, spheres in them, sintered pairs, mean particle temperature) at the end."""
    with h5py.File(results) as f:
        ts = f["timeseries"]
        return (int(ts["agglomerate_count"][-1]), int(ts["particles_in_agglomerates"][-1]),
                int(ts["sintered_pairs"][-1]), float(ts["mean_particle_temperature"][-1]))


def run_local(cli, source, out, seed, celsius):
    target = os.path.join(out, f"seed{seed}_{celsius}C")
    done = subprocess.run([cli, "run", case_path(source, celsius), "-o", target, "--threads", "1",
                           "--json", "--set", f"seed={seed}",
                           "--set", "output.snapshot_interval_s=0"],
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"trend_{celsius}C (seed {seed}) failed:\n{done.stdout[-2000:]}{done.stderr}")
    return (seed, celsius, "cli") + counts_at_end(os.path.join(target, "results.h5"))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_on_server(server, source, out, seed, jobs):
    """The four cases of `seed` as jobs of a fresh hotbed-server; rows as run_local's."""
    from hotbed.client import Client, HotbedError, state_name
    from hotbed.pb import service_pb2
    import grpc

    address = f"127.0.0.1:{free_port()}"
    process = subprocess.Popen([server, "--listen", address, "--data",
                                os.path.join(out, "server-data"), "--threads", str(jobs),
                                "--max-concurrent", str(jobs)],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    client = Client(address)
    try:
        deadline = time.time() + 30
        while True:
            try:
                client.server_info()
                break
            except HotbedError as error:
                if error.code != grpc.StatusCode.UNAVAILABLE or time.time() > deadline:
                    raise
                time.sleep(0.1)
        submitted = {c: client.submit(case_path(source, c),
                                      {"seed": seed, "output.snapshot_interval_s": 0},
                                      labels={"trend": c}).id
                     for c in TEMPERATURES}

        def follow(celsius):
            job = submitted[celsius]
            last_frame, final = None, None
            for event in client.watch(job):
                kind = event.WhichOneof("event")
                if kind == "stats_frame":
                    last_frame = event.stats_frame
                elif kind == "state_change":
                    final = event.state_change.to_state
            if final != service_pb2.JOB_STATE_SUCCEEDED:
                sys.exit(f"trend_{celsius}C (seed {seed}) on the server ended {state_name(final)}")
            fetched = client.fetch(job, os.path.join(out, f"seed{seed}_{celsius}C_server"),
                                   names=["results.h5"])
            in_file = counts_at_end(fetched["results.h5"])
            streamed = (last_frame.agglomerate_count, last_frame.particles_in_agglomerates)
            if streamed != in_file[:2]:
                sys.exit(f"trend_{celsius}C (seed {seed}): the stream's last frame reads "
                         f"{streamed} agglomerates/spheres, results.h5 {in_file[:2]}")
            return (seed, celsius, "server") + in_file

        with concurrent.futures.ThreadPoolExecutor(len(TEMPERATURES)) as pool:
            return list(pool.map(follow, TEMPERATURES))
    finally:
        client.close()
        process.terminate()
        process.wait(timeout=60)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("source")
    parser.add_argument("out")
    parser.add_argument("--seeds", type=int, nargs="+", default=[5, 7, 11, 23])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--server", help="hotbed-server binary: run the first seed through it")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    local_seeds = args.seeds
    if args.server:
        rows += run_on_server(args.server, args.source, args.out, args.seeds[0], args.jobs)
        local_seeds = args.seeds[1:]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        rows += list(pool.map(lambda st: run_local(args.cli, args.source, args.out, *st),
                              [(s, t) for s in local_seeds for t in TEMPERATURES]))
    with open(os.path.join(args.out, "temperature_trend.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["seed", "inlet_temperature_c", "run_by", "agglomerates",
                    "particles_in_agglomerates", "sintered_pairs", "mean_particle_temperature_k"])
        w.writerows(rows)
    failed = False
    for seed in args.seeds:
        mine = sorted((r for r in rows if r[0] == seed), key=lambda r: r[1])
        counts = [r[3] for r in mine]
        rising = all(a < b for a, b in zip(counts, counts[1:]))
        failed = failed or not rising
        print(f"seed {seed} ({mine[0][2]}): agglomerates at 100/110/120/130 °C = {counts}"
              f"{'' if rising else '  NOT RISING'}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
