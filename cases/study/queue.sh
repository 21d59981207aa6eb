#!/bin/bash
# Runs study.sh's runs two at a time (both cores of a 2-core machine), in the order given; a run
# with a results file of its whole duration is skipped, one that was stopped resumes from its
# checkpoint (study.sh). Start it in the background and start it again after an interruption:
#
#   nohup cases/study/queue.sh HOTBED_CLI OUT NAME... > OUT/queue.log 2>&1 &
set -uo pipefail
cli=$1 out=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
finished() { grep -q '"event":"done","state":"SUCCEEDED"' "$out/$1/progress.jsonl" 2>/dev/null; }
for name in "$@"; do
  if finished "$name"; then echo "$(date -u +%FT%TZ) $name: finished before"; continue; fi
  while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
  echo "$(date -u +%FT%TZ) $name: start"
  ( "$here/study.sh" "$cli" "$out" "$name"; echo "$(date -u +%FT%TZ) $name: exit $?" ) &
done
wait
