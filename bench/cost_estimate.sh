#!/usr/bin/env bash
# How far the server's wall-time estimate (the calibrated cost model, sim/cost_model.h) lands
# from the measured wall time: starts hotbed-server on a fresh data directory (it calibrates
# itself), asks ValidateCase for cases/demo.json and for the first simulated second of
# cases/paper_110C.json (its settling), stops the server, then runs both with `hotbed run` on
# the same number of threads and prints, per case,
#   case estimate_s measured_s error_percent
# once for the calibrated model and once for what the server said before its calibration was
# done (the built-in rates, sim::built_in_cost_model).
# usage: bench/cost_estimate.sh [THREADS]          (default 2)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${BUILD:-$here/../build}"
threads="${1:-2}"
work="$(mktemp -d)"
server_pid=""
trap '[ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null; rm -rf "$work"' EXIT
port=$((20000 + RANDOM % 20000))
"$build/server/hotbed-server" --listen "127.0.0.1:$port" --data "$work/data" \
  --threads "$threads" > "$work/server.log" 2>&1 &
server_pid=$!
export HOTBED_SERVER="127.0.0.1:$port"
paper_first_second=(--set numerics.duration_s=0.0001)
estimate() {  # CASE [--set ...]: the estimate in seconds
  "$build/client/hotbed" validate "$@" --json | /usr/bin/python3 -c '
import json, sys
e = json.loads(sys.stdin.read())["estimate"]
print(e.get("wall_seconds_estimate", e.get("wallSecondsEstimate")))'
}
# First what a fresh server says while it calibrates (the built-in rates), as soon as it answers.
for _ in $(seq 1 100); do
  "$build/client/hotbed" validate "$here/../cases/demo.json" --json > /dev/null 2>&1 && break
  sleep 0.05
done
grep -q "^correction" "$work/data/cost_model.txt" 2>/dev/null &&
  echo "# the calibration finished before the first estimate: no built-in estimate" >&2
demo_before=$(estimate "$here/../cases/demo.json")
paper_before=$(estimate "$here/../cases/paper_110C.json" "${paper_first_second[@]}")
for _ in $(seq 1 600); do
  grep -q "^correction" "$work/data/cost_model.txt" 2>/dev/null && break
  sleep 0.1
done
grep -q "^correction" "$work/data/cost_model.txt" || { cat "$work/server.log" >&2; exit 1; }
demo_estimate=$(estimate "$here/../cases/demo.json")
paper_estimate=$(estimate "$here/../cases/paper_110C.json" "${paper_first_second[@]}")
kill "$server_pid"; wait "$server_pid" 2>/dev/null || true; server_pid=""
measure() {  # CASE [--set ...]: the measured wall seconds of a local run
  "$build/client/hotbed" run "$@" -o "$work/run" --threads "$threads" --json | tail -n 1 |
    /usr/bin/python3 -c 'import json, sys; print(json.loads(sys.stdin.read())["wall_seconds"])'
  rm -rf "$work/run"
}
demo_measured=$(measure "$here/../cases/demo.json")
paper_measured=$(measure "$here/../cases/paper_110C.json" "${paper_first_second[@]}")
report() {
  /usr/bin/python3 -c 'import sys; n, e, m = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
print(f"{n} {e:.1f} {m:.1f} {100 * (e - m) / m:+.1f}")' "$@"
}
echo "# case estimate_s measured_s error_percent (threads $threads)"
report demo "$demo_estimate" "$demo_measured"
report paper_110C_first_second "$paper_estimate" "$paper_measured"
echo "# before the calibration (built-in rates)"
report demo "$demo_before" "$demo_measured"
report paper_110C_first_second "$paper_before" "$paper_measured"
echo "# calibrated: $(grep '^rate' "$work/data/cost_model.txt" | tr '\n' ' ')"
