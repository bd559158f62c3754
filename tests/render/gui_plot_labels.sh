#!/usr/bin/env bash
# Issue 35, legibility: no plot title or axis label cut with ".." at
# 1280x800 and 1920x1080. femxdem-tiny in the explorer under its own Xvfb
# with element 3, gp 2 selected (six plots: global, Newton, stress, void
# ratio, contacts, contact normals), three steps: the event log's "plot
# labels fit N/M at WxH" (measured in the views' font with the renderer's
# own widths, gui/explorer/plot_fit.hpp) must have N = M. At 1280x800 the
# titles "contact normals at element 3, gp 2" and the label "stress / s3
# (tension +)" used to be cut.
#   gui_plot_labels.sh EXPLORER WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$2"
for size in 1280x800 1920x1080; do
  rm -f "$log"
  "$exe" --scene femxdem-tiny --size $size --select 3:2 --screenshot-after-steps 3 \
    --event-log "$log" --quit-after 280 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_for "$log" '^macro-screenshot .* ok$' 600
  kill -TERM $pid
  wait $pid || true
  trap - EXIT
  fit=$(grep '^plot labels fit ' "$log" | tail -1)
  echo "$size: $fit"
  [[ "$fit" =~ ^plot\ labels\ fit\ ([0-9]+)/([0-9]+)\  ]] || { echo "no plot labels line"; exit 1; }
  [ "${BASH_REMATCH[1]}" = "${BASH_REMATCH[2]}" ] && [ "${BASH_REMATCH[2]}" -ge 6 ] ||
    { echo "$size: a plot label is cut"; exit 1; }
done
echo "no plot label cut at 1280x800 and 1920x1080"
