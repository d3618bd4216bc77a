#!/usr/bin/env bash
# Schemas and parser cannot drift apart: every spec under cases/ and every
# bad spec is checked by an independent JSON Schema validator
# (python3-jsonschema), and fresh summary.json files of the ODE study and of
# an sph verification case against the summary schema.
set -euo pipefail
bin="$1"; root="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" run "$root/cases/paper-ti64-ode.json" -o "$tmp/study" --no-plots -q -j 2 2>/dev/null
"$bin" run "$root/cases/verify/sph-ti64-75.json" -o "$tmp/sph" --no-plots -q -j 1 >/dev/null 2>&1
/usr/bin/python3 "$root/tests/schema/check_schemas.py" "$root" "$tmp/study/summary.json" "$tmp/sph/summary.json"
