#!/usr/bin/python3
"""Generates the Python protobuf and gRPC modules of the hotbed protos.

    generate_stubs.py [OUT_DIR] [--proto-dir DIR] [--protoc PROTOC] [--plugin PLUGIN]

writes OUT_DIR/hotbed/_generated/{hotbed/v1,google/rpc}/*_pb2*.py (OUT_DIR defaults to the
folder of this script, i.e. in-tree next to the package sources; the generated files are not
committed). The CMake target `hotbed_python_stubs` calls it with OUT_DIR in the build tree.

protoc writes `from hotbed.v1 import case_pb2`, which would resolve against this package's
own top-level name `hotbed` rather than the generated tree. The imports of generated modules
are therefore rewritten to absolute imports under `hotbed._generated` (e.g.
`from hotbed._generated.hotbed.v1 import case_pb2`). That needs no sys.path changes, cannot
pick up another distribution's `google.rpc`, and works the same in-tree, from the build tree
and when installed with pip.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PROTO_DIR = os.path.normpath(os.path.join(HERE, "..", "..", "proto"))
PROTOS = (
    "hotbed/v1/case.proto",
    "hotbed/v1/service.proto",
    "google/rpc/status.proto",
    "google/rpc/error_details.proto",
)
# Top-level proto packages generated here; imports of anything else (google.protobuf) stay.
GENERATED_PACKAGES = ("hotbed", "google.rpc")
_IMPORT = re.compile(r"^(from|import) (%s)(\.| )" % "|".join(
    re.escape(p) for p in GENERATED_PACKAGES), re.MULTILINE)


def _rewrite(text: str) -> str:
    """Moves imports of generated modules under hotbed._generated."""
    return _IMPORT.sub(lambda m: f"{m.group(1)} hotbed._generated.{m.group(2)}{m.group(3)}",
                       text)


def generate(out_dir: str, proto_dir: str = DEFAULT_PROTO_DIR, protoc: str = "protoc",
             plugin: str = "/usr/bin/grpc_python_plugin") -> str:
    """Generates the modules into OUT_DIR/hotbed/_generated; returns that folder."""
    target = os.path.join(out_dir, "hotbed", "_generated")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(
            [protoc, f"-I{proto_dir}", f"--python_out={tmp}", f"--grpc_python_out={tmp}",
             f"--plugin=protoc-gen-grpc_python={plugin}",
             *(os.path.join(proto_dir, p) for p in PROTOS)],
            check=True)
        for root, _dirs, files in os.walk(tmp):
            rel = os.path.relpath(root, tmp)
            dest = os.path.normpath(os.path.join(target, rel))
            os.makedirs(dest, exist_ok=True)
            if rel != ".":
                init = os.path.join(dest, "__init__.py")
                if not os.path.exists(init):
                    with open(init, "w", encoding="utf-8") as f:
                        f.write("")
            for name in files:
                with open(os.path.join(root, name), encoding="utf-8") as f:
                    text = _rewrite(f.read())
                tmp_out = os.path.join(dest, name + ".tmp")
                with open(tmp_out, "w", encoding="utf-8") as f:
                    f.write(text)
                os.replace(tmp_out, os.path.join(dest, name))
    # The package's own hand-written __init__.py, when generating outside the source tree.
    init = os.path.join(target, "__init__.py")
    source_init = os.path.join(HERE, "hotbed", "_generated", "__init__.py")
    if os.path.abspath(init) != os.path.abspath(source_init) and os.path.exists(source_init):
        shutil.copyfile(source_init, init)
    return target


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", nargs="?", default=HERE)
    parser.add_argument("--proto-dir", default=DEFAULT_PROTO_DIR)
    parser.add_argument("--protoc", default=shutil.which("protoc") or "protoc")
    parser.add_argument("--plugin", default="/usr/bin/grpc_python_plugin")
    args = parser.parse_args(argv)
    target = generate(args.out_dir, args.proto_dir, args.protoc, args.plugin)
    print(f"generated {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
