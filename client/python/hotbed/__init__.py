"""hotbed: the Python side of the hotbed simulation service.

- hotbed.client: Client, a typed client of hotbed-server (needs the generated stubs,
  client/python/generate_stubs.sh), HotbedError, load_case
- hotbed.sweep: sweep() and wait_all() over a grid of case fields (import hotbed.sweep)
- hotbed.plots: figures of a results.h5 with matplotlib

The client and the sweeps are imported on first use, so `hotbed.plots` works without the
generated stubs or grpc.
"""
__all__ = ["Client", "HotbedError", "load_case"]

_LAZY = {"Client": "hotbed.client", "HotbedError": "hotbed.client",
         "load_case": "hotbed.client"}


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'hotbed' has no attribute {name!r}")
