#!/usr/bin/env bash
# Issue 35 item 4, instruments: the history of the field the mesh shows at
# the selected and compared points, and Export CSV of the plots shown.
# femxdem-tiny run headless and opened with element 3, gp 2 selected; a real
# right click on element 6, gp 1 compares it, a real click on the field
# "void ratio" puts that field's history at both points among the plots
# (event log "plots ... history void ratio"), and a real click on Export CSV
# writes explorer-step00003-plots.csv in the working folder. The script then
# reads gauss.csv, which the run wrote itself: the CSV's "void ratio" series
# of each point must hold that point's void_ratio at every output step, and
# its x the step's eps11 in % (macro.csv). A second click writes -plots-2.csv
# (a file is never replaced).
#   gui_history_csv.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
tiny_gui_work "$1" "$2" "$3"
mkdir -p "$work/out"
cd "$work/out"

open_tiny_run 3:2
wait_for "$log" '^gp 20 at ' 100
wait_for "$log" '^field [0-9]* at .* void ratio$' 100
wait_for "$log" '^export csv button at ' 100
focus_explorer
read -r gx gy < <(awk '$1 == "gp" && $2 == 20 {print $4, $5; exit}' "$log")
point_at "$gx" "$gy"
xdotool click 3
wait_for "$log" '^compare point 20$' 100
read -r x y < <(awk '$1 == "field" && / void ratio$/ {print $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 1
wait_for "$log" '^plots [0-9]* point 9 compared 20 polar [a-z]* history void ratio$' 300
grep '^plots .* history ' "$log" | tail -1
csv() {  # a click on Export CSV; the file the log names
  local n
  n=$(grep -c '^export csv explorer-' "$log" || true)
  read -r bx by < <(grep '^export csv button at ' "$log" | tail -1 | awk '{print $5, $6}')
  point_at "$bx" "$by"
  xdotool click 1
  wait_count "$log" '^export csv explorer-' $((n + 1)) 100 >/dev/null
  grep '^export csv explorer-' "$log" | tail -1 | awk '{print $3, $4}'
}
a=$(csv)
b=$(csv)
kill -TERM $pid
echo "exports: $a / $b"
[ "$a" = "explorer-step00003-plots.csv ok" ] || { echo "first export: '$a'"; exit 1; }
[ "$b" = "explorer-step00003-plots-2.csv ok" ] || { echo "second export: '$b'"; exit 1; }
cmp -s explorer-step00003-plots.csv explorer-step00003-plots-2.csv ||
  { echo "the same view exported twice gave two different files"; exit 1; }
python3 - "$work/run" explorer-step00003-plots.csv <<'PY'
import csv, math, sys
run, exported = sys.argv[1], sys.argv[2]
eps = {int(r["step"]): 100 * float(r["eps11"]) for r in csv.DictReader(open(f"{run}/macro.csv"))}
gauss = {}
for r in csv.DictReader(open(f"{run}/gauss.csv")):
    gauss.setdefault((int(r["element"]), int(r["gp"])), []).append((int(r["step"]), float(r["void_ratio"])))
rows = list(csv.DictReader(open(exported)))
assert rows, "the CSV has no rows"
plots = sorted({r["plot"] for r in rows})
print("plots in the CSV:", ", ".join(plots))
for label, key in (("element 3, gp 2", (3, 2)), ("element 6, gp 1", (6, 1))):
    got = [r for r in rows if r["plot"] == "void ratio" and r["series"] == label]
    want = sorted(gauss[key])
    assert len(got) == len(want), f"{label}: {len(got)} values in the CSV, gauss.csv has {len(want)} steps"
    for r, (step, v) in zip(got, want):
        y, x = float(r["y"]), float(r["x"])
        assert math.isclose(y, v, rel_tol=1e-9), f"{label} step {step}: CSV {y}, gauss.csv {v}"
        assert math.isclose(x, eps[step], rel_tol=1e-9, abs_tol=1e-12), f"{label} step {step}: x {x}, eps11 {eps[step]} %"
    print(f"{label}: {len(got)} void ratios = gauss.csv's, x = macro.csv's eps11 [%]")
PY
echo "the history of the mesh's field at both points, exported as CSV, is the run's gauss.csv"
