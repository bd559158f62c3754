#!/usr/bin/env bash
# --preset: a valid preset is applied before --set and recorded in scene.json;
# an unknown one is exit code 2 with the list of valid names and no output.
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

summary
