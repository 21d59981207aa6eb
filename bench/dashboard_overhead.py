#!/usr/bin/python3
"""What open dashboard pages cost the engine (docs/operations.md, "The dashboard"): one job of
the demo bed through hotbed-server --threads 1 --http, in alternating rounds with no page
open, with 100 event streams of it read by Python (the server's share: each frame turned into
JSON and written a hundred times), and with ten pages in headless Chromium (the whole cost on
this machine, the browsers' drawing included; --pages 0 leaves them out). Reports the job's
throughput (particle-steps/s, as the engine measured it) in each, medians over the rounds, and
the ratios to no page.

usage: PYTHONPATH=client/python:build/python bench/dashboard_overhead.py [--build build]
           [--rounds 3] [--duration 0.3] [--streams 100] [--pages 10]
"""
import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "tests", "support")]
from hotbed.pb import service_pb2  # noqa: E402
from hotbed_server import ServerProcess, free_port  # noqa: E402

CASE = os.path.join(HERE, "..", "cases", "demo.json")


def read_stream(url, stop):
    with urllib.request.urlopen(url, timeout=600) as r:
        while not stop.is_set() and r.readline():
            pass


def browsers(n):
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    options = Options()
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                "--window-size=1500,1300"):
        options.add_argument(arg)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    for i in range(n - 1):
        driver.switch_to.new_window("tab")
    return driver


def one_job(server, http, mode, count, duration, driver):
    job = server.client.submit(CASE, overrides={"numerics.duration_s": duration}).id
    stop = threading.Event()
    readers = []
    if mode == "streams":
        for _ in range(count):
            t = threading.Thread(target=read_stream, args=(f"{http}/api/jobs/{job}/events", stop),
                                 daemon=True)
            t.start()
            readers.append(t)
    elif mode == "browsers":
        for handle in driver.window_handles:
            driver.switch_to.window(handle)
            driver.get(f"{http}/#/job/{job}")
    state = server.client.wait(job, timeout_s=3600)
    assert state == service_pb2.JOB_STATE_SUCCEEDED, server.client.get(job)
    stop.set()
    frames = [e for e in server.client.watch(job) if e.HasField("stats_frame")]
    return frames[-1].stats_frame.progress.particle_steps_per_s


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--duration", type=float, default=0.3)
    parser.add_argument("--streams", type=int, default=100)
    parser.add_argument("--pages", type=int, default=10)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        http = f"http://127.0.0.1:{free_port()}"
        server = ServerProcess(os.path.join(args.build, "server", "hotbed-server"),
                               os.path.join(tmp, "data"), "--threads", "1",
                               "--http", http.removeprefix("http://"))
        driver = browsers(args.pages) if args.pages > 0 else None
        modes = {"no page": ("none", 0), f"{args.streams} event streams": ("streams", args.streams)}
        if driver:
            modes[f"{args.pages} browser pages"] = ("browsers", args.pages)
        results = {name: [] for name in modes}
        try:
            for r in range(args.rounds):
                for name, (mode, count) in modes.items():
                    if driver and mode != "browsers":
                        for handle in driver.window_handles:
                            driver.switch_to.window(handle)
                            driver.get("about:blank")
                    results[name].append(one_job(server, http, mode, count, args.duration,
                                                 driver))
                print(f"round {r + 1}: " + ", ".join(f"{k} {v[-1]:.3g}" for k, v in results.items()),
                      flush=True)
        finally:
            if driver:
                driver.quit()
            server.stop()
    base = statistics.median(results["no page"])
    for name, values in results.items():
        m = statistics.median(values)
        print(f"{name:22s} median {m:.3g} particle-steps/s ({m / base:.3f}x)")


if __name__ == "__main__":
    main()
