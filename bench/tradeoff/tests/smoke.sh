#!/usr/bin/env bash
# femxdem-tradeoff --smoke writes the study's CSV, markdown and Pareto plot;
# --resume keeps finished points and reruns a removed one the same; a corrupt
# point file is bad input (exit 2, named). Run as SCRIPT FEMXDEM-TRADEOFF SOURCE_DIR.
set -u
tradeoff=${1:?usage: smoke.sh FEMXDEM-TRADEOFF SOURCE_DIR}
. "${2:?usage: smoke.sh FEMXDEM-TRADEOFF SOURCE_DIR}/tests/cli/lib/harness.sh" "$tradeoff" "$2"
passed_since() { [ "$failed" -eq "$1" ] && ok "$2"; }

"$tradeoff" --bogus >/dev/null 2>&1
[ $? -eq 2 ] && ok "an unknown option: exit 2" || fail "an unknown option: expected exit code 2"

# The study, on its smoke subset (a few seconds).
n=$failed
"$tradeoff" --smoke --out "$work/t" >"$work/t.stdout" 2>"$work/t.stderr" \
  || { fail "femxdem-tradeoff --smoke: exit code $?"; cat "$work/t.stderr"; }
[ "$(wc -l <"$work/t/tradeoff.csv")" -eq 5 ] || fail "tradeoff.csv: expected a header and 4 rows"
head -1 "$work/t/tradeoff.csv" | grep -q "wall_s.*peak_q.*error" || fail "tradeoff.csv: header"
grep -q "^| reference |" "$work/t/tradeoff.md" || fail "tradeoff.md: no reference table"
grep -q "elastic" "$work/t/tradeoff.md" || fail "tradeoff.md: the elastic-operator point is missing"
if grep -q "built without the renderer" "$work/t.stderr"; then
  echo "skip tradeoff.png: no renderer in this build"
else
  head -c 8 "$work/t/tradeoff.png" | od -An -c | grep -q "P   N   G" || fail "tradeoff.png is not a PNG"
fi
passed_since $n "femxdem-tradeoff --smoke: tradeoff.csv, .md (and .png)"

# --resume: the points kept in t/points/ are not run again; a point whose
# file was removed is, and its metrics (not its wall time) come back the same.
n=$failed
[ "$(ls "$work/t/points" | wc -l)" -eq 4 ] || fail "tradeoff: expected 4 point files in points/"
metrics() { cut -d, -f1-7,11- "$1"; }  # the CSV without wall_s, prep_s, time_ratio
cp "$work/t/tradeoff.csv" "$work/t-first.csv"
"$tradeoff" --smoke --out "$work/t" --resume >/dev/null 2>"$work/t2.stderr" \
  || fail "femxdem-tradeoff --resume: exit code $?"
grep -q "4 done by an earlier invocation" "$work/t2.stderr" || fail "--resume: $(cat "$work/t2.stderr")"
grep -q "\[1/" "$work/t2.stderr" && fail "--resume ran a point although all 4 were kept"
cmp -s "$work/t/tradeoff.csv" "$work/t-first.csv" || fail "--resume of a finished study changed tradeoff.csv"
grep -q "4 of the 4 points were measured by an earlier invocation" "$work/t/tradeoff.md" \
  || fail "tradeoff.md does not say the points were reused"
rm "$work/t/points/"macro-elastic-*.json
"$tradeoff" --smoke --out "$work/t" --resume >/dev/null 2>"$work/t3.stderr" \
  || fail "femxdem-tradeoff --resume after a removed point: exit code $?"
grep -q "3 done by an earlier invocation" "$work/t3.stderr" && grep -q "\[1/1\] macro macro.tangent.operator = elastic" "$work/t3.stderr" \
  || fail "--resume did not rerun exactly the removed point: $(cat "$work/t3.stderr")"
[ "$(metrics "$work/t/tradeoff.csv")" = "$(metrics "$work/t-first.csv")" ] \
  || fail "the rerun point's metrics differ from the first run's"
passed_since $n "femxdem-tradeoff --resume: kept points not rerun, a removed one rerun the same"
f=$(ls "$work/t/points/"ve-ref_s1-*.json)
echo '{"format": 1, "fingerprint": ' >"$f"
"$tradeoff" --smoke --out "$work/t" --resume >/dev/null 2>"$work/t4.stderr"
code=$?
[ "$code" -eq 2 ] && grep -q "ve-ref_s1-.*json: not JSON" "$work/t4.stderr" && ok "a corrupt point file: exit 2, named" \
  || fail "a corrupt point file: exit $code, $(cat "$work/t4.stderr")"

summary
