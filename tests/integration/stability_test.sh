#!/usr/bin/env bash
# Where methods fail (issue 5): at 500 m/s normal impact the fe tier must fail
# — go unstable with its diagnostic, or finish with hourglass control holding
# more than 20 % of the internal energy (4x the 5 % criterion: an answer the
# mesh can no longer give) — and the sph tier must complete with a bounded
# energy error. A change that moves either border fails this test.
#   stability_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail=0
"$bin" run "$src/cases/stability-fe-500.json" -o "$out/fe" -j 1 -q --no-plots >/dev/null 2>&1
/usr/bin/python3 - "$out/fe/summary.json" <<'PY' || fail=1
import json, sys
c = json.load(open(sys.argv[1]))["cases"][0]
hg = c["hourglass_energy_ratio"]
print("fe 500 m/s:", c["status"], "-", c["diagnostics"], "- hourglass / internal energy", hg)
unstable = c["status"] == "unstable" and c["diagnostics"]
hourglass_dominated = c["status"] == "ok" and hg is not None and hg > 0.2
sys.exit(0 if unstable or hourglass_dominated else 1)
PY
"$bin" run "$src/cases/stability-sph-500.json" -o "$out/sph" -j 1 -q --no-plots >/dev/null 2>&1 || fail=1
/usr/bin/python3 - "$out/sph/summary.json" <<'PY' || fail=1
import json, sys
c = json.load(open(sys.argv[1]))["cases"][0]
print("sph 500 m/s:", c["status"], "energy balance error", c["energy_balance_error"])
sys.exit(0 if c["status"] == "ok" and abs(c["energy_balance_error"]) < 0.02 else 1)
PY
exit $fail
