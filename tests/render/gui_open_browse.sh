#!/usr/bin/env bash
# Issue 35 item 4: a folder picker in Open. A femxdem-tiny run folder is put
# two folders down (tree/a/b/tiny, beside tree/a/not-a-run holding only a
# macro.csv, and tree/a/b/empty); the explorer starts in tree/ on another
# copy of the run. Real clicks: Open..., the "Browse folders" tab, folder a
# (listed "a/", entered: "browse dir .../tree/a"), not-a-run is a folder,
# not a run; b, then [up] .. (back in a), b again, the run folder tiny
# (listed as a run: its path goes into the field), Open: the explorer must
# open tree/a/b/tiny ("open PATH", "opened femxdem-tiny") and show its
# steps.
#   gui_open_browse.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
tiny_gui_work "$1" "$2" "$3"
tree=$work/tree
mkdir -p "$tree/a/b/empty" "$tree/a/not-a-run"
cp -r "$work/run" "$tree/a/b/tiny"
cp "$work/run/macro.csv" "$tree/a/not-a-run/"
cd "$tree"

"$exe" --open "$work/run" --size 1200x1000 --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^snapshot step 3 ' 250
read -r x y < <(awk '$1 == "open" && $2 == "button" {print $4, $5; exit}' "$log")
click_at() {
  point_at "$1" "$2"
  xdotool click 1
}
click_at "$x" "$y"
wait_for "$log" '^open tab browse at ' 300
read -r x y < <(grep '^open tab browse at ' "$log" | tail -1 | awk '{print $5, $6}')
click_at "$x" "$y"
wait_for "$log" "^browse dir $tree\$" 100
entry() {  # entry NAME KIND: where the listing logged it last
  grep "^browse entry $1 at [0-9]* [0-9]* $2\$" "$log" | tail -1 | awk '{print $5, $6}'
}
wait_for "$log" '^browse entry a at [0-9]* [0-9]* folder$' 100
click_at $(entry a folder)
wait_for "$log" "^browse dir $tree/a\$" 100
wait_for "$log" '^browse entry not-a-run at [0-9]* [0-9]* folder$' 100 ||
  { echo "a folder with macro.csv only is listed as a run"; exit 1; }
click_at $(entry b folder)
wait_for "$log" "^browse dir $tree/a/b\$" 100
wait_for "$log" '^browse entry tiny at [0-9]* [0-9]* run$' 100
wait_for "$log" '^browse entry empty at [0-9]* [0-9]* folder$' 100
n=$(grep -c "^browse dir $tree/a\$" "$log")
click_at $(entry .. up)
wait_count "$log" "^browse dir $tree/a\$" $((n + 1)) 100
n=$(grep -c "^browse dir $tree/a/b\$" "$log")
click_at $(entry b folder)
wait_count "$log" "^browse dir $tree/a/b\$" $((n + 1)) 100
click_at $(entry tiny run)
read -r x y < <(grep '^open dialog button at ' "$log" | tail -1 | awk '{print $5, $6}')
click_at "$x" "$y"
wait_for "$log" "^open $tree/a/b/tiny\$" 100
wait_for "$log" '^opened femxdem-tiny$' 200
n=$(grep -c '^snapshot step 3 ' "$log")
wait_count "$log" '^snapshot step 3 ' 2 250
kill -TERM $pid
echo "the folder browser went down, up and down again and opened $tree/a/b/tiny"
