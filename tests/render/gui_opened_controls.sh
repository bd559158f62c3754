#!/usr/bin/env bash
# Issue 35, defect 7: with --open, controls that cannot act are not shown,
# and B says why. femxdem-tiny run headless and opened: the log says the
# preset selector, Run to e11 and Continue are hidden; a real press of B logs
# and shows the refusal (it used to do nothing and say nothing). Live
# (--scene), the same explorer shows them.
#   gui_opened_controls.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
tiny_gui_work "$1" "$2" "$3"

"$exe" --open "$work/run" --size 900x600 --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 250
wait_for "$log" '^controls opened run: preset, run to e11, continue hidden$' 50
focus_explorer
key Home
wait_for "$log" '^timeline step 0 ' 100
key b
wait_for "$log" '^branch refused at step 0: an opened run folder cannot continue$' 50
! grep -q '^controls live' "$log" || { echo "live controls shown for an opened run"; exit 1; }
! grep -q '^branch from step' "$log" || { echo "a branch posted for an opened run"; exit 1; }
kill -TERM $pid
wait $pid || true

log="$work/live.log"
"$exe" --scene femxdem-tiny --size 900x600 --event-log "$log" --quit-after 280 &
pid=$!
wait_for "$log" '^controls live: preset, run to e11, continue from this step$' 250
kill -TERM $pid
wait $pid || true
echo "an opened run hides what it cannot do, and B says why"
