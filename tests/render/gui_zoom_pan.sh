#!/usr/bin/env bash
# Issue 35 item 4, instruments: zoom and pan of the macro and VE views, and
# picking after them. femxdem-tiny run headless and opened with element 3,
# gp 2 selected. Macro view: two real wheel notches (xdotool click 4) over
# a Gauss point zoom ×1.25² about the cursor, a real middle-button drag pans
# by (DX, DY); the script puts every Gauss point where that geometry says,
# p' = c + 1.5625 (p − c) + d (from the positions the log gave before), and
# real left clicks there must select those points (points whose p' is
# nearest another point of the unzoomed view, so that the clicks would pick
# wrong without the zoom); a Shift + left drag pans and selects nothing;
# key R puts the view back (a click on a point's first position picks it).
# VE view: three wheel notches over one disc, then the mouse over other
# discs at c + 1.25³ (p − c): each read-out must name that disc.
#   gui_zoom_pan.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
tiny_gui_work "$1" "$2" "$3"

open_tiny_run 3:2
wait_for "$log" '^gp 31 at ' 100
wait_count "$log" '^ve disc point 9 disc [0-9]* at ' 6 300
focus_explorer

# --- the macro view: zoom about gp 9 (element 3, gp 2), then pan --------------
read -r cx cy < <(awk '$1 == "gp" && $2 == 9 {print $4, $5; exit}' "$log")
point_at "$cx" "$cy"
xdotool click 4
xdotool click 4
wait_for "$log" '^macro zoom 1.5625 ' 100
dx=-37
dy=29
xdotool mousedown 2
wait_for "$log" '^macro pan on$' 100
point_at $((cx + dx)) $((cy + dy))
xdotool mouseup 2
wait_for "$log" '^macro pan off$' 100
read -r vx vy vw vh < <(awk '$1 == "macro" && $2 == "view" {print $3, $4, $5, $6; exit}' "$log")
# Targets: inside the view (away from its edges and the colour bar), and a
# different point nearest p' in the unzoomed view.
awk -v cx="$cx" -v cy="$cy" -v dx="$dx" -v dy="$dy" -v vx="$vx" -v vy="$vy" -v vw="$vw" -v vh="$vh" '
  $1 == "gp" && $3 == "at" && !($2 in x) { x[$2] = $4; y[$2] = $5; n++ }
  END {
    for (g in x) {
      px = int(cx + 1.5625 * (x[g] - cx) + dx + 0.5); py = int(cy + 1.5625 * (y[g] - cy) + dy + 0.5)
      if (px < vx + 20 || px > vx + vw - 110 || py < vy + 30 || py > vy + vh - 20) continue
      best = -1; bd = 1e9
      for (h in x) { d = (x[h] - px)^2 + (y[h] - py)^2; if (d < bd) { bd = d; best = h } }
      if (best != g) print g, px, py
    }
  }' "$log" | sort -n | head -4 >"$work/targets.txt"
cat "$work/targets.txt"
[ "$(wc -l <"$work/targets.txt")" -ge 3 ] || { echo "fewer than 3 points to click after the zoom"; exit 1; }
while read -r g px py; do
  n=$(grep -c "^select element [0-9]* gp [0-9] point $g\$" "$log" || true)
  point_at "$px" "$py"
  xdotool click 1
  wait_count "$log" "^select element [0-9]* gp [0-9] point $g\$" $((n + 1)) 100 ||
    { echo "a click at p' of point $g did not select it"; exit 1; }
done <"$work/targets.txt"
echo "after zoom and pan, clicks at the zoomed positions picked points $(awk '{printf "%s ", $1}' "$work/targets.txt")"

# Shift + left drag: a pan, no selection.
selects=$(grep -c '^select element ' "$log")
zooms=$(grep -c '^macro zoom ' "$log")
read -r g px py < <(head -1 "$work/targets.txt")
point_at "$px" "$py"
xdotool keydown shift
xdotool mousedown 1
wait_count "$log" '^macro pan on$' 2 100
point_at $((px + 15)) $((py - 12))
xdotool mouseup 1
xdotool keyup shift
wait_count "$log" '^macro pan off$' 2 100
[ "$(grep -c '^macro zoom ' "$log")" -gt "$zooms" ] || { echo "Shift + left drag did not pan"; exit 1; }
[ "$(grep -c '^select element ' "$log")" -eq "$selects" ] || { echo "Shift + left drag selected a point"; exit 1; }

# Key R: the fitted view again; a click on a point's first position picks it.
key r
wait_for "$log" '^view reset$' 100
read -r g0 x0 y0 < <(awk '$1 == "gp" && $2 == 20 {print $2, $4, $5; exit}' "$log")
n20=$(grep -c '^select element 6 gp 1 point 20$' "$log" || true)
point_at "$x0" "$y0"
xdotool click 1
wait_count "$log" '^select element 6 gp 1 point 20$' $((n20 + 1)) 100 ||
  { echo "after R, a click on point 20's first position did not pick it"; exit 1; }

# --- the VE view: zoom about one disc, hover the others ------------------------
# Point 20 is selected now: back to point 9 for its VE.
read -r cx cy < <(awk '$1 == "gp" && $2 == 9 {print $4, $5; exit}' "$log")
n9=$(grep -c '^select element 3 gp 2 point 9$' "$log" || true)
point_at "$cx" "$cy"
xdotool click 1
wait_count "$log" '^select element 3 gp 2 point 9$' $((n9 + 1)) 100
wait_for "$log" '^ve area slot 0 at ' 100
read -r ax ay aw ah < <(grep '^ve area slot 0 at ' "$log" | tail -1 | awk '{print $6, $7, $9, $10}')
awk '$1 == "ve" && $2 == "disc" && $4 == 9 {print $6, $8, $9}' "$log" | head -6 >"$work/discs.txt"
read -r d0 cx cy < <(head -1 "$work/discs.txt")
point_at "$cx" "$cy"
xdotool click 4
xdotool click 4
xdotool click 4
wait_for "$log" '^ve zoom 1.953125 ' 100
checked=0
while read -r d x y; do
  [ "$d" = "$d0" ] && continue
  px=$(awk -v c="$cx" -v p="$x" 'BEGIN {printf "%d", c + 1.953125 * (p - c) + 0.5}')
  py=$(awk -v c="$cy" -v p="$y" 'BEGIN {printf "%d", c + 1.953125 * (p - c) + 0.5}')
  [ "$px" -gt $((ax + 4)) ] && [ "$px" -lt $((ax + aw - 4)) ] && [ "$py" -gt $((ay + 4)) ] &&
    [ "$py" -lt $((ay + ah - 60)) ] || continue  # off the zoomed view, or under the legend
  point_at "$px" "$py"
  wait_for "$log" "^hover ve point 9 disc $d " 100 || { echo "disc $d not read at its zoomed position"; exit 1; }
  checked=$((checked + 1))
done <"$work/discs.txt"
[ "$checked" -ge 2 ] || { echo "only $checked discs in the zoomed VE view"; exit 1; }
kill -TERM $pid
echo "macro and VE views zoom about the cursor and pan; picking and read-outs follow ($checked discs)"
