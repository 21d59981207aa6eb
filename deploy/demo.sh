#!/usr/bin/env bash
# The hotbed demo (DESIGN.md §9): starts hotbed-server on loopback with an embedded store,
# submits cases/demo.json through the CLI, streams its statistics live (in the terminal and on
# the dashboard, whose address it prints), fetches the results, plots them and stops the
# server.
# usage: deploy/demo.sh BUILD_DIR OUT_DIR
set -euo pipefail
build="${1:-build}"
out="${2:-out/demo}"
here="$(cd "$(dirname "$0")/.." && pwd)"
data="$out/hotbed-data"
mkdir -p "$out"
rm -rf "$data"

# A free loopback port, so the demo never collides with a running server.
free_port() { /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
port=$(free_port)
http_port=$(free_port)
export HOTBED_SERVER="127.0.0.1:$port"

"$build/server/hotbed-server" --listen "$HOTBED_SERVER" --data "$data" --max-concurrent 1 \
  --http "127.0.0.1:$http_port" > "$out/server.log" 2>&1 &
server=$!
trap 'kill -TERM $server 2>/dev/null; wait $server 2>/dev/null || true' EXIT
for _ in $(seq 1 50); do
  "$build/client/hotbed" list > /dev/null 2>&1 && break
  sleep 0.2
done
echo "hotbed-server on $HOTBED_SERVER (data in $data, log in $out/server.log)"
echo "dashboard: http://127.0.0.1:$http_port/ (open it now to follow the bed live)"

"$build/client/hotbed" validate "$here/cases/demo.json"
submitted=$("$build/client/hotbed" submit "$here/cases/demo.json" --label demo=yes)
job=${submitted%% *}
echo "submitted $job: live at http://127.0.0.1:$http_port/#/job/$job"
"$build/client/hotbed" watch "$job"
"$build/client/hotbed" fetch "$job" -o "$out"
PYTHONPATH="$here/client/python" /usr/bin/python3 -m hotbed.plots "$out/results.h5" \
  -o "$out/overview.png" --title "hotbed demo: 600 spheres settled, then fluidized by gas at 130 °C ($job)"
echo "results in $out: results.h5 (ParaView: results.xmf), overview.png"
