#!/bin/bash
# Every figure and table of docs/paper.md, from the run folders that study.sh writes:
#
#   cases/study/figures.sh RUNS OUT        e.g. figures.sh /data/study docs/figures/paper
#
# Each group of runs goes through the report command (python3 -m hotbed.report) on its own and
# the figure it is quoted for is kept under its docs/paper.md name. A group is drawn only when
# every run in it has its results.h5 (else it is skipped with a word, and the figure already in
# OUT stays as it is), so the script may run while the study is still going.
set -euo pipefail
runs=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$(dirname "$here")")
python=/usr/bin/python3
export PYTHONPATH="$repo/client/python${PYTHONPATH:+:$PYTHONPATH}"
export HDF5_USE_FILE_LOCKING=FALSE  # a running engine holds its results.h5 open
mkdir -p "$out"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

missing() {  # the named runs without results, on one line
  local name gone=()
  for name in "$@"; do [ -f "$runs/$name/results.h5" ] || gone+=("$name"); done
  echo "${gone[*]}"
}

# report GROUP [report options --] RUN... : the report of those runs into $scratch/GROUP
report() {
  local group=$1 options=()
  shift
  while [ $# -gt 0 ] && [ "$1" != -- ]; do options+=("$1"); shift; done
  shift
  local gone
  gone=$(missing "$@")
  [ -z "$gone" ] || { echo "figures: $group skipped, no results yet for $gone" >&2; return 1; }
  $python -m hotbed.report "${@/#/$runs/}" -o "$scratch/$group" "${options[@]}" >/dev/null
}

# keep GROUP FIGURE NAME: $scratch/GROUP/FIGURE.{png,csv} as $out/NAME.{png,csv}
keep() {
  for ext in png csv; do
    [ -f "$scratch/$1/$2.$ext" ] && cp "$scratch/$1/$2.$ext" "$out/$3.$ext"
  done
  return 0
}

temperatures=(p100 p110 p120 p130)

# Figs. 1, 3–6: the four inlet temperatures (Fig. 1 of the 30 s run at 110 °C).
if report temperatures -- "${temperatures[@]}"; then
  keep temperatures fig1_snapshots_p110 fig1_snapshots_p110
  for f in fig3_agglomerate_count fig4_mass_distribution fig5_force_distributions \
           fig6_contact_time; do
    keep temperatures "$f" "$f"
  done
fi
# Fig. 2: profiles over the last second of 110 °C (30 s) and 130 °C (20 s).
report profiles -- p110 p130 && keep profiles fig2_temperature_profiles fig2_temperature_profiles
# Fig. 2b: three velocities at 110 °C over 1.5–2 s after gas-on.
report velocities --profile-time 2 --profile-window 0.5 -- p110 p110_2umf p110_5umf &&
  keep velocities fig2_temperature_profiles fig2_temperature_profiles_velocities
# Fig. 7: fluidization of the four temperatures and of the preheated beds.
report fluidization -- "${temperatures[@]}" p130_preheated p110_preheated_delayed &&
  keep fluidization fig7_fluidization fig7_fluidization
# Fig. 8: rotating against translation-only agglomerates, from the settled bed at 110 °C.
if report rotation -- p110 p110_frozen; then
  keep rotation fig7_fluidization fig8_rotation
  keep rotation fig3_agglomerate_count fig8_rotation_agglomerates
fi
# Fig. 9: the same comparison on the preheated bed whose bridges wait for the gas.
if report preheated_rotation --snapshot-times 6,12,20 -- \
     p110_preheated_delayed p110_preheated_delayed_frozen; then
  keep preheated_rotation fig7_fluidization fig9_preheated_rotation
  keep preheated_rotation fig3_agglomerate_count fig9_preheated_rotation_agglomerates
  keep preheated_rotation fig1_snapshots_p110_preheated_delayed fig9_preheated_snapshots
fi

# The time-step check (docs/paper.md §2): 4e-6 s and 2e-6 s against 5e-7 s, with the seeds.
seeds=(p110_seed2 p110_seed3 p110_seed4)
for study in p110:4e-6 p110_dt2:2e-6; do
  name=${study%%:*} step=${study##*:}
  gone=$(missing p110_dt05 "$name" "${seeds[@]}")
  [ -z "$gone" ] || { echo "figures: time step $step skipped, no results yet for $gone" >&2; continue; }
  $python "$here/convergence.py" "$runs/p110_dt05" "$runs/$name" "${seeds[@]/#/$runs/}" \
    -o "$scratch/step_$step" >"$out/timestep_check_$step.txt"
  suffix=$([ "$step" = 4e-6 ] && echo "" || echo "_$step")
  keep "step_$step" timestep_check "timestep_check$suffix"
done

# The numbers docs/paper.md quotes, one row per run and time.
mapfile -t all < <("$here/study.sh" - - --list | grep -v '^settled$')
gone=$(missing "${all[@]}")
if [ -z "$gone" ]; then
  $python "$here/summary.py" "${all[@]/#/$runs/}" -o "$out/run_summary.csv" >/dev/null
else
  echo "figures: run_summary.csv skipped, no results yet for $gone" >&2
fi
echo "figures: written to $out"
