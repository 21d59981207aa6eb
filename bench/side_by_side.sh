#!/usr/bin/env bash
# hotbed's DEM beside the peer codes (shared/bench/peers.sh: LAMMPS granular, LAMMPS
# gran/hooke/history, LIGGGHTS) on the same start states, in one run. Rounds alternate
# peers and hotbed so that both see the same machine load; each prints
#   code phase ranks particle_steps_per_s
# and the medians over the rounds come last, with hotbed's ratio to the fastest peer.
# usage: bench/side_by_side.sh [ROUNDS]        (needs: apt-get install -y lammps liggghts)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shared="${HOTBED_SHARED_BENCH:-$here/../../shared/bench}"
rounds="${1:-3}"
log="${WORK:-/tmp/hotbed_side_by_side}"
mkdir -p "$log"
: > "$log/lines.txt"
for round in $(seq 1 "$rounds"); do
  echo "# round $round" >&2
  REPS=1 WORK="$log/peers" "$shared/peers.sh" 2>> "$log/peers.err" | tee -a "$log/lines.txt"
  REPS=1 HOTBED_SHARED_BENCH="$shared" "$here/dem_reference.sh" --threads "1 2" \
    | tee -a "$log/lines.txt"
done
echo "# medians over $rounds rounds (particle-steps/s)"
python3 - "$log/lines.txt" <<'PY'
import sys, statistics, collections
runs = collections.OrderedDict()
for line in open(sys.argv[1]):
    code, phase, ranks, rate = line.split()
    runs.setdefault((code, phase, ranks), []).append(float(rate))
med = {k: statistics.median(v) for k, v in runs.items()}
for (code, phase, ranks), m in med.items():
    print(f"{code} {phase} {ranks} {m:.3g}")
print("# hotbed / fastest peer at equal cores")
for (code, phase, ranks), m in med.items():
    if code != "hotbed":
        continue
    peers = {c: v for (c, p, r), v in med.items() if c != "hotbed" and p == phase and r == ranks}
    best = max(peers, key=peers.get)
    print(f"{phase} {ranks}: {m / peers[best]:.2f} x {best} ({peers[best]:.3g})")
PY
