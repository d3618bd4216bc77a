#!/usr/bin/env bash
# Hertz on the sph-fe tier at a/spacing = 2 and 3: each run passes its own
# checks (10 % of Hertz, energy 1 %), and the error falls as the resolution
# rises — the contact time against quasi-static Hertz, the indentation
# against the continuum limit of this finite, dynamic problem (6.077 um: the
# fe tier's three-point extrapolation from a/size = 3, 4, 6, which the
# sph-fe tier's own extrapolation meets within 0.1 %; scripts/hertz-limit,
# docs/verification.md). The indentation of quasi-static Hertz (6.222 um)
# is 2.4 % above that limit, so against Hertz the coarse run's error is
# smaller by luck.
#   hertz_convergence_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail=0
for spec in sph-fe-hertz-coarse sph-fe-hertz; do
  "$bin" run "$src/cases/verify/$spec.json" -o "$out/$spec" -j 1 -q --no-plots || fail=1
done
/usr/bin/python3 - "$out" <<'PY' || fail=1
import json, os, sys
out = sys.argv[1]
def impact(name):
    return json.load(open(os.path.join(out, name, "summary.json")))["cases"][0]["impacts"][0]
coarse, medium = impact("sph-fe-hertz-coarse"), impact("sph-fe-hertz")
hertz_contact_s, limit_indentation_m = 9.146e-07, 6.077e-06
ok = True
for q, ref in (("contact_duration_s", hertz_contact_s), ("max_indentation_m", limit_indentation_m)):
    e2, e3 = (abs(r[q] / ref - 1) for r in (coarse, medium))
    falls = e3 < e2
    ok &= falls
    print(f"{q}: error {100 * e2:.2f} % at a/spacing 2, {100 * e3:.2f} % at 3 -> {'falls' if falls else 'DOES NOT FALL'}")
sys.exit(0 if ok else 1)
PY
exit $fail
