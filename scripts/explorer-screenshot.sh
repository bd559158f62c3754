#!/usr/bin/env bash
# The explorer screenshot of docs/explorer.md, made by driving the desktop
# explorer under its own Xvfb with real input (xdotool), as a user would:
# cgm2-teaching with element 1, gp 1 selected (the weak element, where the
# band starts) and element 4, gp 1 compared beside it (a right click at
# step 0, outside the band), played to 6 % (Space, 240 steps); then back to step 64 (Home, then
# the right arrow 64 times: eps11 = 1.6 %, after the peak), the Continue-from-this-step section
# opened, tol force set to 0.02 and the run continued from there (key B, Space) to 6 % again,
# the first run dashed. FEMXDEM_SHOT_BRANCH picks the step branched from.
#   bash scripts/explorer-screenshot.sh [OUT.png]      (default docs/img/explorer.png)
# Takes as long as the two runs (about 5 min on 2 idle cores).
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1600x900x24" bash "$0" --inner "$@"
shift
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-docs/img/explorer.png}")
exe=build/gui/explorer/femxdem-explorer
[ -x "$exe" ] || { echo "explorer-screenshot: $exe missing: run bash scripts/setup.sh first" >&2; exit 2; }
pid=
. tests/render/lib/gui_harness.sh
work=$(mktemp -d)
log=$work/events.log
"$exe" --scene ${FEMXDEM_SHOT_SCENE:-cgm2-teaching} --size 1600x900 --select 1:1 --event-log "$log" \
  --screenshot "$out" &
pid=$!
trap 'kill $pid 2>/dev/null || true; rm -rf "$work"' EXIT
at() { awk -v w="$1" 'index($0, w " at ") == 1 {n = split($0, f, " "); x = f[n - 1]; y = f[n]} END {print x, y}' "$log"; }
click() { echo "click $1 $2 ${3:-1}"; xdotool mousemove --window "$wid" "$1" "$2"; sleep 0.3; xdotool click "${3:-1}"; sleep 0.5; }
wait_for "$log" '^gp 12 at ' 600
wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
focus_explorer
read -r x y < <(at "gp 12")
for _ in 1 2 3; do  # right click: compared beside the selected point (again if missed)
  click "$x" "$y" 3
  grep -q '^compare point 12$' "$log" && break
  sleep 1
done
grep -q '^compare point 12$' "$log" || echo "explorer-screenshot: the right click was missed; no comparison" >&2
key space
wait_for "$log" "^snapshot step ${FEMXDEM_SHOT_LAST:-240} " 6000
branch=${FEMXDEM_SHOT_BRANCH:-64}
key Home
wait_for "$log" '^timeline step 0 ' 50
for _ in $(seq "$branch"); do key Right; done  # one step a press
wait_for "$log" "^timeline step $branch " 50
sleep 1  # the panel settled at the past step: the header where it was logged last
read -r x y < <(at "branch header")
click "$x" "$y"
wait_for "$log" '^branch tol force at ' 50
read -r x y < <(at "branch tol force")
click "$x" "$y"
xdotool key ctrl+a
xdotool type --delay 50 "0.02"
key Return
key b
wait_for "$log" "^branch from step $branch macro.newton.tol_force=0.02\$" 50
wait_for "$log" '^overlays 1$' 300
key space
end="^snapshot step [0-9]* eps11 ${FEMXDEM_SHOT_END:-6.0000}\$"  # fem.step counts cut sub-steps
for _ in $(seq 6000); do  # the branch to 6 % again
  [ "$(grep -c "$end" "$log" || true)" -ge 2 ] && break
  sleep 0.1
done
sleep 2
kill -TERM $pid
wait $pid || true
trap - EXIT
grep -q "^screenshot $out ok" "$log" || { echo "explorer-screenshot: no screenshot"; cat "$log"; exit 1; }
grep -E "^(branch|overlays|compare|timeline step $branch )" "$log"
rm -rf "$work"
echo "explorer-screenshot: $out"
