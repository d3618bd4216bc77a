#!/usr/bin/env bash
# A coarse five-impact erosion case on the sph-fe tier, end to end (issue 6):
# finite positive erosion rate, energy balance under 2 %, mass loss never
# negative nor decreasing, the rate equal to a least-squares slope computed
# here from the per-impact masses, the same numbers from a second run, and a
# ParaView file whose every dataset exists with the shape it names.
#   erosion_case_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
spec="$src/cases/erosion-five-impacts-coarse.json"
for run in a b; do
  "$bin" run "$spec" -o "$out/$run" -j 1 -q --no-plots >"$out/$run.log" 2>&1 || { cat "$out/$run.log"; exit 1; }
done
exec /usr/bin/python3 "$src/tests/integration/check_erosion_case.py" "$out/a" "$out/b"
