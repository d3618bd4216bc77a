#!/usr/bin/env bash
# The steady-state pipeline end to end on a small sph patch study (issue 22):
# replicate ids and seeds, aim points in the patch, removed = failed +
# detached per impact, each case's steady rate against a hand computation
# from its increments, the table's mean over replicates, the schema, the
# HDF5 groups.
#   patch_steady_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$bin" run "$src/cases/verify/patch-steady-sph.json" -o "$out/run" -q --no-plots >"$out/log" 2>&1 || { cat "$out/log"; exit 1; }
exec /usr/bin/python3 "$src/tests/integration/check_patch_steady.py" "$out/run"
