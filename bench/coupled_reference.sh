#!/usr/bin/env bash
# The coupled reference bed (PHYSICS.md §1): the 5000 spheres of the shared packed start state
# (shared/bench/packed.data), the gas switched on at once at 0.75 m/s on the 20 × 80 grid, for
# DURATION s of fluidization, at the DEM steps DTS (default 4e-6 1e-6 5e-7 s; CFD step 1e-4 s),
# in the models MODELS (default `full`): `gas` (drag only, no heat, no bridges) and `full` (gas,
# heat and bridges: inlet gas at 110 °C, spheres at the softening point, as
# cases/paper_110C.json). ROUNDS rounds alternate every configuration; the medians over the
# rounds are printed per configuration:
#   model dt threads wall_s_per_simulated_s particle_steps_per_s dem gas coupling heat bridges output
# (shares of the wall time). Gas, coupling, heat and output are timed by the engine; `bridges`
# is the full run's extra time over the same run with bridges off, measured in the same round;
# DEM is the rest (contacts, integration, neighbour lists).
# With BASE_CLI (a `hotbed` built from an earlier commit), each round also runs the full model
# with it right after this build's, and the comparison comes last:
#   compare dt threads base_wall_s_per_simulated_s wall_s_per_simulated_s speedup
# usage: bench/coupled_reference.sh [DURATION] [ROUNDS] [THREADS...]   (defaults: 0.05 s, 3, 1 2)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
shared="${HOTBED_SHARED_BENCH:-$here/../../shared/bench}"
cli="${HOTBED_CLI:-$here/../build/client/hotbed}"
duration="${1:-0.05}"
rounds="${2:-3}"
shift 2 || shift $# || true
threads="${*:-1 2}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The fluidization case with its random placement replaced by the packed start state.
/usr/bin/python3 - "$here/../cases/validation/reference_bed_fluidization.json" \
  "$shared/packed.data" > "$work/case.json" <<'PY'
import json, sys
case = json.load(open(sys.argv[1]))
case["particles"] = {"source": "PARTICLE_SOURCE_FILE", "file": {"path": sys.argv[2]}}
case["settling"] = {"enabled": False}
print(json.dumps(case))
PY
full=(--set energy.enabled=true --set bridges.enabled=true --set gas.inlet_temperature_k=383.15)
one_run() {  # MODEL DT THREADS [--set ...]: prints the run's JSON summary line
  local dt="$2" t="$3"
  shift 3
  "${run_cli:-$cli}" run "$work/case.json" -o "$work/run" --threads "$t" --json \
    --set "numerics.duration_s=$duration" --set "numerics.dem_time_step_s=$dt" \
    --set output.snapshot_interval_s=0 --set output.checkpoint_interval_s=0 "$@" | tail -n 1
  rm -rf "$work/run"
}
: > "$work/lines.txt"
for round in $(seq 1 "$rounds"); do
  for dt in ${DTS:-4e-6 1e-6 5e-7}; do
    for t in $threads; do
      for model in ${MODELS:-full}; do
        if [ "$model" = gas ]; then
          echo "gas $dt $t $(one_run gas "$dt" "$t")" >> "$work/lines.txt"
          continue
        fi
        echo "full $dt $t $(one_run full "$dt" "$t" "${full[@]}")" >> "$work/lines.txt"
        if [ -n "${BASE_CLI:-}" ]; then
          echo "base $dt $t $(run_cli="$BASE_CLI" one_run full "$dt" "$t" "${full[@]}")" \
            >> "$work/lines.txt"
        fi
        echo "nobridges $dt $t $(one_run full "$dt" "$t" "${full[@]}" \
          --set bridges.enabled=false)" >> "$work/lines.txt"
      done
    done
  done
  echo "# round $round done" >&2
done
/usr/bin/python3 - "$work/lines.txt" "$duration" <<'PY'
import collections, json, statistics, sys
T = float(sys.argv[2])
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    model, dt, t, summary = line.split(" ", 3)
    runs[(model, dt, t)].append(json.loads(summary))
def med(xs): return statistics.median(xs)
print("# model dt threads wall_s_per_simulated_s particle_steps_per_s dem gas coupling heat bridges output")
for (model, dt, t), rs in runs.items():
    if model in ("nobridges", "base"):
        continue
    w = med([r["wall_seconds"] for r in rs])
    rate = med([r["particle_steps_per_s"] for r in rs])
    share = lambda k: med([r[k] / r["wall_seconds"] for r in rs])
    gas, coupling, heat, output = (share(k) for k in
                                   ("gas_seconds", "coupling_seconds", "heat_seconds", "output_seconds"))
    bridges = 0.0
    if model == "full":
        nb = runs[("nobridges", dt, t)]
        bridges = med([max(0.0, r["wall_seconds"] - n["wall_seconds"]) / r["wall_seconds"]
                       for r, n in zip(rs, nb)])
    dem = 1.0 - gas - coupling - heat - bridges - output
    print(f"{model} {dt} {t} {w / T:.1f} {rate:.3g} {dem:.3f} {gas:.3f} {coupling:.3f} "
          f"{heat:.3f} {bridges:.3f} {output:.3f}")
if any(model == "base" for model, _, _ in runs):
    print("# compare dt threads base_wall_s_per_simulated_s wall_s_per_simulated_s speedup")
    for (model, dt, t), rs in runs.items():
        if model != "full" or ("base", dt, t) not in runs:
            continue
        new = med([r["wall_seconds"] for r in rs])
        base = med([r["wall_seconds"] for r in runs[("base", dt, t)]])
        print(f"compare {dt} {t} {base / T:.1f} {new / T:.1f} {base / new:.2f}")
PY
