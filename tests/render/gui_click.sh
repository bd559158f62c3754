#!/usr/bin/env bash
# Desktop end-to-end test on the real coupled run: start femxdem-explorer on
# femxdem-tiny under its own Xvfb, click Gauss point 9 (element 3, gp 2) with
# xdotool (real X input events), and check from the program's event log that
# the point was picked and the VE panel shows that point's VE of 60 discs.
#   gui_click.sh EXPLORER WORKDIR
set -euo pipefail
if [ "${1:-}" != "--inner" ]; then
  exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
fi
shift
exe=$1
work=$2
mkdir -p "$work"
log="$work/events.log"
shot="$work/after_click.png"
rm -f "$log" "$shot"
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
point=9  # element 3, gp 2 (4·(3−1) + (2−1))

"$exe" --scene femxdem-tiny --size 900x600 --event-log "$log" --quit-after 18 --screenshot "$shot" &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

wait_for() {  # PATTERN TENTHS
  for _ in $(seq "$2"); do
    grep -q "$1" "$log" 2>/dev/null && return 0
    kill -0 $pid 2>/dev/null || { echo "explorer exited early"; cat "$log" 2>/dev/null; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for '$1'"; cat "$log" 2>/dev/null; return 1
}

wait_for '^ready scene=femxdem-tiny gauss=32$' 100
wait_for "^gp $point at " 50
read -r x y < <(awk -v p=$point '$1 == "gp" && $2 == p {print $4, $5; exit}' "$log")
wid=$(xdotool search --sync --name '^femxdem-explorer$' | head -1)
echo "clicking point $point at window pixel ($x, $y) of window $wid"
xdotool mousemove --window "$wid" "$x" "$y"
sleep 0.3
xdotool click 1
wait_for "^select element 3 gp 2 point $point\$" 50
wait_for "^ve panel point $point element 3 gp 2 discs 60 contacts [0-9]*\$" 50
kill -TERM $pid
wait $pid
trap - EXIT
grep -q "^screenshot $shot ok" "$log" || { echo "no screenshot"; cat "$log"; exit 1; }
echo "selection confirmed:"
grep -E '^(select|ve panel)' "$log"
