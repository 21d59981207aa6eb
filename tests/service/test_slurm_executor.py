#!/usr/bin/python3
"""hotbed-server with --executor slurm against a real single-node Slurm cluster (munged,
slurmctld and slurmd from Debian, started in a temporary directory by the test, as root):

- a sweep of four short jobs ends SUCCEEDED with results bit-identical to local `hotbed run`s
  of the same cases and thread count, while a watcher sees frames live and `hotbed status`
  names the Slurm job and its node;
- a cancelled job ends CANCELLED and leaves the Slurm queue;
- SIGUSR1 (what Slurm sends before the time limit) makes the worker checkpoint, and the job
  resumes in a second Slurm job to the same results;
- kill -9 of a worker mid-run: the job is requeued, resumes from its checkpoint and ends
  SUCCEEDED with the same results;
- kill -9 of the server mid-run, then a restart on the same data directory: it reattaches to
  the running Slurm job (one Slurm job, not two), which ends SUCCEEDED, its stream without a
  gap or a duplicate.

usage: test_slurm_executor.py SERVER_BINARY CLI_BINARY SOURCE_DIR
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

from hotbed.client import case_to_dict, load_case
from hotbed.pb import service_pb2
from hotbed_server import ServerProcess
from short_demo import COMPARED_COLUMNS, SHORT_DEMO, series
from slurm_cluster import SlurmCluster
from waiting import wait_for

SERVER, CLI, SOURCE = (sys.argv[1:4] if len(sys.argv) > 3 else
                       ("build/server/hotbed-server", "build/client/hotbed", "."))
DEMO = os.path.join(SOURCE, "cases", "demo.json")
SHORT = SHORT_DEMO
INLET_K = (373.15, 383.15, 393.15, 403.15)
COLUMNS = COMPARED_COLUMNS
RUNNING, SUCCEEDED, CANCELLED = (service_pb2.JOB_STATE_RUNNING, service_pb2.JOB_STATE_SUCCEEDED,
                                 service_pb2.JOB_STATE_CANCELLED)


class SlurmExecutor(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        tmp = cls.tmp.name
        cls.cluster = SlurmCluster(os.path.join(tmp, "slurm"))
        # The cases, and local runs of them on one thread: what the Slurm jobs must reproduce.
        cls.cases = []
        for k in INLET_K:
            path = os.path.join(tmp, f"short_{k:.0f}.json")
            with open(path, "w") as out:
                json.dump(case_to_dict(load_case(DEMO, dict(SHORT, **{
                    "gas.inlet_temperature_k": k}))), out)
            cls.cases.append(path)
        cls.references = []
        cls.local_wall_s = []
        for i, path in enumerate(cls.cases):
            out = os.path.join(tmp, f"local_{i}")
            start = time.time()
            done = subprocess.run([CLI, "run", path, "-o", out, "--threads", "1"],
                                  capture_output=True, text=True, timeout=600)
            cls.local_wall_s.append(time.time() - start)
            assert done.returncode == 0, done.stderr
            cls.references.append(os.path.join(out, "results.h5"))
        cls.data = os.path.join(tmp, "data")
        cls.log = os.path.join(tmp, "server.log")
        cls.server = cls.start_server()

    @classmethod
    def start_server(cls, address=None):
        return ServerProcess(SERVER, cls.data, "--executor", "slurm", "--threads", "1",
                             "--slurm-poll", "0.5", log=cls.log, address=address,
                             env=cls.cluster.env)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()
        cls.cluster.stop()
        cls.tmp.cleanup()

    def assert_same_results(self, job_id, reference):
        results = os.path.join(self.data, "jobs", job_id, "results.h5")
        for name in COLUMNS:
            np.testing.assert_array_equal(series(results, name), series(reference, name), name)

    def assert_stream_whole(self, job_id):
        events = list(self.server.client.watch(job_id))
        seqs = [e.seq for e in events]
        self.assertEqual(seqs, list(range(1, len(seqs) + 1)), "no gap, no duplicate")
        steps = [e.stats_frame.step for e in events if e.HasField("stats_frame")]
        self.assertEqual(steps, sorted(set(steps)), "no frame twice")
        return events

    def running_on_node(self, job_id):
        j = self.server.client.get(job_id, full=False)
        return j.state == RUNNING and j.placement.node and j.progress.step > 0 and j

    def worker_pids(self, job_id):
        out = subprocess.run(["pgrep", "-f", f"hotbed-worker .*--job {job_id}"],
                             capture_output=True, text=True).stdout
        return [int(p) for p in out.split()]

    def test_1_sweep_of_four_matches_local_runs_and_streams_live(self):
        client = self.server.client
        self.assertEqual(self.server.info.executor, "slurm")
        start = time.time()
        jobs = [client.submit(path, labels={"sweep": "inlet"}).id for path in self.cases]
        # A watcher of the first job sees its frames while it runs.
        live = []

        def watch():
            for e in client.watch(jobs[0]):
                if e.HasField("stats_frame"):
                    live.append(client.get(jobs[0], full=False).state)
        watcher = threading.Thread(target=watch)
        watcher.start()
        for job in jobs:
            self.assertEqual(client.wait(job, timeout_s=600), SUCCEEDED, client.get(job))
        slurm_wall_s = time.time() - start
        watcher.join(timeout=60)
        self.assertIn(RUNNING, live, "frames arrived while the job ran")
        for job, reference in zip(jobs, self.references):
            self.assert_same_results(job, reference)
            record = client.get(job, full=False)
            self.assertEqual(record.placement.executor, "slurm")
            self.assertTrue(record.placement.executor_job_id.isdigit(), record.placement)
            self.assertEqual(record.placement.node, self.cluster.node)
            self.assertEqual(self.cluster.job_ids("hotbed-" + job),
                             [record.placement.executor_job_id], "one Slurm job per job")
        status = subprocess.run([CLI, "status", jobs[0], "--server", self.server.address],
                                capture_output=True, text=True, timeout=60)
        self.assertEqual(status.returncode, 0, status.stderr)
        placement = client.get(jobs[0], full=False).placement
        self.assertIn(f"slurm job {placement.executor_job_id} on {self.cluster.node}",
                      status.stdout)
        # Side by side: four local runs one after the other against the sweep on the cluster
        # (two cores, so two Slurm jobs at a time).
        print(f"\nlocal runs {sum(self.local_wall_s):.1f} s in all "
              f"({', '.join(f'{s:.1f}' for s in self.local_wall_s)}); "
              f"the sweep through Slurm {slurm_wall_s:.1f} s", flush=True)

    def test_2_cancel_removes_the_slurm_job(self):
        client = self.server.client
        job = client.submit(self.cases[0], overrides={"numerics.duration_s": 2.0}).id
        record = wait_for(lambda: self.running_on_node(job), 120, "the job running on the node")
        slurm_id = record.placement.executor_job_id
        self.assertIn(slurm_id, self.cluster.active_job_ids("hotbed-" + job))
        client.cancel(job)
        self.assertEqual(client.wait(job, timeout_s=120), CANCELLED)
        wait_for(lambda: not self.cluster.active_job_ids("hotbed-" + job), 60,
                 "the Slurm job to leave the queue")
        self.assertEqual(self.worker_pids(job), [])
        self.assert_stream_whole(job)

    def test_3_time_limit_signal_checkpoints_and_resumes(self):
        client = self.server.client
        job = client.submit(self.cases[1]).id
        record = wait_for(lambda: self.running_on_node(job), 120, "the job running on the node")
        first = record.placement.executor_job_id
        # What Slurm does --slurm-signal-lead seconds before the time limit.
        sent = self.cluster.run("scancel", "--signal=USR1", "--batch", first)
        self.assertEqual(sent.returncode, 0, sent.stderr)
        self.assertEqual(client.wait(job, timeout_s=600), SUCCEEDED, client.get(job))
        record = client.get(job, full=False)
        self.assertEqual(record.attempts, 2)
        self.assertNotEqual(record.placement.executor_job_id, first)
        self.assert_same_results(job, self.references[1])
        texts = [e.log_line.text for e in self.assert_stream_whole(job) if e.HasField("log_line")]
        self.assertTrue(any("SIGUSR1" in t for t in texts), texts)

    def test_4_kill_9_of_a_worker_resumes_from_its_checkpoint(self):
        client = self.server.client
        job = client.submit(self.cases[2]).id
        wait_for(lambda: (lambda j: j.progress.total_steps and
                          j.progress.step >= 0.5 * j.progress.total_steps)(
                              client.get(job, full=False)), 300, "half of the run")
        pids = self.worker_pids(job)
        self.assertEqual(len(pids), 1, pids)
        os.kill(pids[0], signal.SIGKILL)
        self.assertEqual(client.wait(job, timeout_s=600), SUCCEEDED, client.get(job))
        self.assertEqual(client.get(job, full=False).attempts, 2)
        self.assert_same_results(job, self.references[2])
        events = self.assert_stream_whole(job)
        requeued = [e for e in events if e.HasField("state_change")
                    and e.state_change.to_state == service_pb2.JOB_STATE_QUEUED]
        self.assertEqual(len(requeued), 2, "submitted, then requeued once")

    def test_5_kill_9_of_the_server_reattaches(self):
        job = self.server.client.submit(self.cases[3]).id
        record = wait_for(lambda: self.running_on_node(job), 120, "the job running on the node")
        self.server.proc.send_signal(signal.SIGKILL)
        self.server.proc.wait(timeout=30)
        address = self.server.address
        self.server.stop()
        time.sleep(1.0)  # the worker runs on, buffering its events
        type(self).server = self.start_server(address)
        client = self.server.client
        self.assertEqual(client.wait(job, timeout_s=600), SUCCEEDED, client.get(job))
        after = client.get(job, full=False)
        self.assertEqual(after.attempts, 1, "reattached, not started again")
        self.assertEqual(after.placement.executor_job_id, record.placement.executor_job_id)
        self.assertEqual(self.cluster.job_ids("hotbed-" + job),
                         [record.placement.executor_job_id], "one Slurm job, not two")
        self.assert_same_results(job, self.references[3])
        events = self.assert_stream_whole(job)
        steps = [e.stats_frame.step for e in events if e.HasField("stats_frame")]
        self.assertEqual(len(steps), len(series(self.references[3], "time")),
                         "every frame streamed once")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
