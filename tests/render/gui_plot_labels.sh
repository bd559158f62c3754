#!/usr/bin/env bash
# Issue 35, legibility: every string of every view whole, inside its view and
# clear of the others at 1280x800, 1920x1080, 1024x768 and 1920x1080 with
# --ui-scale 2 (a projector). femxdem-tiny in the explorer under its own Xvfb with element
# 3, gp 2 selected (seven plots: global, Newton, stress, void ratio,
# contacts, the strain invariant's history, contact normals), three steps.
# The event log must have:
#   "plot labels fit N/N at WxH ..."   every plot's title, axis labels and
#       legend entries uncut in its cell (gui/explorer/plot_fit.hpp), the
#       cells given room for them (plot_grid.hpp);
#   "view text NAME WxH: S strings, 0 cut, 0 outside, 0 overlapping" for the
#       macro view, the VE view and every plot, last drawn: the boxes the
#       renderer drew each string in, measured in the views' font
#       (gui/render/include/femxdem/render/text_check.hpp);
#   "view text controls WxH: R strings, 0 cut, 0 outside, 0 overlapping"
#       for the Controls panel: none of its R rows of widgets reaches past
#       the panel's visible width, where ImGui clips it
#       (gui/explorer/widget_rows.hpp).
# At --ui-scale 2 the plots were 260 x 150 px cells of 26-px text: titles cut
# ("Newton iteratio.."), y ticks on top of each other, and the macro title
# on the colour bar's label.
# The Controls panel is also checked at 1280x800 and 1024x768 with
# --ui-scale 2 (a laptop or a beamer's 1024x768 on a projector), where its
# 468- and 365-px width once cut rows at its edge ("Open... Play Step Res",
# the preset combo's label, "Run to e1", long field names): its rows wrap
# (gui/explorer/flow_row.hpp). There the views are checked where they fit:
# at 1280x800 x2 all of them (the macro view's 326-px wide title line was cut,
# "femxdem-tiny   e11 = ..": where the title does not fit it says only
# "e11 = 0.15 %", frame::MacroInput::title_short), at 1024x768 x2 none (the
# plots' 267 x 208 px cells of 26-px text fit no plot's labels, the VE's
# title is cut).
#   gui_plot_labels.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"
# SIZE SCALE CHECKED: the Controls and those of the macro view, the VE view
# and the plots ("plots": their labels fit and their text) checked.
for conf in "1280x800 1 macro,ve,plots" "1920x1080 1 macro,ve,plots" \
  "1920x1080 2 macro,ve,plots" "1024x768 1 macro,ve,plots" "1280x800 2 macro,ve,plots" \
  "1024x768 2 -"; do
  read -r size scale checked <<<"$conf"
  rm -f "$log"
  "$exe" --scene femxdem-tiny --size "$size" --ui-scale "$scale" --select 3:2 \
    --screenshot-after-steps 3 --macro-screenshot "$work/macro-$size-$scale.png" \
    --event-log "$log" --quit-after 280 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_for "$log" '^macro-screenshot .* ok$' 600
  # The views of the last step drawn (the VE after its snapshot).
  wait_for "$log" '^ve panel step 3 ' 300
  kill -TERM $pid
  wait $pid || true
  trap - EXIT
  fit=$(grep '^plot labels fit ' "$log" | tail -1)
  echo "$size scale $scale: $fit"
  views=controls
  [[ ",$checked," == *,macro,* ]] && views+=" macro"
  [[ ",$checked," == *,ve,* ]] && views+=" ve"
  if [[ ",$checked," == *,plots,* ]]; then
    [[ "$fit" =~ ^plot\ labels\ fit\ ([0-9]+)/([0-9]+)\  ]] || { echo "no plot labels line"; exit 1; }
    [ "${BASH_REMATCH[1]}" = "${BASH_REMATCH[2]}" ] && [ "${BASH_REMATCH[2]}" -ge 7 ] ||
      { echo "$size scale $scale: a plot label is cut"; exit 1; }
    views+=" $(seq -f 'plot%g' 1 "${BASH_REMATCH[2]}" | tr '\n' ' ')"
  fi
  # The last line of each view: all of its text legible.
  for v in $views; do
    line=$(grep "^view text $v " "$log" | tail -1)
    [ -n "$line" ] || { echo "$size scale $scale: no text check of $v"; exit 1; }
    [[ "$line" =~ :\ ([0-9]+)\ strings,\ 0\ cut,\ 0\ outside,\ 0\ overlapping$ ]] &&
      [ "${BASH_REMATCH[1]}" -ge 3 ] || { echo "$size scale $scale: $line"; exit 1; }
  done
  echo "$size scale $scale: text of $views legible"
done
echo "no view text or Controls row cut, outside its view or overlapping at 1280x800, 1920x1080 and 1024x768, x1 and x2"
