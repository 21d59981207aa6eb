#!/usr/bin/python3
"""kill -9 of hotbed-server at several moments of one job: while it is queued, early in its
settling, mid-run and near its end, each time restarted on the same data directory. The job
is never lost and ends SUCCEEDED with results bit-identical to a local `hotbed run` of the
same case and thread count; its event history has no gap and no duplicate.

usage: test_kill_server.py SERVER_BINARY CLI_BINARY SOURCE_DIR
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np

from hotbed.client import case_to_dict, load_case
from hotbed.pb import service_pb2
from hotbed_server import ServerProcess
from short_demo import COMPARED_COLUMNS, SHORT_DEMO, series

SERVER, CLI, SOURCE = (sys.argv[1:4] if len(sys.argv) > 3 else
                       ("build/server/hotbed-server", "build/client/hotbed", "."))
DEMO = os.path.join(SOURCE, "cases", "demo.json")
SHORT = SHORT_DEMO
KILL_AT = (None, 0.1, 0.5, 0.9)  # progress at each kill; None: while still queued


class KillServer(unittest.TestCase):
    def test_kill_9_at_four_moments_loses_nothing_and_changes_nothing(self):
        with tempfile.TemporaryDirectory() as tmp:
            case_file = os.path.join(tmp, "short.json")
            with open(case_file, "w") as out:
                json.dump(case_to_dict(load_case(DEMO, SHORT)), out)
            reference = os.path.join(tmp, "reference")
            local = subprocess.run([CLI, "run", case_file, "-o", reference, "--threads", "1"],
                                   capture_output=True, text=True, timeout=600)
            self.assertEqual(local.returncode, 0, local.stderr)

            data = os.path.join(tmp, "data")
            server = ServerProcess(SERVER, data, "--threads", "1", "--max-concurrent", "1")
            # A job ahead of ours keeps it QUEUED for the first kill.
            ahead = server.client.submit(case_file, overrides={"numerics.duration_s": 0.01})
            job = server.client.submit(case_file).id
            for at in KILL_AT:
                deadline = time.time() + 300
                while time.time() < deadline:
                    j = server.client.get(job, full=False)
                    if at is None and j.state == service_pb2.JOB_STATE_QUEUED:
                        break
                    p = j.progress
                    if at is not None and p.total_steps and p.step >= at * p.total_steps:
                        break
                    time.sleep(0.05)
                server.proc.send_signal(signal.SIGKILL)
                server.proc.wait(timeout=30)
                server.stop()
                server = ServerProcess(SERVER, data, "--threads", "1", "--max-concurrent", "1")
            try:
                self.assertEqual(server.client.wait(job, timeout_s=600),
                                 service_pb2.JOB_STATE_SUCCEEDED, server.client.get(job))
                self.assertEqual(server.client.wait(ahead.id, timeout_s=60),
                                 service_pb2.JOB_STATE_SUCCEEDED)
                events = list(server.client.watch(job))
                seqs = [e.seq for e in events]
                self.assertEqual(seqs, list(range(1, len(seqs) + 1)), "no gap, no duplicate")
                runs = [e for e in events if e.HasField("state_change")
                        and e.state_change.to_state == service_pb2.JOB_STATE_RUNNING]
                self.assertEqual(len(runs), 4, "claimed once, resumed after each of 3 kills")
                steps = [e.stats_frame.step for e in events if e.HasField("stats_frame")]
                self.assertEqual(steps, sorted(set(steps)), "no frame twice")
                out = os.path.join(tmp, "fetched")
                server.client.fetch(job, out, names=["results.h5"])
            finally:
                server.stop()
            fetched, ref = os.path.join(out, "results.h5"), os.path.join(reference, "results.h5")
            self.assertEqual(len(steps), len(series(ref, "time")), "every frame streamed once")
            for name in COMPARED_COLUMNS:
                np.testing.assert_array_equal(series(fetched, name), series(ref, name), name)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
