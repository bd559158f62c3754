#!/usr/bin/env bash
# `femxdem report` over several runs: runs whose scenes differ only in their
# seed form one ensemble, another scene its own; observables.json holds
# every run; the ensemble's plateau in report.md is the mean of the members'
# plateaus computed here from macro.csv (the last 20 % of the loading), and
# the ensemble figure is drawn.
set -eu
. "$(dirname "$0")/lib/harness.sh"
for r in "s1 seed=1" "s2 seed=2" "mu seed=1 contact.friction=0.3"; do
  set -- $r
  name=$1
  shift
  sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  "$bin" run femxdem-tiny --out "$work/$name" "${sets[@]}" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log"; die "run $name"; }
done
"$bin" report "$work/s1" "$work/s2" "$work/mu" --out "$work/rep" >"$work/rep.log" 2>&1 ||
  { cat "$work/rep.log"; die "report"; }
md="$work/rep/report.md"
json="$work/rep/observables.json"
[ -s "$json" ] || die "observables.json missing"
python3 - "$json" <<'PY' || die "observables.json groups"
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
assert [r["label"] for r in runs] == ["s1", "s2", "mu"], runs
g = [r["group"] for r in runs]
assert g[0] == g[1] and g[2] != g[0], g
assert [r["seed"] for r in runs] == [1, 2, 1]
for r in runs:
    assert len(r["curve"]["eps11"]) == len(r["curve"]["q_over_sigma3"]) > 1
    assert "peak" in r["observables"] and "band_angle" in r["observables"]
    # The band at the end: 1-based element numbers, as many as band_elements
    # counts, the main segment a part of it.
    b = r["band_at_end"]
    assert b and len(b["elements"]) == r["observables"]["band_elements"] > 0, b
    assert set(b["main_segment"]) <= set(b["elements"]) and min(b["elements"]) >= 1, b
PY
ok "observables.json: three runs, s1 and s2 one ensemble, mu another; each with its band"
plateau() {
  awk -F, 'NR==1 { for (i = 1; i <= NF; ++i) { if ($i == "eps11") e = i; if ($i == "q_over_sigma3") q = i }; next }
           { x[NR] = $e; y[NR] = $q; n = NR }
           END { from = x[2] + 0.8 * (x[n] - x[2]); for (k = 2; k <= n; ++k) if (x[k] >= from - 1e-15) { s += y[k]; c++ }
                 printf "%.10g", s / c }' "$1/macro.csv"
}
p1=$(plateau "$work/s1")
p2=$(plateau "$work/s2")
want=$(awk -v a="$p1" -v b="$p2" 'BEGIN { printf "%.3g", (a + b) / 2 }')
row=$(grep "^| plateau |" "$md") || die "no plateau row in the ensemble table"
echo "$row" | grep -q "| $want ± " || { echo "$row (want $want)"; die "ensemble plateau is not the mean $want"; }
ok "ensemble plateau $want = mean of the members' plateaus from macro.csv"
if grep -q "built without the renderer" "$md"; then
  echo "renderer not built: figure not checked"
else
  png="$work/rep/ensemble_response.png"
  [ "$(stat -c %s "$png" 2>/dev/null || echo 0)" -gt 4000 ] || die "ensemble_response.png missing or empty"
  grep -q "(ensemble_response.png)" "$md" || die "ensemble figure not linked"
  ok "ensemble figure drawn and linked"
fi
summary
