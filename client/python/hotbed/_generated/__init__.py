"""Generated protobuf and gRPC modules of proto/ (not committed; see generate_stubs.py).

The generated imports are rewritten to `hotbed._generated.<proto package>`, so the modules are
found as subpackages of this one. Besides this folder, the `hotbed/_generated` folder of every
other sys.path entry is part of this package too, so a source checkout can use the stubs that
the build generates into its tree: PYTHONPATH=client/python:BUILD/python. (pkgutil.extend_path
would only search the parent package's path, which holds the source folder alone.)
"""
import os
import sys

_entry = _candidate = None
for _entry in sys.path:
    _candidate = os.path.join(_entry or os.curdir, "hotbed", "_generated")
    if os.path.isdir(_candidate) and all(
            not os.path.samefile(_candidate, p) for p in __path__ if os.path.isdir(p)):
        __path__.append(_candidate)
del _entry, _candidate
