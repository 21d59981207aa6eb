#!/usr/bin/python3
"""The dashboard (hotbed-server --http) in a real browser: headless Chromium driven by
Selenium, against a real server with tokens, running short cases of the demo bed.

- a wrong token is refused at the login, and the API answers 401 without one;
- alice's job appears in her list, and its page's curves grow while it runs (the frame count
  and the charts' data), the defluidization index with its threshold drawn, the forecast's
  chart, and the bed drawn from its newest snapshot and redrawn as snapshots come;
- bob, logged in with his own token, sees nothing of alice's: an empty list, 404 for her job,
  its events and, in /metrics, no series of it;
- a bed that is hot from the start glues and defluidizes at once (cases/demo_glued.json): the
  alarm banner shows, and a bed that bubbles shows none;
- a sweep of four jobs is followed side by side, one curve per job;
- the event stream resumes after a dropped connection from Last-Event-ID, without a gap.

With HOTBED_SCREENSHOTS=DIR the views are saved there as PNG (for docs/operations.md).

usage: test_dashboard.py SERVER_BINARY SOURCE_DIR
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import json
import os
import sys
import tempfile
import time
import unittest
import urllib.error
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select

from hotbed.pb import service_pb2
from hotbed_server import ServerProcess, free_port
from waiting import wait_for

SERVER, SOURCE = sys.argv[1:3] if len(sys.argv) > 2 else ("build/server/hotbed-server", ".")
DEMO = os.path.join(SOURCE, "cases", "demo.json")
# The demo bed at 130 °C from the start: its bridges glue the settled bed, which 0.6 m/s of gas
# cannot lift; the alarm comes 0.05 s after gas-on.
GLUED = os.path.join(SOURCE, "cases", "demo_glued.json")
SHOTS = os.environ.get("HOTBED_SCREENSHOTS")
BUBBLING = {"numerics.duration_s": 0.3}


class Dashboard(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        tokens = os.path.join(cls.tmp.name, "tokens")
        with open(tokens, "w") as f:
            f.write("alice-token alice\nbob-token bob\n")
        cls.http = f"http://127.0.0.1:{free_port()}"
        cls.server = ServerProcess(SERVER, os.path.join(cls.tmp.name, "data"), "--tokens", tokens,
                                   "--threads", "2", "--max-concurrent", "2",
                                   "--http", cls.http.removeprefix("http://"),
                                   token="alice-token", log=os.path.join(cls.tmp.name, "log"))
        options = Options()
        for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                    "--window-size=1500,1400", "--hide-scrollbars"):
            options.add_argument(arg)
        cls.browser = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
        cls.browser.implicitly_wait(0)

    @classmethod
    def tearDownClass(cls):
        cls.browser.quit()
        cls.server.stop()
        cls.tmp.cleanup()

    # ---- helpers -----------------------------------------------------------------------------
    def api(self, path, token=None, headers=None):
        request = urllib.request.Request(self.http + path, headers=dict(headers or {}))
        if token:
            request.add_header("Authorization", f"Bearer {token}")
        try:
            with urllib.request.urlopen(request, timeout=30) as r:
                return r.status, r.read().decode()
        except urllib.error.HTTPError as e:
            return e.code, e.read().decode()

    def log_in(self, token):
        b = self.browser
        b.delete_all_cookies()
        b.get(self.http + "/")
        field = wait_for(lambda: b.find_elements(By.ID, "token"), 10, "the login form")[0]
        field.send_keys(token)
        b.find_element(By.ID, "login-button").click()

    def text(self, element_id):
        # One script call: the page redraws its parts at every frame.
        return self.browser.execute_script(
            "const e = document.getElementById(arguments[0]); return e ? e.innerText : '';",
            element_id)

    def shot(self, name):
        if SHOTS:
            os.makedirs(SHOTS, exist_ok=True)
            self.browser.save_screenshot(os.path.join(SHOTS, name))

    def frames(self):
        t = self.text("frame-count").split("\n")[0]
        return int(t) if t.isdigit() else -1

    # ---- tests -------------------------------------------------------------------------------
    def test_1_a_wrong_token_is_refused(self):
        self.assertEqual(self.api("/api/jobs")[0], 401)
        self.assertEqual(self.api("/api/jobs", token="guess")[0], 401)
        self.assertEqual(self.api("/metrics")[0], 401)
        self.log_in("guess")
        wait_for(lambda: "not known" in self.text("login-error"), 10, "the refusal")
        self.assertFalse(self.browser.find_elements(By.ID, "jobs"))

    def test_2_the_job_appears_and_its_curves_grow(self):
        client = self.server.client
        job = client.submit(DEMO, overrides=BUBBLING, name="bubbling demo bed",
                            labels={"study": "dashboard"}).id
        self.log_in("alice-token")
        wait_for(lambda: job in self.text("jobs"), 20, "the job in the list")
        self.assertEqual(self.text("who"), "alice")
        wait_for(lambda: client.get(job, full=False).state == service_pb2.JOB_STATE_RUNNING, 60,
                 "the job to run")
        self.browser.get(f"{self.http}/#/job/{job}")
        first = wait_for(lambda: self.frames() > 0 and self.frames(), 60, "the first frames")
        later = wait_for(lambda: self.frames() > first + 5 and self.frames(), 60, "more frames")
        self.assertGreater(later, first)
        self.assertIn("RUNNING", self.text("job-state"))
        charts = self.browser.find_elements(By.CSS_SELECTOR, "#charts .uplot canvas")
        self.assertGreaterEqual(len(charts), 8, "eight charts")
        self.assertTrue(self.browser.find_elements(By.CSS_SELECTOR, "#forecast-chart .uplot"),
                        "the forecast's chart")
        # The bed itself, from the newest snapshot, drawn and then redrawn as the run goes on.
        picture = wait_for(lambda: self.text("bed-time").startswith("t = ") and self.text("bed-time"),
                           60, "the bed's picture")
        self.assertRegex(picture, r"t = [0-9.]+ s: \d+ spheres, \d+ in agglomerates")
        painted = self.browser.execute_script(
            "const c = document.getElementById('bed-canvas'), d = c.getContext('2d')"
            ".getImageData(0, 0, c.width, c.height).data; let n = 0;"
            "for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++; return n;")
        self.assertGreater(painted, 1000, "spheres drawn on the canvas")
        wait_for(lambda: self.text("bed-time") != picture, 60, "a newer picture of the bed")
        # Most of the run on the page (60 of its 90 frames: gas on, bubbling), for the picture.
        wait_for(lambda: self.frames() >= 60, 120, "60 frames")
        # The forecast needs 3 s of gas (docs/model.md §22); this run has less: no outlook.
        self.assertFalse(self.browser.find_element(By.ID, "forecast-banner").is_displayed())
        time.sleep(0.5)
        self.shot("dashboard_job.png")
        self.assertEqual(client.wait(job, timeout_s=300), service_pb2.JOB_STATE_SUCCEEDED)
        stored = len([e for e in client.watch(job) if e.HasField("stats_frame")])
        wait_for(lambda: self.frames() == stored, 30, f"all {stored} frames on the page")
        wait_for(lambda: "SUCCEEDED" in self.text("job-state"), 30, "the final state")
        self.assertFalse(self.browser.find_element(By.ID, "alarm-banner").is_displayed(),
                         "a bubbling bed raises no alarm")
        type(self).alice_job = job

    def test_3_another_identity_sees_nothing(self):
        job = getattr(self, "alice_job", None) or self.server.client.submit(DEMO, overrides=BUBBLING).id
        self.log_in("bob-token")
        wait_for(lambda: self.text("who") == "bob", 20, "bob's session")
        wait_for(lambda: "No jobs yet" in self.text("jobs"), 20, "bob's empty list")
        self.assertNotIn(job, self.browser.page_source)
        self.browser.get(f"{self.http}/#/job/{job}")
        wait_for(lambda: "no such job" in self.browser.find_element(By.ID, "view").text, 20,
                 "the job to be absent for bob")
        self.assertNotIn(job, self.browser.page_source)
        for path in (f"/api/jobs/{job}", f"/api/jobs/{job}/events"):
            self.assertEqual(self.api(path, token="bob-token")[0], 404, path)
        self.assertEqual(self.api(f"/api/jobs/{job}", token="alice-token")[0], 200)
        status, metrics = self.api("/metrics", token="bob-token")
        self.assertEqual(status, 200)
        self.assertNotIn(job, metrics)
        self.assertIn('hotbed_jobs{state="SUCCEEDED"}', metrics)

    def test_4_a_bed_that_defluidizes_raises_the_banner(self):
        client = self.server.client
        job = client.submit(GLUED).id
        self.log_in("alice-token")
        wait_for(lambda: self.text("who") == "alice", 20, "alice's session")
        self.browser.get(f"{self.http}/#/job/{job}")
        banner = wait_for(lambda: (lambda b: b and b[0].is_displayed() and b[0])(
            self.browser.find_elements(By.ID, "alarm-banner")), 120, "the alarm banner")
        self.assertIn("Defluidization alarm", banner.text)
        # Prometheus sees the index of the running job (alice's token, her job).
        if client.get(job, full=False).state == service_pb2.JOB_STATE_RUNNING:
            status, metrics = self.api("/metrics", token="alice-token")
            self.assertEqual(status, 200)
            self.assertIn(f'hotbed_job_simulated_time_seconds{{job_id="{job}"', metrics)
        time.sleep(1.0)
        self.shot("dashboard_alarm.png")
        self.assertEqual(client.wait(job, timeout_s=300), service_pb2.JOB_STATE_SUCCEEDED)

    def test_5_a_sweep_side_by_side(self):
        client = self.server.client
        jobs = [client.submit(DEMO, overrides={"numerics.duration_s": 0.1,
                                               "gas.inlet_temperature_k": k},
                              labels={"sweep": "inlet-t", "gas.inlet_temperature_k": k}).id
                for k in (373.15, 383.15, 393.15, 403.15)]
        self.log_in("alice-token")
        wait_for(lambda: all(j in self.text("jobs") for j in jobs), 20, "the sweep in the list")
        time.sleep(2.5)
        self.shot("dashboard_jobs.png")
        self.browser.get(f"{self.http}/#/sweep/inlet-t")
        legend = wait_for(lambda: self.browser.find_elements(By.CSS_SELECTOR, "#sweep-chart .u-series"),
                          30, "the sweep's legend")
        self.assertEqual(len(legend), 5, "time and one series per job")
        for job in jobs:
            self.assertEqual(client.wait(job, timeout_s=300), service_pb2.JOB_STATE_SUCCEEDED)
        texts = " ".join(e.text for e in legend)
        # Another quantity for the same jobs: the hotter the gas, the warmer the spheres.
        Select(self.browser.find_element(By.ID, "metric")).select_by_value("mean_particle_c")
        wait_for(lambda: "mean particle temperature" in self.text("sweep-chart"), 10,
                 "the chart of the particle temperature")
        time.sleep(1.5)
        self.shot("dashboard_sweep.png")
        for k in ("373.15", "383.15", "393.15", "403.15"):
            self.assertIn(k, texts)

    def test_6_the_stream_resumes_from_last_event_id_without_a_gap(self):
        job = self.server.client.submit(DEMO, overrides={"numerics.duration_s": 0.05}).id
        self.assertEqual(self.server.client.wait(job, timeout_s=300), service_pb2.JOB_STATE_SUCCEEDED)

        def ids(headers):
            request = urllib.request.Request(f"{self.http}/api/jobs/{job}/events", headers=headers)
            request.add_header("Authorization", "Bearer alice-token")
            with urllib.request.urlopen(request, timeout=30) as r:
                return [int(line.split(b":")[1]) for line in r.read().splitlines()
                        if line.startswith(b"id:")]
        whole = ids({})
        self.assertEqual(whole, list(range(1, len(whole) + 1)))
        cut = len(whole) // 2
        resumed = ids({"Last-Event-ID": str(whole[cut - 1])})
        self.assertEqual(whole[:cut] + resumed, whole, "no gap, no duplicate")
        status, body = self.api(f"/api/jobs/{job}", token="alice-token")
        self.assertEqual(json.loads(body)["job"]["state"], "JOB_STATE_SUCCEEDED")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
