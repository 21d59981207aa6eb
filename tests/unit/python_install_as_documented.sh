#!/bin/bash
# The Python package installs exactly as the README says: its three install lines (a venv that
# sees Debian's packages, pip install of client/python, an import), run from the checkout with
# HOME in a temporary folder. Fails if the README's lines stop working on Debian 12.
#   usage: python_install_as_documented.sh SOURCE_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
lines=$(grep -E '^    (/usr/bin/python3 -m venv|~/\.venvs/hotbed/bin/)' "$source_dir/README.md")
[ "$(wc -l <<<"$lines")" -eq 3 ] || { echo "README: expected 3 install lines, found:"; echo "$lines"; exit 1; }
cd "$source_dir"
while IFS= read -r line; do
  echo "+ $line"
  HOME=$home bash -c "$line"
done <<<"$lines"
HOME=$home "$home/.venvs/hotbed/bin/python" -c \
  "from hotbed.pb import case_pb2, service_pb2_grpc; from hotbed.sweep import sweep; print('ok')"
