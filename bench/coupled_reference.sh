#!/usr/bin/env bash
# The coupled reference bed (PHYSICS.md §1, issue: coupled benchmark): the 5000 spheres of the
# shared packed start state (shared/bench/packed.data), the gas switched on at once at
# 0.75 m/s on the 20 × 80 grid, no heat, no bridges, for DURATION s of fluidization, at the
# paper's DEM step 5e-7 s and at 2e-6 s (CFD step 1e-4 s). Prints, per step and thread count,
#   dt threads wall_s_per_simulated_s gas_share coupling_share dem_share particle_steps_per_s
# where DEM is everything that is not the gas solve or the coupling (contacts, integration,
# neighbour lists, statistics and output).
# usage: bench/coupled_reference.sh [DURATION] [THREADS...]      (defaults: 0.1 s, 1 2)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shared="${HOTBED_SHARED_BENCH:-$here/../../shared/bench}"
cli="${HOTBED_CLI:-$here/../build/client/hotbed}"
duration="${1:-0.1}"
shift || true
threads="${*:-1 2}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The fluidization case with its random placement replaced by the packed start state.
python3 - "$here/../cases/validation/reference_bed_fluidization.json" "$shared/packed.data" \
  > "$work/case.json" <<'PY'
import json, sys
case = json.load(open(sys.argv[1]))
case["particles"] = {"source": "PARTICLE_SOURCE_FILE", "file": {"path": sys.argv[2]}}
case["settling"] = {"enabled": False}
print(json.dumps(case))
PY
for dt in 5e-7 2e-6; do
  for t in $threads; do
    "$cli" run "$work/case.json" -o "$work/run" --threads "$t" --json \
      --set "numerics.duration_s=$duration" \
      --set "numerics.dem_time_step_s=$dt" --set output.snapshot_interval_s=0 \
      --set output.checkpoint_interval_s=0 | tail -n 1 |
      python3 -c '
import json, sys
d = json.loads(sys.stdin.read()); dt, t, T = sys.argv[1:4]
w, g, c = d["wall_seconds"], d["gas_seconds"], d["coupling_seconds"]
rate = d["particle_steps_per_s"]
print(f"{dt} {t} {w / float(T):.1f} {g / w:.3f} {c / w:.3f} {(w - g - c) / w:.3f} {rate:.3g}")
' "$dt" "$t" "$duration"
  done
done
