#!/usr/bin/env bash
# An interrupted sweep loses only the cases in flight: kill -9 part-way, rerun,
# and the summary equals that of an uninterrupted run (wall times aside).
# Ctrl-C (SIGINT) exits 130 and keeps the finished cases.
set -uo pipefail
bin="$1"; root="$2"
spec="$root/cases/paper-ti64-ode.json"  # the fast ODE sweep: 24 cases in a second
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
count() { find "$1/cases" -name '*.h5' -not -name '.*' 2>/dev/null | wc -l; }
wait_for_cases() {  # dir, n: wait until at least n case files exist (at most 30 s)
  for _ in $(seq 300); do [ "$(count "$1")" -ge "$2" ] && return 0; sleep 0.1; done; return 1
}

"$bin" run "$spec" -o "$tmp/clean" --no-plots -q -j 2 2>/dev/null || bad "clean run failed"

# kill -9 mid-sweep (each case slowed to 150 ms by the test hook)
EROSION_TEST_CASE_DELAY_MS=150 "$bin" run "$spec" -o "$tmp/killed" --no-plots -q -j 1 2>/dev/null &
pid=$!
wait_for_cases "$tmp/killed" 4 || bad "no cases appeared"
kill -9 "$pid"; wait "$pid" 2>/dev/null
done_before=$(count "$tmp/killed")
[ "$done_before" -lt 24 ] && ok || bad "sweep finished before the kill; test proves nothing"
[ ! -e "$tmp/killed/summary.json" ] && ok || bad "a killed sweep must not leave a summary"
"$bin" run "$spec" -o "$tmp/killed" --no-plots -q -j 2 2>"$tmp/resume.err" || bad "resume failed"
grep -q "resuming: $done_before of 24" "$tmp/resume.err" && ok || bad "resume did not reuse the $done_before finished cases: $(cat "$tmp/resume.err")"

/usr/bin/python3 - "$tmp/clean/summary.json" "$tmp/killed/summary.json" <<'PY' && ok || bad "resumed summary differs"
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k != "wall_time_s"}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
a, b = (strip(json.load(open(p))) for p in sys.argv[1:3])
if a != b:
    sys.exit("summaries differ")
PY

# SIGINT: exit 130, finished cases kept, a rerun completes the sweep
EROSION_TEST_CASE_DELAY_MS=150 "$bin" run "$spec" -o "$tmp/int" --no-plots -q -j 1 2>/dev/null &
pid=$!
wait_for_cases "$tmp/int" 3 || bad "no cases appeared"
kill -INT "$pid"; wait "$pid"; rc=$?
[ "$rc" -eq 130 ] && ok || bad "SIGINT exit code $rc, expected 130"
[ "$(count "$tmp/int")" -ge 3 ] && ok || bad "finished cases lost on SIGINT"
"$bin" run "$spec" -o "$tmp/int" --no-plots -q -j 2 2>/dev/null && ok || bad "rerun after SIGINT failed"

echo "resume: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
