#!/usr/bin/env bash
# --preset: a valid preset is applied before --set and recorded in scene.json;
# an unknown one is exit code 2 with the list of valid names and no output;
# `bench tradeoff --smoke` writes the study's CSV, markdown and Pareto plot.
set -u
. "$(dirname "$0")/lib/harness.sh"
# passed_since N NAME: NAME passed if no case failed since the count was N.
passed_since() { [ "$failed" -eq "$1" ] && ok "$2"; }

"$bin" presets >"$work/list" || fail "presets: exit code $?"
for p in teaching standard paper; do grep -q "^$p " "$work/list" && ok "presets lists $p" || fail "presets: $p not listed"; done

# Valid: teaching's relaxation length, with --set winning over the preset.
n=$failed
"$bin" run cgm2-ve-small --preset teaching --set ve.discs=40 --set bonds.clusters=1 \
  --set test.axial_strain=0.0004 --set test.strain_increment=0.0002 --out "$work/ok" \
  >"$work/ok.stdout" 2>"$work/ok.stderr" || { fail "valid preset: exit code $?"; cat "$work/ok.stderr"; }
python3 - "$work/ok/scene.json" <<'PY' || fail "valid preset: scene.json"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["preset"] == "teaching", s.get("preset")
assert s["driver"]["fixed_relax_steps"] == 400, s["driver"]
assert s["driver"]["inertial_number"] == 0.005, s["driver"]
assert s["ve"]["discs"] == 40, s["ve"]          # --set after the preset
assert "macro" not in s                          # a VE scene gets no macro keys
PY
[ -s "$work/ok/ve.csv" ] || fail "valid preset: no ve.csv"
passed_since $n "a valid preset is applied before --set and recorded in scene.json"

# Unknown: exit 2, every valid name in the message, nothing written.
n=$failed
"$bin" run cgm2-ve-small --preset fastest --out "$work/bad" >"$work/bad.stdout" 2>"$work/bad.stderr"
code=$?
[ "$code" -eq 2 ] || fail "unknown preset: exit code $code, expected 2"
for p in fastest teaching standard paper; do
  grep -q "\"$p\"" "$work/bad.stderr" || fail "unknown preset: \"$p\" not in: $(cat "$work/bad.stderr")"
done
[ -e "$work/bad" ] && fail "unknown preset: output folder created"
passed_since $n "an unknown preset: exit 2, the valid names, no output"

"$bin" run cgm2-ve-small --set preset=paper --out "$work/bad2" >/dev/null 2>"$work/bad2.stderr"
code=$?
[ "$code" -eq 2 ] && grep -q -- "--preset" "$work/bad2.stderr" && ok "--set preset= refused, naming --preset" ||
  fail "--set preset=: exit $code, $(cat "$work/bad2.stderr")"

"$bin" bench macro --scene femxdem-tiny --preset fastest >/dev/null 2>"$work/bench.stderr"
[ $? -eq 2 ] && ok "bench macro --preset fastest: exit 2" || fail "bench macro --preset fastest: expected exit code 2"

# The study, on its smoke subset (a few seconds).
n=$failed
"$bin" bench tradeoff --smoke --out "$work/t" >"$work/t.stdout" 2>"$work/t.stderr" \
  || { fail "bench tradeoff --smoke: exit code $?"; cat "$work/t.stderr"; }
[ "$(wc -l <"$work/t/tradeoff.csv")" -eq 5 ] || fail "tradeoff.csv: expected a header and 4 rows"
head -1 "$work/t/tradeoff.csv" | grep -q "wall_s.*peak_q.*error" || fail "tradeoff.csv: header"
grep -q "^| reference |" "$work/t/tradeoff.md" || fail "tradeoff.md: no reference table"
grep -q "elastic" "$work/t/tradeoff.md" || fail "tradeoff.md: the elastic-operator point is missing"
if grep -q "built without the renderer" "$work/t.stderr"; then
  echo "skip tradeoff.png: no renderer in this build"
else
  head -c 8 "$work/t/tradeoff.png" | od -An -c | grep -q "P   N   G" || fail "tradeoff.png is not a PNG"
fi
passed_since $n "bench tradeoff --smoke: tradeoff.csv, .md (and .png)"

# --resume: the points kept in t/points/ are not run again; a point whose
# file was removed is, and its metrics (not its wall time) come back the same.
n=$failed
[ "$(ls "$work/t/points" | wc -l)" -eq 4 ] || fail "tradeoff: expected 4 point files in points/"
metrics() { cut -d, -f1-7,11- "$1"; }  # the CSV without wall_s, prep_s, time_ratio
cp "$work/t/tradeoff.csv" "$work/t-first.csv"
"$bin" bench tradeoff --smoke --out "$work/t" --resume >/dev/null 2>"$work/t2.stderr" \
  || fail "bench tradeoff --resume: exit code $?"
grep -q "4 done by an earlier invocation" "$work/t2.stderr" || fail "--resume: $(cat "$work/t2.stderr")"
grep -q "\[1/" "$work/t2.stderr" && fail "--resume ran a point although all 4 were kept"
cmp -s "$work/t/tradeoff.csv" "$work/t-first.csv" || fail "--resume of a finished study changed tradeoff.csv"
grep -q "4 of the 4 points were measured by an earlier invocation" "$work/t/tradeoff.md" \
  || fail "tradeoff.md does not say the points were reused"
rm "$work/t/points/"macro-elastic-*.json
"$bin" bench tradeoff --smoke --out "$work/t" --resume >/dev/null 2>"$work/t3.stderr" \
  || fail "bench tradeoff --resume after a removed point: exit code $?"
grep -q "3 done by an earlier invocation" "$work/t3.stderr" && grep -q "\[1/1\] macro macro.tangent.operator = elastic" "$work/t3.stderr" \
  || fail "--resume did not rerun exactly the removed point: $(cat "$work/t3.stderr")"
[ "$(metrics "$work/t/tradeoff.csv")" = "$(metrics "$work/t-first.csv")" ] \
  || fail "the rerun point's metrics differ from the first run's"
passed_since $n "bench tradeoff --resume: kept points not rerun, a removed one rerun the same"
f=$(ls "$work/t/points/"ve-ref_s1-*.json)
echo '{"format": 1, "fingerprint": ' >"$f"
"$bin" bench tradeoff --smoke --out "$work/t" --resume >/dev/null 2>"$work/t4.stderr"
code=$?
[ "$code" -eq 2 ] && grep -q "ve-ref_s1-.*json: not JSON" "$work/t4.stderr" && ok "a corrupt point file: exit 2, named" \
  || fail "a corrupt point file: exit $code, $(cat "$work/t4.stderr")"

summary
