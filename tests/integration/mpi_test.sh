#!/usr/bin/env bash
# Cases scheduled across MPI ranks (issue 25): `mpirun -n 3` gives the
# one-process summary (wall times aside) on the ODE sweep and on a two-case
# coupled sweep, every case is run and stored by one rank only; kill -9 of a
# worker rank, then the same command again, gives the same summary; ranks
# that run different specs refuse to start, naming the rank. Without MPI in
# the build or mpirun on the machine the test is skipped (CTest code 77).
#   mpi_test.sh EROSION_BIN SOURCE_DIR
set -uo pipefail
bin="$1"; src="$2"
command -v mpirun >/dev/null || { echo "mpirun not found: skipped"; exit 77; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
# CI machines run as root; one core per rank; the ranks may outnumber the cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 EROSION_CORES=1 OMP_WAIT_POLICY=PASSIVE
mpi() { mpirun --oversubscribe -n "$@"; }
mkdir -p "$tmp/materials" && cp "$src/cases/materials/ti6al4v.json" "$tmp/materials/"  # for specs written here
ode="$src/cases/paper-ti64-ode.json"
coupled="$src/tests/specs/mpi-two-coupled.json"
count() { find "$1/cases" -name '*.h5' -not -name '.*' 2>/dev/null | wc -l; }
same_summary() { /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/same_summary.py" "$1" "$2"; }  # but for wall times

# Is this build an MPI build? A run under mpirun without MPI says so and exits 2.
mpi 2 "$bin" run "$ode" -o "$tmp/probe" --no-plots -q >/dev/null 2>"$tmp/probe.err"
if grep -q "this build has no MPI" "$tmp/probe.err"; then echo "built without MPI: skipped"; exit 77; fi

for spec in "$ode" "$coupled"; do
  name=$(basename "$spec" .json)
  "$bin" run "$spec" -o "$tmp/$name-one" --no-plots -q -j 2 2>/dev/null || bad "$name: one-process run failed"
  mpi 3 "$bin" run "$spec" -o "$tmp/$name-mpi" --no-plots -q >/dev/null 2>"$tmp/$name-mpi.err" \
    || { bad "$name: mpirun -n 3 failed"; cat "$tmp/$name-mpi.err"; }
  same_summary "$tmp/$name-one" "$tmp/$name-mpi" && ok || bad "$name: mpirun -n 3 summary differs from one process"
  # Each case reported once, so run once: the progress lines name every id once.
  n=$(/usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['cases']))" "$tmp/$name-one/summary.json")
  ids=$(grep -oE '\] a[0-9p]+_v[0-9p]+[^ ]*' "$tmp/$name-mpi.err" | sort)
  [ "$(echo "$ids" | wc -l)" -eq "$n" ] && [ "$(echo "$ids" | uniq -d | wc -l)" -eq 0 ] && ok \
    || bad "$name: not every case run exactly once: $ids"
done

# kill -9 of worker rank 1 mid-sweep (each case slowed to 200 ms), then the same command again.
EROSION_TEST_CASE_DELAY_MS=200 mpi 3 "$bin" run "$ode" -o "$tmp/killed" --no-plots -q >/dev/null 2>"$tmp/killed.err" &
mp=$!
for _ in $(seq 300); do [ "$(count "$tmp/killed")" -ge 4 ] && break; sleep 0.1; done
victim=""
for p in $(pgrep -f -- "-o $tmp/killed"); do
  tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && victim=$p
done
[ -n "$victim" ] && kill -9 "$victim" || bad "no rank 1 to kill"
wait "$mp"; rc=$?
before=$(count "$tmp/killed")
[ "$rc" -ne 0 ] && [ "$before" -lt 24 ] && ok || bad "the killed job exited $rc with $before of 24 cases: proves nothing"
[ ! -e "$tmp/killed/summary.json" ] && ok || bad "a killed sweep must not leave a summary"
mpi 3 "$bin" run "$ode" -o "$tmp/killed" --no-plots -q >/dev/null 2>"$tmp/rerun.err" || bad "rerun after kill -9 failed"
grep -q "resuming: $before of 24" "$tmp/rerun.err" && ok || bad "the rerun did not reuse the $before stored cases: $(head -3 "$tmp/rerun.err")"
same_summary "$tmp/paper-ti64-ode-one" "$tmp/killed" && ok || bad "summary after kill -9 and rerun differs"
ls -a "$tmp/killed/cases" | grep -q '\.tmp$' && bad "temporaries left after the rerun" || ok

# A job's wall-time limit (the batch scheduler's SIGTERM to every rank) in a
# long patch case: the next job goes on from its last finished impact.
/usr/bin/python3 - "$src/cases/verify/patch-steady-sph.json" > "$tmp/patch.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "mpi-patch"
s["impacts"].pop("replicates")
s["impacts"]["count"] = 5
s["model"]["params"]["spacing_m"] = 5e-05  # 3.5 k particles: a few seconds per impact
s.pop("rate")
print(json.dumps(s, indent=2))
PY
"$bin" run "$tmp/patch.json" -o "$tmp/patch-one" --no-plots -q -j 1 2>/dev/null || bad "patch: one-process run failed"
mpi 2 "$bin" run "$tmp/patch.json" -o "$tmp/patch-mpi" --no-plots -q 2>"$tmp/patch1.err" &
mp=$!
for _ in $(seq 600); do grep -q "impact 2/5 left contact" "$tmp/patch1.err" 2>/dev/null && break; sleep 0.1; done
sleep 0.5
kill -TERM "$mp"; wait "$mp"
[ -z "$(ls "$tmp/patch-mpi/cases"/*.h5 2>/dev/null)" ] && ok || bad "patch: the case finished before the limit: proves nothing"
mpi 2 "$bin" run "$tmp/patch.json" -o "$tmp/patch-mpi" --no-plots -q 2>"$tmp/patch2.err" || bad "patch: the next job failed"
grep -q "resumed from the checkpoint after impact [2-4]/5" "$tmp/patch2.err" && ok \
  || bad "patch: the next job did not resume: $(grep -m3 -i checkpoint "$tmp/patch2.err")"
same_summary "$tmp/patch-one" "$tmp/patch-mpi" && ok || bad "patch: the resumed summary differs from one uninterrupted process"

# Ranks on different specs (MPMD launch): every rank refuses, the mismatching rank is named.
sed 's/"name": "paper-ti64-ode"/"name": "paper-ti64-ode-other"/' "$ode" > "$tmp/other.json"
mpirun --oversubscribe -n 1 "$bin" run "$ode" -o "$tmp/mixed" --no-plots -q : \
       -n 1 "$bin" run "$tmp/other.json" -o "$tmp/mixed" --no-plots -q >/dev/null 2>"$tmp/mixed.err"
rc=$?
[ "$rc" -ne 0 ] && grep -q "rank 1 on .* runs build .*every rank must run the same build on the same spec" "$tmp/mixed.err" \
  && ok || bad "ranks on different specs: exit $rc, $(grep -v '^-\|^$' "$tmp/mixed.err" | head -3)"
[ "$(count "$tmp/mixed")" -eq 0 ] && ok || bad "ranks that disagree ran cases"

echo "mpi: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
