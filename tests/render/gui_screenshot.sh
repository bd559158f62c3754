#!/usr/bin/env bash
# Issue 35, defect 5: the Screenshot button names its files by the step
# shown and never replaces a file. femxdem-tiny run headless and opened (its
# last step, 3, is the live one); at step 0 (Home) two real clicks on
# Screenshot write explorer-step00000 then explorer-step00000-2 (.png and
# -macro.png); at step 1 a file explorer-step00001.png already there is kept
# and the shot is explorer-step00001-2. It used to name them by the live step
# (explorer-step00003) and write over the last ones.
#   gui_screenshot.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
tiny_gui_work "$1" "$2" "$3"
mkdir -p "$work/shots"
cd "$work/shots"
echo keep >explorer-step00001.png

"$exe" --open "$work/run" --size 1200x1000 --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" '^screenshot button at ' 100
shot() {  # a click on Screenshot; the name the log gives
  local n
  n=$(grep -c '^screenshot explorer-' "$log" || true)
  read -r x y < <(grep '^screenshot button at ' "$log" | tail -1 | awk '{print $4, $5}')
  point_at "$x" "$y"
  xdotool click 1
  wait_count "$log" '^screenshot explorer-' $((n + 1)) 100 >/dev/null
  grep '^screenshot explorer-' "$log" | tail -1 | awk '{print $2, $3}'
}
focus_explorer
key Home
wait_for "$log" '^timeline step 0 ' 100
a=$(shot)
b=$(shot)
key Right
wait_for "$log" '^timeline step 1 ' 100
c=$(shot)
echo "shots: $a / $b / $c"
[ "$a" = "explorer-step00000 ok" ] || { echo "step 0: '$a', not explorer-step00000"; exit 1; }
[ "$b" = "explorer-step00000-2 ok" ] || { echo "again at step 0: '$b', not explorer-step00000-2"; exit 1; }
[ "$c" = "explorer-step00001-2 ok" ] || { echo "step 1 (a file there): '$c'"; exit 1; }
for f in explorer-step00000 explorer-step00000-2 explorer-step00001-2; do
  for s in .png -macro.png; do
    [ "$(head -c 4 "$f$s" | tail -c 3)" = PNG ] || { echo "$f$s is not a PNG"; exit 1; }
  done
done
[ "$(cat explorer-step00001.png)" = keep ] || { echo "explorer-step00001.png was replaced"; exit 1; }
! ls explorer-step00003* 2>/dev/null || { echo "a shot named by the live step"; exit 1; }
kill -TERM $pid
echo "screenshots named by the step shown, none replaced"
