"""Builds the hotbed package; the protobuf and gRPC modules are generated from ../../proto at
build time (generate_stubs.py), so a source checkout installs without generating first:

    /usr/bin/python3 -m pip install --no-build-isolation --no-deps client/python
"""
import os
import sys

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))


class BuildPyWithStubs(build_py):
    """build_py, then the generated modules into the build folder (when proto/ is there)."""

    def run(self):
        super().run()
        sys.path.insert(0, HERE)
        try:
            import generate_stubs
        finally:
            sys.path.pop(0)
        if os.path.isdir(generate_stubs.DEFAULT_PROTO_DIR):
            generate_stubs.generate(self.build_lib)
        elif not os.path.isdir(os.path.join(HERE, "hotbed", "_generated", "hotbed")):
            raise RuntimeError("no proto/ folder and no generated modules: run "
                               "generate_stubs.sh in a source checkout first")


setup(cmdclass={"build_py": BuildPyWithStubs})
