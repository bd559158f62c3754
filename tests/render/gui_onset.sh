#!/usr/bin/env bash
# The localisation indicator in the explorer: femxdem-tiny run to 1.2 % with
# macro.output.bifurcation (femxdem run), opened. The field list has
# acoustic_det and critical_angle_deg; the timeline's band onset is the
# first step at which gauss.csv has acoustic_det <= 0 at a point (read here
# from the file, not from the explorer); a real click on its button shows
# that step.
#   gui_onset.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
femxdem=$2
gui_work "$1" "$3"
rm -rf "$work/run"
"$femxdem" run femxdem-tiny --out "$work/run" --set macro.output.bifurcation=true \
  --set macro.axial_strain_target=0.012 --set macro.load_step=0.001 >"$work/run.log" 2>&1 ||
  { cat "$work/run.log"; exit 1; }
col=$(head -1 "$work/run/gauss.csv" | tr ',' '\n' | grep -n '^acoustic_det$' | cut -d: -f1)
[ -n "$col" ] || { echo "FAIL: no acoustic_det column"; exit 1; }
onset=$(awk -F, -v c="$col" 'NR > 1 && $c <= 0 {print $1; exit}' "$work/run/gauss.csv")
[ -n "$onset" ] || { echo "FAIL: the run has no step with acoustic_det <= 0"; exit 1; }

"$exe" --open "$work/run" --size 1024x768 --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^field [0-9]* at [0-9]* [0-9]* acoustic det / initial' 600
wait_for "$log" '^field [0-9]* at [0-9]* [0-9]* predicted band angle \[deg\]$' 100
echo "ok   the fields acoustic det and predicted band angle are listed"
wait_for "$log" '^timeline band onset at step ' 300
got=$(awk '$1 == "timeline" && $2 == "band" {print $6; exit}' "$log")
[ "$got" = "$onset" ] || { echo "FAIL: band onset at step $got, gauss.csv says $onset"; exit 1; }
echo "ok   band onset at step $onset, the first with acoustic_det <= 0 in gauss.csv"
wait_for "$log" '^band onset button at ' 100
read -r x y < <(awk '$1 == "band" && $2 == "onset" && $3 == "button" {print $5, $6}' "$log" | tail -1)
focus_explorer
point_at "$x" "$y"
xdotool click 1
wait_for "$log" "^timeline step $onset eps11 " 300
echo "ok   a click on the band onset button shows step $onset"
kill -TERM $pid
wait $pid || true
trap - EXIT
echo "3 passed, 0 failed"
