#!/bin/bash
# The study of docs/paper.md, run by run: each run is one `hotbed run` of a paper case with the
# overrides below, single-threaded, in OUT/NAME; a run that was stopped resumes from its
# checkpoint when started again. The runs marked FROM_SETTLED start from one settled bed (the
# "settled" run), as `hotbed sweep --settle-once` would on a server; the preheated ones settle
# on their own, since a start state keeps the particles' temperatures.
#
#   cases/study/study.sh HOTBED_CLI OUT NAME...      e.g. study.sh build/client/hotbed runs settled p130
#   cases/study/study.sh HOTBED_CLI OUT --list
#
# Two runs side by side use both cores of a 2-core machine; start each in the background.
set -euo pipefail
cli=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
cases=$(dirname "$here")
dt=4e-6  # the step of docs/paper.md §2 (convergence check against 5e-7)

# name | case | overrides (after the common ones). f110_4umf: a bed that keeps bubbling, for the
# forecast's false warnings (docs/paper.md §7); it settles itself, so it needs no settled run.
runs() {
  cat <<RUNS
settled|paper_110C.json|numerics.duration_s=0
p100|paper_100C.json|FROM_SETTLED
p110|paper_110C.json|FROM_SETTLED numerics.duration_s=30
p120|paper_120C.json|FROM_SETTLED
p130|paper_130C.json|FROM_SETTLED
p110_seed2|paper_110C.json|seed=2 numerics.duration_s=2
p110_seed3|paper_110C.json|seed=3 numerics.duration_s=2
p110_seed4|paper_110C.json|seed=4 numerics.duration_s=2
p110_dt05|paper_110C.json|numerics.dem_time_step_s=5e-7 numerics.duration_s=2
p110_dt2|paper_110C.json|numerics.dem_time_step_s=2e-6 numerics.duration_s=2
p130_preheated|paper_130C.json|PREHEATED=403.15 numerics.duration_s=2
p110_preheated_delayed|paper_110C.json|PREHEATED=383.15 bridges.start_delay_s=0.25 numerics.duration_s=20
p110_preheated_delayed_frozen|paper_110C.json|PREHEATED=383.15 bridges.start_delay_s=0.25 numerics.duration_s=20 agglomerates.frozen_rotation=true
p110_frozen|paper_110C.json|FROM_SETTLED agglomerates.frozen_rotation=true
p110_4umf|paper_110C.json|FROM_SETTLED gas.inlet_superficial_velocity_m_per_s=1.84
p110_2umf|paper_110C.json|FROM_SETTLED gas.inlet_superficial_velocity_m_per_s=0.92 numerics.duration_s=2
p110_5umf|paper_110C.json|FROM_SETTLED gas.inlet_superficial_velocity_m_per_s=2.3 numerics.duration_s=2
f110_4umf|paper_110C.json|gas.inlet_superficial_velocity_m_per_s=1.84
RUNS
  # The step convergence of §2: each seed settles itself at its own step, then 2 s of gas.
  for step in 5e-7 1e-6 2e-6 4e-6; do
    for seed in 1 2 3; do
      echo "conv_${step}_s${seed}|paper_110C.json|seed=${seed} numerics.dem_time_step_s=${step} numerics.duration_s=2"
    done
  done
  for step in 5e-7 4e-6; do
    for seed in 1 2; do
      echo "conv130_${step}_s${seed}|paper_130C.json|seed=${seed} numerics.dem_time_step_s=${step} numerics.duration_s=2"
    done
  done
}

if [ "${1:-}" = "--list" ]; then runs | cut -d'|' -f1; exit 0; fi

for name in "$@"; do
  line=$(runs | grep "^$name|") || { echo "unknown run $name (--list lists them)" >&2; exit 2; }
  IFS='|' read -r _ case overrides <<<"$line"
  sets=(--set "numerics.dem_time_step_s=$dt")
  for o in $overrides; do
    case $o in
      FROM_SETTLED) sets+=(--set settling.enabled=false
                           --set "start_state.checkpoint_path=$(realpath "$out")/settled/checkpoint.h5") ;;
      # The bed and the gas in it start at the inlet temperature T (docs/paper.md §3).
      PREHEATED=*) t=${o#PREHEATED=}
                   sets+=(--set "particles.species[0].temperature_k=$t"
                          --set "particles.species[1].temperature_k=$t"
                          --set "gas.initial_temperature_k=$t") ;;
      *) sets+=(--set "$o") ;;
    esac
  done
  dir=$out/$name
  mkdir -p "$dir"
  restart=()
  [ -f "$dir/checkpoint.h5" ] && [ "$name" != settled ] && restart=(--restart "$dir/checkpoint.h5")
  echo "$(date -u +%FT%TZ) $name: $case ${sets[*]} ${restart[*]}" >>"$dir/launch.log"
  "$cli" run "$cases/$case" -o "$dir" --threads 1 --json "${sets[@]}" "${restart[@]}" \
    >>"$dir/progress.jsonl" 2>>"$dir/stderr.log"
done
