#!/usr/bin/python3
"""The dashboard (--http) under load and abuse, through a real hotbed-server with a running job:

- 500 open event streams, from one identity and then from fifty, while /metrics, /api/jobs and
  the page are timed: every answer within 100 ms at the 95th percentile, none hangs;
- a stream beyond the caps is refused at once: 429 beyond an identity's, 503 beyond the
  server's, both with Retry-After; a connection beyond --http-max-connections gets 503 at once;
- connections that never finish their request (silent, or dribbling a byte at a time) are
  closed after --http-request-timeout and leave the streams' capacity whole;
- wrong tokens back off per client address: 429 with a growing Retry-After, a right token from
  another address unaffected, each refusal logged (event=login_refused) and counted.

usage: test_dashboard_under_load.py SERVER_BINARY [--plain]
  --plain starts the server without the --http-* limit flags (to run these checks against a
  server that has none); the tests then fail where that server lacks what they check.
(with client/python, tests/support and the generated stubs' folder on PYTHONPATH)
"""
import http.client
import os
import re
import selectors
import socket
import statistics
import sys
import tempfile
import threading
import time
import unittest

from hotbed_server import ServerProcess, free_port
from waiting import wait_for

SERVER = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/server/hotbed-server")
PLAIN = "--plain" in sys.argv
IDENTITIES = [f"user{i:02d}" for i in range(50)]
# A small bed that runs for as long as the test needs, a frame every 0.2 s of bed time.
CASE = {
    "name": "load",
    "particles": {"species": [{"count": 40, "diameter_m": 1e-3, "temperature_k": 368.15}]},
    "geometry": {"width_m": 0.01, "height_m": 0.02},
    "gas": {"enabled": False}, "energy": {"enabled": False}, "bridges": {"enabled": False},
    "settling": {"enabled": False},
    "numerics": {"dem_time_step_s": 1e-5, "duration_s": 900.0},
    "output": {"stats_interval_s": 0.2, "snapshot_interval_s": 900.0},
}


def token(identity):
    return f"tok-{identity}-0123456789abcdef"


def read_head(sock, timeout_s):
    """The status and headers of the response on `sock`, within timeout_s (else AssertionError)."""
    sock.settimeout(timeout_s)
    data = b""
    try:
        while b"\r\n\r\n" not in data:
            chunk = sock.recv(4096)
            if not chunk:
                break
            data += chunk
    except socket.timeout:
        raise AssertionError(f"no answer in {timeout_s} s") from None
    head = data.split(b"\r\n\r\n", 1)[0].decode("latin-1").split("\r\n")
    if not head or not head[0].startswith("HTTP/1.1 "):
        raise AssertionError(f"not an HTTP answer: {data[:200]!r}")
    headers = {}
    for line in head[1:]:
        name, _, value = line.partition(":")
        headers[name.strip().lower()] = value.strip()
    return int(head[0].split()[1]), headers


def closed_by_server(sock, timeout_s):
    """Whether the server closes `sock` within timeout_s (what it sends meanwhile is read)."""
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        sock.settimeout(max(0.01, deadline - time.time()))
        try:
            if not sock.recv(4096):
                return True
        except socket.timeout:
            return False
        except ConnectionResetError:
            return True
    return False


class Streams:
    """Event streams held open on raw sockets, read (and discarded) by one thread, as pages
    would read them."""

    def __init__(self, port):
        self.port = port
        self.sockets = []
        self.selector = selectors.DefaultSelector()
        self.lock = threading.Lock()
        self.received = 0  # bytes, every stream together
        self.stop = threading.Event()
        self.reader = threading.Thread(target=self.read, daemon=True)
        self.reader.start()

    def request(self, identity, job, source="127.0.0.1"):
        sock = socket.create_connection(("127.0.0.1", self.port), timeout=10,
                                        source_address=(source, 0))
        sock.sendall(f"GET /api/jobs/{job}/events HTTP/1.1\r\nHost: hotbed\r\n"
                     f"Authorization: Bearer {token(identity)}\r\n\r\n".encode())
        return sock

    def open(self, identity, job, timeout_s=5.0):
        """Opens one stream and returns its answer's status and headers; kept open if 200."""
        sock = self.request(identity, job)
        try:
            status, headers = read_head(sock, timeout_s)
        except AssertionError as error:
            raise AssertionError(f"stream {len(self.sockets) + 1} of those open: {error}") from None
        if status == 200:
            sock.setblocking(False)
            with self.lock:
                self.sockets.append(sock)
                self.selector.register(sock, selectors.EVENT_READ)
        else:
            sock.close()
        return status, headers

    def read(self):
        while not self.stop.is_set():
            with self.lock:
                ready = self.selector.select(timeout=0.05) if self.sockets else []
                for key, _ in ready:
                    try:
                        self.received += len(key.fileobj.recv(65536))
                    except (BlockingIOError, ConnectionError):
                        pass
            if not ready:
                time.sleep(0.01)

    def close_one(self):
        with self.lock:
            sock = self.sockets.pop()
            self.selector.unregister(sock)
        sock.close()

    def close(self):
        self.stop.set()
        self.reader.join()
        for sock in self.sockets:
            sock.close()
        self.sockets = []


