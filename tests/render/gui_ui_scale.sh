#!/usr/bin/env bash
# Issue 35, legibility: --ui-scale and the UI-scale buttons. femxdem-tiny in
# the explorer at 1280x800 under its own Xvfb, at --ui-scale 1 and 2: the
# window screenshots must differ, and the title bar of the Controls window
# (ImGui draws it in one flat colour, font size plus padding high), measured
# on the pixels, must be about twice as high at scale 2. At scale 1 a real
# click on the "+" button must make it 1.25 times as high (the fonts rebuilt
# between two frames). Bad --ui-scale values are gui_options.sh's.
#   gui_ui_scale.sh EXPLORER COMPARE WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
compare=$2
rm -rf "$3"
gui_work "$1" "$3"
bar() { python3 "$(dirname "$0")/lib/title_bar.py" "$1" 3; }

start() {  # SCALE: the explorer at that scale, its first window screenshot in $work/sSCALE.png
  rm -f "$log"
  "$exe" --scene femxdem-tiny --size 1280x800 --ui-scale "$1" --screenshot-after-steps 0 \
    --screenshot "$work/s$1.png" --event-log "$log" --quit-after 280 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_for "$log" '^macro-screenshot .* ok$' 600
  grep '^ui scale ' "$log" | head -1
}
stop() {
  kill -TERM $pid
  wait $pid || true
  trap - EXIT
}

start 2
grep -q '^ui scale 2.00 font ' "$log" || { echo "scale 2 not taken"; cat "$log"; exit 1; }
stop
start 1
cp "$work/s1.png" "$work/first1.png"
# The + button: 1.25, applied between two frames, the button moved by it.
wait_for "$log" '^ui scale button + at .* scale 1.00$' 100
read -r x y < <(grep '^ui scale button + at ' "$log" | tail -1 | awk '{print $6, $7}')
focus_explorer
point_at "$x" "$y"
xdotool click 1
wait_for "$log" '^ui scale 1.25$' 100
wait_for "$log" '^ui scale button + at .* scale 1.25$' 100
stop  # the window saved at quit: scale 1.25
grep -q "^screenshot $work/s1.png ok\$" "$log" ||
  { echo "no screenshot at quit"; cat "$log"; exit 1; }
h1=$(bar "$work/first1.png")
h125=$(bar "$work/s1.png")
h2=$(bar "$work/s2.png")
echo "Controls title bar: $h1 px at scale 1, $h125 px at 1.25 (button), $h2 px at 2"
[ "$h1" -ge 12 ] && [ "$h1" -le 40 ] || { echo "scale 1: a title bar of $h1 px is not one"; exit 1; }
# Font size and padding both scale: 2x within a pixel or two of rounding.
[ $((h2 * 10)) -ge $((h1 * 18)) ] && [ $((h2 * 10)) -le $((h1 * 22)) ] ||
  { echo "scale 2: title bar $h2 px, not about twice $h1"; exit 1; }
[ $((h125 * 100)) -ge $((h1 * 112)) ] && [ $((h125 * 100)) -le $((h1 * 138)) ] ||
  { echo "the + button: title bar $h125 px, not about 1.25 times $h1"; exit 1; }
if "$compare" "$work/first1.png" "$work/s2.png" 8 0.01; then
  echo "the scale-2 window is the scale-1 window"; exit 1
fi
echo "--ui-scale 2 and the + button scale the explorer"
