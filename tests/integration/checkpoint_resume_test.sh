#!/usr/bin/env bash
# Per-impact checkpoints through the command line (issue 22): a patch case
# killed with -9 after some impacts resumes from its last finished impact and
# gives the uninterrupted run's summary (wall times aside); a finished case
# run again with more impacts goes on from its last checkpoint.
#   checkpoint_resume_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
mkdir -p "$tmp/materials" && cp "$src/cases/materials/ti6al4v.json" "$tmp/materials/"
spec_with() {  # count -> a one-case sph patch spec
  /usr/bin/python3 - "$src/cases/verify/patch-steady-sph.json" "$1" > "$tmp/spec$1.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "checkpoint-test"
s["impacts"].pop("replicates")
s["impacts"]["count"] = int(sys.argv[2])
s["model"]["params"]["spacing_m"] = 5e-05  # 3.5 k particles: a few seconds per impact
s.pop("rate")
print(json.dumps(s, indent=2))
PY
}
spec_with 5; spec_with 7

"$bin" run "$tmp/spec5.json" -o "$tmp/clean" --no-plots -q -j 1 2>"$tmp/clean.err" || { cat "$tmp/clean.err"; exit 1; }
[ "$(ls "$tmp/clean/checkpoints"/*.h5 2>/dev/null | wc -l)" -eq 1 ] || bad "no checkpoint beside the finished case"

"$bin" run "$tmp/spec5.json" -o "$tmp/killed" --no-plots -j 1 2>"$tmp/killed.err" &
pid=$!
for _ in $(seq 600); do grep -q "impact 2/5 left contact" "$tmp/killed.err" 2>/dev/null && break; sleep 0.1; done
sleep 0.5
kill -9 "$pid"; wait "$pid" 2>/dev/null
grep -q "impact 2/5 left contact" "$tmp/killed.err" || bad "the killed run never reached impact 2"
[ -z "$(ls "$tmp/killed/cases"/*.h5 2>/dev/null)" ] || bad "the case finished before the kill: the test proves nothing"
"$bin" run "$tmp/spec5.json" -o "$tmp/killed" --no-plots -j 1 2>"$tmp/resume.err" || { cat "$tmp/resume.err"; bad "resume failed"; }
grep -q "resumed from the checkpoint after impact [2-4]/5" "$tmp/resume.err" || bad "did not resume from a checkpoint: $(grep -m3 -i checkpoint "$tmp/resume.err")"

/usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/same_summary.py" "$tmp/clean" "$tmp/killed" \
  || bad "the resumed summary differs from the uninterrupted one"

"$bin" run "$tmp/spec7.json" -o "$tmp/clean" --no-plots -j 1 2>"$tmp/extend.err" || { cat "$tmp/extend.err"; bad "extension failed"; }
grep -q "resumed from the checkpoint after impact 5/7" "$tmp/extend.err" || bad "the 7-impact case did not go on from the 5-impact one"
/usr/bin/python3 - "$tmp/clean/summary.json" "$tmp/killed/summary.json" <<'PY' || bad "the extended case's first five impacts differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
ca = next(c for c in a["cases"] if len(c["cumulative_mass_loss_mg"]) == 7)
cb = b["cases"][0]
same = ca["cumulative_mass_loss_mg"][:5] == cb["cumulative_mass_loss_mg"] and \
    [i["peak_force_n"] for i in ca["impacts"][:5]] == [i["peak_force_n"] for i in cb["impacts"]]
sys.exit(0 if same else "differ")
PY
[ "$fail" -eq 0 ] && echo "checkpoint resume: all checks passed"
exit "$fail"