class DashboardUnderLoad(unittest.TestCase):
    def start(self, *limits, log=None):
        self.tmp = tempfile.TemporaryDirectory()
        tokens = os.path.join(self.tmp.name, "tokens")
        with open(tokens, "w") as out:
            out.writelines(f"{token(i)} {i}\n" for i in ["alice", "bob", *IDENTITIES])
        self.port = free_port()
        self.log = os.path.join(self.tmp.name, "server.log")
        self.server = ServerProcess(SERVER, os.path.join(self.tmp.name, "data"), "--threads", "1",
                                    "--http", f"127.0.0.1:{self.port}", "--tokens", tokens,
                                    *([] if PLAIN else limits), token=token("alice"),
                                    log=self.log)
        self.streams = Streams(self.port)

    def tearDown(self):
        self.streams.close()
        self.server.stop()
        self.tmp.cleanup()

    def submit(self, identity):
        from hotbed.client import Client
        client = Client(self.server.address, token=token(identity))
        try:
            return client.submit(CASE).id
        finally:
            client.close()

    def get(self, path, identity="alice", source="127.0.0.1", timeout_s=5.0, method="GET",
            body=None):
        """(status, headers, body, seconds) of one request on a new connection."""
        start = time.perf_counter()
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout_s,
                                          source_address=(source, 0))
        try:
            headers = {"Authorization": f"Bearer {token(identity)}"} if identity else {}
            conn.request(method, path, body=body, headers=headers)
            response = conn.getresponse()
            text = response.read().decode()
            return (response.status, {k.lower(): v for k, v in response.getheaders()}, text,
                    time.perf_counter() - start)
        finally:
            conn.close()

    def metric(self, name, labels=""):
        # From an address of its own: the backoff test shuts 127.0.0.1 out.
        _, _, text, _ = self.get("/metrics", source="127.0.0.9")
        found = re.search(rf"^{re.escape(name + labels)} ([0-9.e+]+)$", text, re.M)
        return float(found.group(1)) if found else 0.0

    def timed_round(self, what):
        """/metrics, /api/jobs and the page, 30 times each: the 95th percentile and the
        slowest [s]; each must answer 200."""
        seconds = []
        for _ in range(30):
            for path in ("/metrics", "/api/jobs", "/"):
                status, _, _, took = self.get(path, timeout_s=10)
                self.assertEqual(status, 200, f"{path} with {what}")
                seconds.append(took)
        seconds.sort()
        p95 = seconds[int(0.95 * len(seconds)) - 1]
        print(f"{what}: median {statistics.median(seconds) * 1e3:.1f} ms, "
              f"95th percentile {p95 * 1e3:.1f} ms, slowest {seconds[-1] * 1e3:.1f} ms",
              flush=True)
        return p95, seconds[-1]

    def test_500_streams_leave_metrics_and_the_api_fast(self):
        self.start("--http-max-streams", "1000", "--http-max-streams-per-identity", "500")
        job = self.submit("alice")
        wait_for(lambda: self.get(f"/api/jobs/{job}")[2].count("RUNNING"), 60, "the job to run")
        self.timed_round("no stream")

        for n in range(500):
            status, _ = self.streams.open("alice", job)
            self.assertEqual(status, 200, f"stream {n + 1} of alice")
        self.assertEqual(self.metric("hotbed_dashboard_streams"), 500)
        before = self.streams.received
        p95, slowest = self.timed_round("500 streams of one identity")
        self.assertLess(p95, 0.100)
        self.assertLess(slowest, 1.0)
        # Meanwhile the job's frames went to every page.
        frames = wait_for(lambda: (self.streams.received - before) > 500 * 1000, 30,
                          "the job's frames to reach the 500 streams")
        self.assertTrue(frames)

        self.streams.close()
        self.streams = Streams(self.port)
        wait_for(lambda: self.metric("hotbed_dashboard_streams") == 0, 10, "the streams to close")
        jobs = {i: self.submit(i) for i in IDENTITIES}  # queued behind alice's: streams all the same
        for identity in IDENTITIES:
            for n in range(10):
                status, _ = self.streams.open(identity, jobs[identity])
                self.assertEqual(status, 200, f"stream {n + 1} of {identity}")
        self.assertEqual(self.metric("hotbed_dashboard_streams"), 500)
        p95, slowest = self.timed_round("500 streams of 50 identities")
        self.assertLess(p95, 0.100)
        self.assertLess(slowest, 1.0)
        self.assertEqual(self.server.proc.poll(), None)

    def test_streams_beyond_the_caps_are_refused_at_once(self):
        self.start("--http-max-streams", "20", "--http-max-streams-per-identity", "8",
                   "--http-max-connections", "30")
        jobs = {i: self.submit(i) for i in ("alice", "bob", "user00", "user01")}
        for n in range(8):
            self.assertEqual(self.streams.open("alice", jobs["alice"])[0], 200)
        start = time.perf_counter()
        status, headers = self.streams.open("alice", jobs["alice"], timeout_s=2)
        self.assertEqual(status, 429)
        self.assertGreaterEqual(int(headers["retry-after"]), 1)
        self.assertLess(time.perf_counter() - start, 1.0)

        for n in range(8):
            self.assertEqual(self.streams.open("bob", jobs["bob"])[0], 200)
        for n in range(4):
            self.assertEqual(self.streams.open("user00", jobs["user00"])[0], 200)
        status, headers = self.streams.open("user01", jobs["user01"], timeout_s=2)
        self.assertEqual(status, 503)
        self.assertGreaterEqual(int(headers["retry-after"]), 1)
        self.assertEqual(self.get("/metrics")[0], 200)  # short requests still answered

        # A closed page frees its place.
        self.streams.close_one()
        wait_for(lambda: self.metric("hotbed_dashboard_streams") == 19, 5, "a stream to close")
        self.assertEqual(self.streams.open("user01", jobs["user01"])[0], 200)
        self.assertEqual(
            self.metric("hotbed_dashboard_refused_total", '{reason="identity_streams_full"}'), 1)
        self.assertEqual(self.metric("hotbed_dashboard_refused_total", '{reason="streams_full"}'),
                         1)

        # Beyond --http-max-connections of connections that are not streams: 503 at once.
        idle = [socket.create_connection(("127.0.0.1", self.port), timeout=5) for _ in range(30)]
        time.sleep(0.3)
        extra = socket.create_connection(("127.0.0.1", self.port), timeout=5)
        start = time.perf_counter()
        status, headers = read_head(extra, 2)
        self.assertEqual(status, 503)
        self.assertIn("retry-after", headers)
        self.assertLess(time.perf_counter() - start, 1.0)
        for s in idle + [extra]:
            s.close()
        wait_for(lambda: self.get("/metrics", timeout_s=2)[0] == 200, 5, "/metrics again")

    def test_idle_and_slow_connections_time_out_and_leave_the_streams_whole(self):
        self.start("--http-request-timeout", "2", "--http-max-streams", "40",
                   "--http-max-streams-per-identity", "40", "--http-max-connections", "100")
        job = self.submit("alice")
        silent = [socket.create_connection(("127.0.0.1", self.port), timeout=5) for _ in range(30)]
        dribbling = [socket.create_connection(("127.0.0.1", self.port), timeout=5)
                     for _ in range(5)]
        stop = threading.Event()

        def dribble():
            request = b"GET /metrics HTTP/1.1\r\nHost: hotbed\r\nX-Padding: " + b"a" * 1000
            for byte in request:
                for s in dribbling:
                    try:
                        s.send(bytes([byte]))
                    except OSError:
                        pass
                if stop.wait(0.25):
                    return

        dribbler = threading.Thread(target=dribble, daemon=True)
        dribbler.start()
        opened = time.time()
        for n in range(40):  # the whole capacity, beside 35 unfinished requests
            self.assertEqual(self.streams.open("alice", job)[0], 200, f"stream {n + 1}")
        status, _, _, took = self.get("/metrics")
        self.assertEqual(status, 200)
        self.assertLess(took, 0.100)
        for s in silent + dribbling:
            self.assertTrue(closed_by_server(s, max(1.0, 2.0 + 3.0 - (time.time() - opened))),
                            "a connection that never finished its request is still open")
        stop.set()
        dribbler.join()
        for s in silent + dribbling:
            s.close()
        self.assertGreaterEqual(
            self.metric("hotbed_dashboard_refused_total", '{reason="request_timeout"}'), 5)
        self.assertEqual(self.metric("hotbed_dashboard_streams"), 40)

    def test_clients_that_half_close_send_head_or_expect_continue_are_answered(self):
        self.start()

        def exchange(data, half_close=False, timeout_s=3.0):
            sock = socket.create_connection(("127.0.0.1", self.port), timeout=timeout_s)
            sock.sendall(data)
            if half_close:
                sock.shutdown(socket.SHUT_WR)
            received = b""
            try:
                while True:
                    chunk = sock.recv(65536)
                    if not chunk:
                        break
                    received += chunk
            except socket.timeout:
                pass
            sock.close()
            return received

        auth = f"Authorization: Bearer {token('alice')}\r\n".encode()
        answer = exchange(b"GET /api/me HTTP/1.1\r\n" + auth + b"\r\n", half_close=True)
        self.assertTrue(answer.startswith(b"HTTP/1.1 200"), answer[:200])
        self.assertIn(b'"identity": "alice"', answer)

        answer = exchange(b"HEAD / HTTP/1.1\r\nConnection: close\r\n\r\n")
        head, _, body = answer.partition(b"\r\n\r\n")
        self.assertTrue(head.startswith(b"HTTP/1.1 200"), answer[:200])
        self.assertIn(b"Content-Length:", head)
        self.assertEqual(body, b"")

        sock = socket.create_connection(("127.0.0.1", self.port), timeout=3)
        body = ('{"token": "%s"}' % token("alice")).encode()
        sock.sendall(b"POST /api/login HTTP/1.1\r\nExpect: 100-continue\r\nConnection: close\r\n"
                     b"Content-Length: " + str(len(body)).encode() + b"\r\n\r\n")
        self.assertTrue(sock.recv(4096).startswith(b"HTTP/1.1 100 Continue"))
        sock.sendall(body)
        self.assertTrue(sock.recv(4096).startswith(b"HTTP/1.1 200"))
        sock.close()

        # A proxy's Basic credentials are not a wrong token: never shut out for them.
        for n in range(8):
            conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=3)
            conn.request("GET", "/api/jobs", headers={"Authorization": "Basic dXNlcjpwYXNz"})
            self.assertEqual(conn.getresponse().status, 401, f"Basic credentials {n + 1}")
            conn.close()
        self.assertEqual(self.get("/api/jobs")[0], 200)

    def test_wrong_tokens_back_off_per_client_address(self):
        self.start()

        def login(secret, source="127.0.0.1"):
            status, headers, _, _ = self.get("/api/login", identity=None, source=source,
                                             method="POST", body='{"token": "%s"}' % secret)
            return status, int(headers.get("retry-after", 0))

        for n in range(6):
            self.assertEqual(login("wrong-token")[0], 401, f"wrong token {n + 1}")
        status, retry = login("wrong-token")
        self.assertEqual(status, 429)
        self.assertGreaterEqual(retry, 1)
        self.assertEqual(login(token("alice"))[0], 429)  # shut out means shut out
        self.assertEqual(login(token("bob"), source="127.0.0.2")[0], 200)

        time.sleep(retry + 0.2)
        self.assertEqual(login("wrong-token")[0], 401)
        status, longer = login("wrong-token")
        self.assertEqual(status, 429)
        self.assertGreater(longer, retry)  # the interval grows

        # A bearer token on the API counts as a login.
        for n in range(6):
            self.assertEqual(self.get("/api/jobs", identity="nobody", source="127.0.0.3")[0], 401)
        self.assertEqual(self.get("/api/jobs", identity="nobody", source="127.0.0.3")[0], 429)
        self.assertEqual(self.get("/api/jobs", identity="alice", source="127.0.0.4")[0], 200)

        self.assertGreaterEqual(
            self.metric("hotbed_dashboard_login_refused_total", '{reason="backoff"}'), 4)
        self.assertEqual(
            self.metric("hotbed_dashboard_login_refused_total", '{reason="unknown_token"}'), 13)
        with open(self.log) as log:
            text = log.read()
        self.assertGreaterEqual(text.count("event=login_refused reason=backoff"), 4)
        self.assertIn("peer=127.0.0.3", text)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
