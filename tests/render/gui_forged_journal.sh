#!/usr/bin/env bash
# `femxdem-explorer --open DIR` on a finished run folder whose steps.bin has
# a valid checksum but values no run writes (issue 36, defect 2): a node
# index out of range, a field shorter than the mesh, an element count beyond
# the bytes left, a record damaged in the middle. Each ends with exit 2 and
# a message naming steps.bin, before any window; it used to abort (exit 134,
# an uncaught femxdem::InputError). The untouched folder still opens.
#   gui_forged_journal.sh EXPLORER FEMXDEM WORKDIR
set -uo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
exe=$1
femxdem=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
forge() { python3 "$here/../cli/lib/journal_forge.py" "$@"; }
rm -rf "$work"
mkdir -p "$work"
"$femxdem" run femxdem-tiny --out "$work/run" >/dev/null 2>&1 || { echo "FAIL the reference run"; exit 1; }
failed=0

refused() {  # NAME REGEX FORGE-ARGS...: the forged copy is refused with exit 2
  local name=$1 pattern=$2
  shift 2
  rm -rf "$work/$name" && cp -r "$work/run" "$work/$name"
  forge "$work/$name/steps.bin" "$@"
  timeout 60 "$exe" --open "$work/$name" --quit-after 20 >"$work/$name.out" 2>"$work/$name.err"
  local code=$?
  if [ $code -eq 2 ] && grep -Eq -- "$pattern" "$work/$name.err"; then
    echo "ok   $name: $(head -c 200 "$work/$name.err")"
  else
    echo "FAIL $name: exit $code, expected 2 and /$pattern/: $(head -c 300 "$work/$name.err")"
    failed=$((failed + 1))
  fi
}
refused node_out_of_range "steps.bin: step record 0: element 0 refers to node 99999" steps-node 99999
refused short_field "steps.bin: step record 0: field '.*' has [0-9]+ values, expected" steps-short-field
refused element_count "steps.bin: corrupt payload \(an array of 1099511627776 elements" steps-elements $((1 << 40))
refused damaged_record "steps.bin: damaged: record 1 .*no INCOMPLETE marker" flip 1 20
# The untouched folder opens (the window comes up: a ready line in the log).
"$exe" --open "$work/run" --event-log "$work/open.log" --quit-after 60 >/dev/null 2>&1 &
pid=$!
if wait_for "$work/open.log" '^ready scene=femxdem-tiny' 300; then
  echo "ok   the untouched folder opens"
else
  echo "FAIL the untouched folder opens"
  failed=$((failed + 1))
fi
kill -TERM $pid 2>/dev/null
wait $pid 2>/dev/null
echo "$failed failed"
[ $failed -eq 0 ]
