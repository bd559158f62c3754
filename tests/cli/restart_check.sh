#!/usr/bin/env bash
# macro.newton.restart_check measures the path error of every committed step
# (restart_force_ratio: the converged increment re-run in one ramp from the
# committed VEs) without changing what is committed: on femxdem-tiny (DEM
# VEs whose trials continue from the last iterate) every other macro.csv
# column but the measured wall time, and gauss.csv, are byte-identical to the
# run without it; the ratio is finite on every step with it and empty
# without, and its cost is in its own columns.
set -eu
. "$(dirname "$0")/lib/harness.sh"
"$bin" run femxdem-tiny --out "$work/off" >/dev/null 2>&1 || die "run without restart_check"
"$bin" run femxdem-tiny --out "$work/on" --set macro.newton.restart_check=true >/dev/null 2>&1 ||
  die "run with restart_check"

# The columns of macro.csv by name, without wall_s (measured) and the three
# restart columns.
strip() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = $i != "wall_s" && $i !~ /^restart_/ }
           { out = ""; for (i = 1; i <= NF; i++) if (keep[i]) out = out (out == "" ? "" : ",") $i;
             print out }' "$1"
}
if cmp -s <(strip "$work/off/macro.csv") <(strip "$work/on/macro.csv"); then
  ok "macro.csv: every column but wall_s and restart_* byte-identical with the check on"
else fail "restart_check changed a committed macro.csv column"; fi
if cmp -s "$work/off/gauss.csv" "$work/on/gauss.csv"; then ok "gauss.csv byte-identical"
else fail "restart_check changed gauss.csv"; fi

column() {  # values of column $2 of $1 after step 0
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
                        $1 != 0 { print $c }' "$1"
}
rows=$(column "$work/on/macro.csv" restart_force_ratio | wc -l)
[ "$rows" -ge 3 ] || fail "expected at least 3 steps, got $rows"
bad=$(column "$work/on/macro.csv" restart_force_ratio |
  awk '!($1 ~ /^[0-9.e+-]+$/ && $1 + 0 >= 0) { n++ } END { print n + 0 }')
if [ "$bad" -eq 0 ]; then ok "restart_force_ratio finite on every step ($rows)"
else fail "$bad step(s) without a finite restart_force_ratio"; fi
empty=$(column "$work/off/macro.csv" restart_force_ratio | awk '$1 != "" { n++ } END { print n + 0 }')
if [ "$empty" -eq 0 ]; then ok "restart_force_ratio empty with the check off"
else fail "restart_force_ratio written with the check off"; fi
calls=$(column "$work/on/macro.csv" restart_ve_calls | awk '$1 != 32 { n++ } END { print n + 0 }')
if [ "$calls" -eq 0 ]; then ok "restart_ve_calls: one per Gauss point (32) per step"
else fail "restart_ve_calls is not 32 on $calls step(s)"; fi

# The report tabulates it.
"$bin" report "$work/on" --out "$work/rep" >/dev/null 2>&1 || die "report"
if grep -q "Path error (\`restart_force_ratio\`" "$work/rep/report.md"; then
  ok "report.md: the path-error section"
else fail "report.md has no path-error section"; fi
summary
