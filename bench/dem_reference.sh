#!/usr/bin/env bash
# hotbed's DEM on the two start states of shared/bench, printed like shared/bench/peers.sh:
#   hotbed <phase> <threads> <particle_steps_per_s>     (median of REPS runs)
# usage: bench/dem_reference.sh [--threads N] [--reps R] [--build DIR]
#   settle: fill.data, 40,000 steps;  dense: packed.data, 20,000 steps
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shared="${HOTBED_SHARED_BENCH:-$here/../../shared/bench}"
build="$here/../build"
threads_list="1 2"
reps="${REPS:-3}"
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads_list="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done
exe="$build/bench/dem_reference"
[ -x "$exe" ] || { echo "missing $exe: build first (make build)" >&2; exit 1; }
for phase in ${PHASES:-settle dense}; do
  if [ "$phase" = settle ]; then data="$shared/fill.data"; steps="${SETTLE_STEPS:-40000}"
  else data="$shared/packed.data"; steps="${DENSE_STEPS:-20000}"; fi
  for t in $threads_list; do
    values=()
    for _ in $(seq 1 "$reps"); do
      values+=("$(OMP_NUM_THREADS=$t OMP_PROC_BIND=true "$exe" "$phase" "$data" "$steps" "$t" \
                  | awk '{print $4}')")
    done
    median=$(printf '%s\n' "${values[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    echo "hotbed $phase $t $median"
  done
done
