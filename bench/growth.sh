#!/usr/bin/env bash
# How the DEM's cost per particle-step and its memory grow with the bed: the shared packed
# state (shared/bench/packed.data, 5000 spheres in 60 × 1 × 240 mm) tiled K times side by side
# into a bed K times as wide (K = 1, 4, 20: 5000, 20000 and 100000 spheres of the same packing,
# the same contacts per sphere), stepped by bench/dem_reference like the dense phase.
# ROUNDS rounds alternate the sizes; medians are printed per size and thread count:
#   spheres threads particle_steps_per_s ns_per_particle_step peak_rss_bytes
# and last the memory per sphere from the 5000 → 100000 difference of the peak memory.
# usage: bench/growth.sh [ROUNDS] [THREADS...]            (defaults: 3, 1 2)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shared="${HOTBED_SHARED_BENCH:-$here/../../shared/bench}"
exe="${BUILD:-$here/../build}/bench/dem_reference"
rounds="${1:-3}"
shift || true
threads="${*:-1 2}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for k in 1 4 20; do
  /usr/bin/python3 - "$shared/packed.data" "$k" > "$work/bed_$k.data" <<'PY'
import sys
src, k = sys.argv[1], int(sys.argv[2])
lines = open(src).read().splitlines()
head, atoms, vels, section = [], [], [], None
for line in lines:
    s = line.strip()
    if s.startswith("Atoms"): section = "atoms"; continue
    if s.startswith("Velocities"): section = "vel"; continue
    if not s: continue
    if section is None: head.append(s)
    elif section == "atoms": atoms.append(s.split())
    else: vels.append(s.split())
n = len(atoms)
xhi = next(float(h.split()[1]) for h in head if h.endswith("xlo xhi"))
print("packed.data tiled %d times in x" % k)
print("%d atoms" % (n * k))
for h in head[1:]:
    if h.endswith("atoms"): continue
    if h.endswith("xlo xhi"): print("0 %r xlo xhi" % (xhi * k)); continue
    print(h)
print("\nAtoms # sphere\n")
for c in range(k):
    for a in atoms:
        i, t, d, rho, x, y, z = a[:7]
        print(int(i) + c * n, t, d, rho, repr(float(x) + c * xhi), y, z)
print("\nVelocities\n")
for c in range(k):
    for v in vels:
        print(int(v[0]) + c * n, *v[1:7])
PY
done
: > "$work/lines.txt"
for round in $(seq 1 "$rounds"); do
  for k in 1 4 20; do
    steps=$((20000 / k))
    for t in $threads; do
      line=$(OMP_NUM_THREADS=$t OMP_PROC_BIND=true "$exe" dense "$work/bed_$k.data" "$steps" "$t" \
             2>&1 | tr '\n' ' ')
      echo "$((5000 * k)) $t $line" >> "$work/lines.txt"
    done
  done
  echo "# round $round done" >&2
done
/usr/bin/python3 - "$work/lines.txt" <<'PY'
import collections, re, statistics, sys
rate, rss = collections.defaultdict(list), collections.defaultdict(list)
for line in open(sys.argv[1]):
    n, t = line.split()[:2]
    rate[(int(n), t)].append(float(re.search(r"hotbed dense \d+ (\d+)", line).group(1)))
    rss[(int(n), t)].append(int(re.search(r"peak_rss=(\d+)", line).group(1)))
print("# spheres threads particle_steps_per_s ns_per_particle_step peak_rss_bytes")
for (n, t), r in sorted(rate.items(), key=lambda kv: (kv[0][1], kv[0][0])):
    m = statistics.median(r)
    print(f"{n} {t} {m:.3g} {1e9 / m:.1f} {statistics.median(rss[(n, t)])}")
for t in sorted({t for _, t in rate}):
    small, big = statistics.median(rss[(5000, t)]), statistics.median(rss[(100000, t)])
    print(f"# memory per sphere at {t} threads: {(big - small) / 95000:.0f} bytes")
PY
