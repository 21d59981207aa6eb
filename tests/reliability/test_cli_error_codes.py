#!/usr/bin/python3
"""The CLI names the gRPC code of every failure, so that a user can tell a server too old for a
call (UNIMPLEMENTED) from a server's bug (INTERNAL) or an unknown failure (UNKNOWN), where it
once printed "ERROR" for all three. A bare gRPC server that serves nothing answers every call
UNIMPLEMENTED; a generic handler answers INTERNAL and UNKNOWN as asked.

usage: test_cli_error_codes.py CLI_BINARY
"""
import os
import subprocess
import sys
import unittest
from concurrent import futures

import grpc

CLI = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/client/hotbed")


class Failing(grpc.GenericRpcHandler):
    """Fails every call with the code the test asks for."""

    def __init__(self):
        self.code = grpc.StatusCode.INTERNAL

    def service(self, handler_call_details):
        def fail(request, context):
            context.abort(self.code, f"a {self.code.name} from the test server")
        return grpc.unary_unary_rpc_method_handler(fail)


class CliErrorCodes(unittest.TestCase):
    def cli(self, port, *args):
        return subprocess.run([CLI, *args, "--server", f"127.0.0.1:{port}"], capture_output=True,
                              text=True, timeout=60)

    def test_unimplemented_is_named(self):
        server = grpc.server(futures.ThreadPoolExecutor(max_workers=2))
        port = server.add_insecure_port("127.0.0.1:0")
        server.start()
        try:
            r = self.cli(port, "list")
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("UNIMPLEMENTED", r.stdout + r.stderr)
        finally:
            server.stop(0)

    def test_internal_and_unknown_are_named(self):
        handler = Failing()
        server = grpc.server(futures.ThreadPoolExecutor(max_workers=2), handlers=[handler])
        port = server.add_insecure_port("127.0.0.1:0")
        server.start()
        try:
            for code in (grpc.StatusCode.INTERNAL, grpc.StatusCode.UNKNOWN,
                         grpc.StatusCode.DATA_LOSS):
                handler.code = code
                r = self.cli(port, "status", "j-0123456789abcdef")
                self.assertNotEqual(r.returncode, 0)
                self.assertIn(code.name, r.stdout + r.stderr, code)
                self.assertNotIn("ERROR:", r.stdout + r.stderr)
        finally:
            server.stop(0)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
