#!/usr/bin/env bash
# The `erosion` command's contract: every spec under cases/ validates; each bad
# spec exits 2 naming its field and its rule; bad arguments exit 2 with the
# usage; a run prints the 6 x 4 table and the fits; a bad spec given to `run`
# leaves no output behind.
set -uo pipefail
bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; root="$2"  # absolute: some checks run elsewhere
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

mapfile -t specs < <(find "$root/cases" -name '*.json' -not -path '*/materials/*' | sort)
"$bin" validate "${specs[@]}" >"$tmp/v.out" 2>&1 && ok || { bad "validate cases/"; cat "$tmp/v.out"; }

# Each bad spec: exit 2, the JSON pointer, and the words of the rule it breaks.
expected="$root/tests/specs/bad/expected.json"
while IFS=$'\t' read -r name pointer says; do
  "$bin" validate "$root/tests/specs/bad/$name.json" >/dev/null 2>"$tmp/err"
  rc=$?
  if [ "$rc" -ne 2 ]; then bad "$name: exit $rc, expected 2"; continue; fi
  grep -qF "invalid at $pointer: " "$tmp/err" && ok || bad "$name: message lacks pointer $pointer: $(cat "$tmp/err")"
  grep -qF -- "$says" "$tmp/err" && ok || bad "$name: message lacks \"$says\": $(cat "$tmp/err")"
done < <(/usr/bin/python3 -c 'import json,sys; [print(k, v["pointer"], v["says"], sep="\t") for k, v in json.load(open(sys.argv[1])).items()]' "$expected")

# A spec copied out of the repository still validates (the schema is in the
# binary) when its material is given as a path; by name it says where it looked.
mkdir -p "$tmp/away"
/usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); s["target"]["material"]=sys.argv[2]; json.dump(s, open(sys.argv[3], "w"))' \
  "$root/tests/specs/good-small.json" "ti6al4v.json" "$tmp/away/by-path.json"
cp "$root/cases/materials/ti6al4v.json" "$tmp/away/"  # next to the spec: found relative to it, not to the cwd
cp "$root/tests/specs/good-small.json" "$tmp/away/by-name.json"
(cd "$tmp" && "$bin" validate away/by-path.json >/dev/null 2>&1) && ok || bad "a spec outside the repository with a material path must validate"
(cd "$tmp" && "$bin" validate away/by-name.json >/dev/null 2>"$tmp/err"); rc=$?
[ "$rc" -eq 2 ] && grep -qF 'cases/materials/ti6al4v.json in ' "$tmp/err" && grep -qF 'away, ' "$tmp/err" \
  && ok || bad "material not found outside the repository: exit $rc, $(cat "$tmp/err")"

# --resolved: the spec as the run sees it, material inlined (the Python tools read it).
"$bin" validate --resolved "$root/tests/specs/good-small.json" | /usr/bin/python3 -c \
  'import json,sys; s=json.loads(sys.stdin.readline()); assert s["target"]["material"]["name"] == "ti6al4v"' \
  && ok || bad "validate --resolved does not print the spec with its material inlined"

# No subcommand, or an unknown one: the usage, exit 2; --help lists the exit codes.
"$bin" >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && grep -q 'Subcommands:' "$tmp/err" && ok || bad "no arguments: exit $rc (expected 2 and the usage)"
"$bin" frobnicate >/dev/null 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] && grep -q 'Subcommands:' "$tmp/err" && ok || bad "unknown subcommand: exit $rc (expected 2 and the usage)"
"$bin" run "$root/tests/specs/good-small.json" >/dev/null 2>&1; rc=$?
[ "$rc" -eq 2 ] && ok || bad "run without -o: exit $rc, expected 2"
"$bin" --help | grep -q '130 interrupted' && ok || bad "--help does not list the exit codes"

"$bin" run "$root/tests/specs/bad/angle-zero.json" -o "$tmp/never" >/dev/null 2>&1
[ $? -eq 2 ] && [ ! -e "$tmp/never" ] && ok || bad "run on a bad spec must exit 2 and write nothing"

n=$("$bin" expand "$root/cases/paper-ti64.json" | wc -l)
[ "$n" -eq 24 ] && ok || bad "expand gave $n cases, expected 24"
"$bin" expand "$root/cases/paper-ti64.json" | grep -q '^a30_v075-' && ok || bad "no a30_v075 case id"
n=$("$bin" plan "$root/cases/paper-ti64.json" | grep -c ' zone [0-9]* x [0-9]* x [0-9]* um (ODE crater + margin')
[ "$n" -eq 24 ] && ok || bad "plan gave $n planned scenes, expected 24"
"$bin" plan "$root/cases/paper-ti64-ode.json" | grep -q 'no scene to plan' && ok || bad "plan on the ode tier"

"$bin" run "$root/cases/paper-ti64-ode.json" -o "$tmp/study" --no-plots -j 2 >"$tmp/run.out" 2>"$tmp/run.err"
rc=$?
[ "$rc" -eq 0 ] && ok || { bad "study run exit $rc"; cat "$tmp/run.err"; }
rows=$(awk '/tier ode/{f=1} f && /^\| [0-9]+ \|/{n++} /^$/{if(n) f=0} END{print n+0}' "$tmp/run.out")
[ "$rows" -ge 6 ] && ok || bad "table has $rows angle rows"
csv=$("$bin" table "$tmp/study" --format csv | wc -l)
[ "$csv" -eq 7 ] && ok || bad "csv table has $csv lines, expected 7 (header + 6 angles)"
"$bin" fit "$tmp/study" | grep -q "all (common N)" && ok || bad "fit lacks the pooled fit"
"$bin" table "$tmp/study" --format json | /usr/bin/python3 -c 'import json,sys; t=json.load(sys.stdin)["erosion_rate_table"]; assert len(t["values_mg_per_g"])==6 and all(len(r)==4 for r in t["values_mg_per_g"])' \
  && ok || bad "json table is not 6 x 4"
"$bin" table "$tmp/missing" >/dev/null 2>&1; [ $? -ne 0 ] && ok || bad "table on a missing DIR must fail"

# export: the ODE study in each CFD form; a bad model or a steady export of a five-impact study exit 2 naming the option
for m in fluent oka finnie generic; do
  "$bin" export "$tmp/study" --model $m --format json --no-plot >"$tmp/export.json" 2>"$tmp/export.err" \
    && /usr/bin/python3 -c 'import json,sys; e=json.load(open(sys.argv[1])); assert e["model"]==sys.argv[2] and e["applies_to"]["target"]=="ti6al4v" and e["points"]' "$tmp/export.json" $m \
    && [ -s "$tmp/study/exports/$m-five-impact.json" ] && ok || { bad "export $m"; cat "$tmp/export.err"; }
done
"$bin" export "$tmp/study" --model dnv >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--model" "$tmp/err" && ok || bad "export --model dnv: exit $rc, $(cat "$tmp/err")"
"$bin" export "$tmp/study" --model fluent --rates steady >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--rates" "$tmp/err" && ok || bad "export --rates steady of a five-impact study: exit $rc"

# material-path: a hand-checkable stress history (last line: eps_p > 0 on the JC surface)
"$bin" material-path ti6al4v --path uniaxial-stress --rate 1e3 --strain 0.1 --no-failure >"$tmp/mp.out" 2>&1 \
  && awk 'END{exit !($8 > 0.09)}' "$tmp/mp.out" && ok || { bad "material-path"; cat "$tmp/mp.out"; }
"$bin" material-path unobtainium >/dev/null 2>&1; [ $? -eq 2 ] && ok || bad "material-path on an unknown material must exit 2"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
