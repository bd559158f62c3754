#!/usr/bin/env bash
# Issue 35 item 4: a plot panel exported at a chosen size. femxdem-tiny run
# headless and opened with element 3, gp 1 selected (its last step, 3);
# "global response" chosen in Export panel's list with real clicks, W x H
# typed 500 x 360, a real click on Export PNG:
# explorer-step00003-plot1-500x360.png must be a 500x360 PNG, not blank,
# with the q/s3 curve (its colour) drawn across the plot, as a curve from
# e11 = 0 to the last step spans the x axis. Then 300 x 700 (taller than
# wide, unlike any cell): a 300x700 PNG with the curve across it too, and
# the Newton plot (plot2) at that size names its own file. The check
# (lib/plot_png_check.py) reads the pixels, not the explorer's log.
#   gui_plot_export.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
check=$(cd "$(dirname "$0")" && pwd)/lib/plot_png_check.py
tiny_gui_work "$1" "$2" "$3"
mkdir -p "$work/shots"
cd "$work/shots"

open_tiny_run 3:1
wait_for "$log" '^export panel combo at ' 100
focus_explorer
export_plot() {  # export_plot PANEL W H: until the log says it was written
  export_size "$2" "$3"
  export_png "$1"
}
choose_export_panel plot1
line=$(export_plot plot1 500 360)
echo "$line"
[ "$line" = "export panel plot1 explorer-step00003-plot1-500x360.png 500x360 ok" ] || exit 1
line=$(export_plot plot1 300 700)
echo "$line"
[ "$line" = "export panel plot1 explorer-step00003-plot1-300x700.png 300x700 ok" ] || exit 1
choose_export_panel plot2
line=$(export_plot plot2 300 700)
echo "$line"
[ "$line" = "export panel plot2 explorer-step00003-plot2-300x700.png 300x700 ok" ] || exit 1
kill -TERM $pid
wait $pid 2>/dev/null || true
trap - EXIT

# q/s3's colour (frame::run_global_plot), drawn across the plot at both sizes.
python3 "$check" explorer-step00003-plot1-500x360.png 500 360 30,80,200
python3 "$check" explorer-step00003-plot1-300x700.png 300 700 30,80,200
cmp -s explorer-step00003-plot1-300x700.png explorer-step00003-plot2-300x700.png &&
  { echo "the Newton plot's export is the global response's"; exit 1; }
echo "plots exported at 500x360 and 300x700: those sizes, drawn, the curve across"
