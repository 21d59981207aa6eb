"""hotbed-server as a process for the Python tests: started on a free loopback port with its
data directory, waited for until it answers, stopped with SIGTERM."""
import socket
import subprocess
import time

import grpc

from hotbed.client import Client, HotbedError


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ServerProcess:
    """A running hotbed-server started with `args` beyond --listen and --data; `client` talks
    to it, with `token` when given; its log goes to the file `log` when given (appended to).
    `address` reuses a listen address (a restart); `env` replaces the environment."""

    def __init__(self, binary, data_dir, *args, token=None, log=None, timeout_s=30.0,
                 address=None, env=None):
        self.address = address or f"127.0.0.1:{free_port()}"
        self.log = open(log, "ab") if log else subprocess.DEVNULL
        self.proc = subprocess.Popen(
            [binary, "--listen", self.address, "--data", data_dir, *args],
            stdout=self.log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + timeout_s
        # Wait for the port first: a gRPC channel that finds it closed backs off for seconds.
        while self.proc.poll() is None and time.time() < deadline:
            with socket.socket() as probe:
                if probe.connect_ex(("127.0.0.1", int(self.address.rsplit(":", 1)[1]))) == 0:
                    break
            time.sleep(0.02)
        self.client = Client(self.address, token=token)
        while True:
            try:
                self.info = self.client.server_info()
                return
            except HotbedError as error:
                if error.code != grpc.StatusCode.UNAVAILABLE or time.time() > deadline or \
                        self.proc.poll() is not None:
                    self.stop()
                    raise
                time.sleep(0.1)

    def stop(self):
        self.client.close()
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        if self.log is not subprocess.DEVNULL:
            self.log.close()
