#!/usr/bin/env bash
# The per-ISA builds of the batch kernel (src/hotbed/sim/isa/) must define no symbol outside
# their own namespace: an inline function emitted there with AVX-512 code, and picked by the
# linker for the rest of the engine, would make the binary crash on a CPU without AVX-512.
# usage: isa_objects_are_self_contained.sh OBJECT...
set -euo pipefail
status=0
for object in "$@"; do
  leaked=$(nm -C --defined-only "$object" | awk '$2 ~ /^[TWVuiD]$/' |
           grep -vE 'hotbed::sim::(baseline|avx2|avx512)::' || true)
  if [ -n "$leaked" ]; then
    echo "$object defines symbols outside its ISA namespace:"
    echo "$leaked"
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "1 passed, 0 failed"
exit "$status"
