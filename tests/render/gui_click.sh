#!/usr/bin/env bash
# Desktop end-to-end test on the real coupled run: start femxdem-explorer on
# femxdem-tiny under its own Xvfb, click Gauss point 9 (element 3, gp 2) with
# xdotool (real X input events), and check from the program's event log that
# the point was picked and the VE panel shows that point's VE of 60 discs.
#   gui_click.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
exe=$1
work=$2
mkdir -p "$work"
log="$work/events.log"
shot="$work/after_click.png"
rm -f "$log" "$shot"
point=9  # element 3, gp 2 (4·(3−1) + (2−1))

"$exe" --scene femxdem-tiny --size 900x600 --event-log "$log" --quit-after 280 --screenshot "$shot" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

wait_for "$log" '^ready scene=femxdem-tiny gauss=32$' 100
wait_for "$log" "^gp $point at " 50
read -r x y < <(awk -v p=$point '$1 == "gp" && $2 == p {print $4, $5; exit}' "$log")
wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
echo "clicking point $point at window pixel ($x, $y) of window $wid"
point_at "$x" "$y"
xdotool click 1
wait_for "$log" "^select element 3 gp 2 point $point\$" 50
wait_for "$log" "^ve panel point $point element 3 gp 2 discs 60 contacts [0-9]*\$" 50
kill -TERM $pid
wait $pid
trap - EXIT
grep -q "^screenshot $shot ok" "$log" || { echo "no screenshot"; cat "$log"; exit 1; }
echo "selection confirmed:"
grep -E '^(select|ve panel)' "$log"
