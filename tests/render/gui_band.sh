#!/usr/bin/env bash
# Issue 35, defect 4: the band text is the shown step's, angle and width
# visible. docs/runs/cgm2 opened (its band: 137 deg at step 120), the band
# outline switched on with a real click: at the last step the text gives the
# angle and width; Home shows step 0, and the text follows it (no band
# there); Left from End shows step 119's band. It used to stay the live
# step's, clipped at the panel's edge ("main segment: 5 elements of 1 pa...").
#   gui_band.sh EXPLORER SOURCE_DIR WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$3"
open_committed_cgm2 "$2"
wait_for "$log" '^snapshot step 120 ' 300
wait_for "$log" '^band checkbox at ' 100
read -r x y < <(grep '^band checkbox at ' "$log" | tail -1 | awk '{print $4, $5}')
point_at "$x" "$y"
xdotool click 1
wait_for "$log" '^band at step 120: angle [0-9.]* deg, width [0-9.e-]* m ' 100
focus_explorer
key Home
wait_for "$log" '^timeline step 0 ' 100
wait_for "$log" '^band at step 0: ' 100
key End
wait_count "$log" '^band at step 120: angle ' 2 100
key Left
wait_for "$log" '^timeline step 119 ' 100
wait_for "$log" '^band at step 119: angle [0-9.]* deg, width [0-9.e-]* m ' 100
grep '^band at step' "$log"
# Every band line fits the panel (wrapped, never clipped).
awk '/^band at step/ { match($0, /text [0-9]+ x [0-9]+ px, panel [0-9]+ px/);
       split(substr($0, RSTART, RLENGTH), f, " ");
       if (f[2] + 0 > f[7] + 0) { print "wider than the panel: " $0; bad = 1 } }
     END { exit bad }' "$log"
angle=$(grep '^band at step 120: angle' "$log" | head -1 | awk '{print $6}')
awk -v a="$angle" 'BEGIN { exit !(a > 120 && a < 150) }' || { echo "step 120: angle $angle, cgm2's is 137"; exit 1; }
kill -TERM $pid
echo "the band text follows the step shown, angle and width visible"
