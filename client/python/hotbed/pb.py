"""The generated protobuf and gRPC modules, under short names.

    from hotbed.pb import case_pb2, service_pb2

Generate them first with client/python/generate_stubs.sh (or build the CMake target
`hotbed_python_stubs`, or install the package with pip, which generates them).
"""
try:
    from hotbed._generated.google.rpc import error_details_pb2, status_pb2
    from hotbed._generated.hotbed.v1 import case_pb2, service_pb2, service_pb2_grpc
except ImportError as error:  # pragma: no cover - depends on the installation
    raise ImportError(
        "the hotbed protobuf modules are missing: run client/python/generate_stubs.sh, or put "
        "the build tree's python/ folder on PYTHONPATH after client/python") from error

__all__ = ["case_pb2", "service_pb2", "service_pb2_grpc", "status_pb2", "error_details_pb2"]
