#!/usr/bin/env bash
# --preset: a valid preset is applied before --set and recorded in scene.json;
# an unknown one is exit code 2 with the list of valid names and no output;
# `bench tradeoff --smoke` writes the study's CSV, markdown and Pareto plot.
set -u
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
export GALLIUM_DRIVER=llvmpipe

"$bin" presets >"$work/list" || fail "presets: exit code $?"
for p in teaching standard paper; do grep -q "^$p " "$work/list" || fail "presets: $p not listed"; done

# Valid: teaching's relaxation length, with --set winning over the preset.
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

# Unknown: exit 2, every valid name in the message, nothing written.
"$bin" run cgm2-ve-small --preset fastest --out "$work/bad" >"$work/bad.stdout" 2>"$work/bad.stderr"
code=$?
[ "$code" -eq 2 ] || fail "unknown preset: exit code $code, expected 2"
for p in fastest teaching standard paper; do
  grep -q "\"$p\"" "$work/bad.stderr" || fail "unknown preset: \"$p\" not in: $(cat "$work/bad.stderr")"
done
[ -e "$work/bad" ] && fail "unknown preset: output folder created"

"$bin" run cgm2-ve-small --set preset=paper --out "$work/bad2" >/dev/null 2>"$work/bad2.stderr"
code=$?
[ "$code" -eq 2 ] && grep -q -- "--preset" "$work/bad2.stderr" || fail "--set preset=: exit $code, $(cat "$work/bad2.stderr")"

"$bin" bench macro --scene femxdem-tiny --preset fastest >/dev/null 2>"$work/bench.stderr"
[ $? -eq 2 ] || fail "bench macro --preset fastest: expected exit code 2"

# The study, on its smoke subset (a few seconds).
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

[ "$fails" -eq 0 ] && echo "all preset checks passed"
exit "$fails"
