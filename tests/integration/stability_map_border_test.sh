#!/usr/bin/env bash
# The borders of the stability map (issue 7), kept as a test: for each tier a
# point just inside (ok: finished, |energy balance error| < 2 %, on fe
# hourglass < 20 % of the internal energy) and one just outside (unstable, or
# finished past one of those limits), from studies/stability-map-ti64.json as
# run on 606bc31 (docs/speed-accuracy.md); the sph border at 40 um moved from
# above 300 to 250-300 m/s when the target began to settle between impacts
# (3ac25fb). A change that moves a border fails. It also keeps where methods
# fail (issue 5): at 200 m/s on the same 40 um mesh and step the fe tier has
# lost its answer to hourglass modes while the sph-fe tier completes.
#   stability_map_border_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail=0
for spec in "$src"/cases/stability-map/border-*.json; do
  name=$(basename "$spec" .json)
  "$bin" run "$spec" -o "$out/$name" -j 2 -q --no-plots >/dev/null 2>&1
  [ -f "$out/$name/summary.json" ] || { echo "$name: no summary.json"; fail=1; }
done
/usr/bin/python3 - "$out" <<'PY' || fail=1
import json, sys
from pathlib import Path
# (spec, speed m/s) -> expected side of the border
expected = {
    ("border-fe-40um-cfl0.6", 105): "ok", ("border-fe-40um-cfl0.6", 200): "outside",
    ("border-sph-fe-40um-cfl0.6", 200): "ok",
    ("border-sph-fe-20um-cfl0.6", 105): "ok", ("border-sph-fe-20um-cfl0.6", 300): "outside",
    ("border-sph-40um-cfl0.3", 250): "ok", ("border-sph-40um-cfl0.3", 300): "outside",
    ("border-sph-40um-cfl0.6", 300): "outside",
}
bad = 0
for (name, speed), want in expected.items():
    cases = json.load(open(Path(sys.argv[1]) / name / "summary.json"))["cases"]
    c = next(c for c in cases if c["velocity_m_s"] == speed)
    e, hg = c.get("energy_balance_error"), c.get("hourglass_energy_ratio")
    ok = (c["status"] == "ok" and e is not None and abs(e) < 0.02
          and (c["tier"] != "fe" or hg is None or hg < 0.2))
    got = "ok" if ok else "outside"
    print(f"{name} {speed:g} m/s: {c['status']}, energy balance {e}, hourglass/internal {hg} -> {got} (expected {want})")
    bad += got != want
sys.exit(1 if bad else 0)
PY
exit $fail
