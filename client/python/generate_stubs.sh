#!/bin/sh
# Generates the Python stubs of the hotbed protos into OUT_DIR/hotbed/_generated
# (default: in-tree, next to the package sources). See generate_stubs.py.
#   client/python/generate_stubs.sh [OUT_DIR]
set -eu
exec /usr/bin/python3 "$(dirname "$0")/generate_stubs.py" "$@"
