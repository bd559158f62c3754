# The preamble of the desktop end-to-end tests (sourced, not a test): run
# under their own Xvfb, and the helpers they share. Before sourcing, a
# script sets nothing; after it, it has:
#   wait_for LOG PATTERN TENTHS   until LOG has a line matching PATTERN (the
#                                 explorer, $pid, must stay alive meanwhile)
#   key NAME                      a key press (Home, End, Left, Right, space,
#                                 Return, b): held until the explorer's event log
#                                 ($log) says ImGui saw it pressed, released
#                                 until it says released. ImGui 1.86 polls key
#                                 state once a frame, and a frame on a loaded
#                                 machine can outlast any fixed hold.
#   point_at X Y                  the mouse moved to window pixel (X, Y),
#                                 until the event log says ImGui has it there
#                                 (a click before that lands where it was)
#   focus_explorer                gives the explorer's window the keyboard
#   gui_work EXE WORKDIR          sets $exe, $work (made) and $log
#                                 ($work/events.log, emptied)
#   wait_count LOG PATTERN N TENTHS  until LOG has at least N lines matching
#                                 PATTERN (for a line the log had already)
#   tiny_gui_work EXE FEMXDEM WORKDIR  gui_work on an emptied WORKDIR and a
#                                 femxdem-tiny run folder at $work/run
#   type_into X Y TEXT            a text field's contents replaced by TEXT, Return
#   widgets, fields               the event log's last line on the Export panel's
#                                 widgets and on the Export frames fields
# The caller re-executes itself under Xvfb first:
#   [ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
# A budget (TENTHS) is an upper bound: a wait ends as soon as its line comes.
# It is multiplied by FEMXDEM_GUI_PATIENCE (default 4), so that on a machine
# loaded by other work, where every frame and step is slower, a test waits
# longer instead of failing; nothing waits a fixed time.
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
patience() { echo $(($1 * ${FEMXDEM_GUI_PATIENCE:-4})); }
wait_for() {
  for _ in $(seq "$(patience "$3")"); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || { echo "explorer exited early"; cat "$1" 2>/dev/null; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for '$2'"; cat "$1" 2>/dev/null; return 1
}
key() {
  local pressed released
  pressed=$(grep -c "^key $1 pressed\$" "$log" 2>/dev/null || true)
  released=$(grep -c "^key $1 released\$" "$log" 2>/dev/null || true)
  xdotool keydown "$1"
  wait_count "$log" "^key $1 pressed\$" $((pressed + 1)) 300 || { xdotool keyup "$1"; return 1; }
  xdotool keyup "$1"
  wait_count "$log" "^key $1 released\$" $((released + 1)) 300
}
point_at() {
  xdotool mousemove --window "$(xdotool search --sync --name '^femxdem-explorer$' | head -1)" "$1" "$2"
  wait_for "$log" "^mouse at $1 $2\$" 300
}
focus_explorer() {
  xdotool windowfocus --sync "$(xdotool search --sync --name '^femxdem-explorer$' | head -1)" 2>/dev/null || true
}
gui_work() {
  exe=$1
  work=$2
  mkdir -p "$work"
  log="$work/events.log"
  rm -f "$log"
}
wait_count() {
  for _ in $(seq "$(patience "$4")"); do
    [ "$(grep -c "$2" "$1" 2>/dev/null || true)" -ge "$3" ] && return 0
    kill -0 "$pid" 2>/dev/null || { echo "explorer exited early"; cat "$1"; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for $3 x '$2'"; cat "$1"; return 1
}
# A finished femxdem-tiny run folder at $work/run, made with femxdem $1, for
# the tests that open one.
tiny_run_folder() {
  "$1" run femxdem-tiny --out "$work/run" >/dev/null 2>&1
  [ -s "$work/run/steps.bin" ] || { echo "no steps.bin in the femxdem-tiny run"; exit 1; }
}
# The common start of the tests on a femxdem-tiny run folder:
# tiny_gui_work EXE FEMXDEM WORKDIR sets $femxdem, empties WORKDIR, then
# gui_work EXE WORKDIR and tiny_run_folder FEMXDEM.
tiny_gui_work() {
  femxdem=$2
  rm -rf "$3"
  gui_work "$1" "$3"
  tiny_run_folder "$femxdem"
}
# The explorer on the femxdem-tiny run folder (tiny_run_folder) with point
# $1 (element:gp) selected, at 1200x1000 with the event log; returns once
# step 3 is shown. Sets $pid and a trap that ends the explorer.
open_tiny_run() {
  "$exe" --open "$work/run" --select "$1" --size 1200x1000 --event-log "$log" --quit-after 280 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_for "$log" '^snapshot step 3 ' 250
}
# A click in the text field at window pixel (X, Y), its text replaced by
# TEXT (ctrl+a, typed), then Return: type_into X Y TEXT.
type_into() {
  point_at "$1" "$2"
  xdotool click 1
  sleep 0.3
  xdotool key --delay 80 ctrl+a
  xdotool type --delay 80 "$3"
  key Return
}
# The event log's last line on the Export panel's widgets (combo, W, H), and
# on the Export frames fields.
widgets() { grep '^export panel combo at ' "$log" | tail -1; }
fields() { grep '^frames from at ' "$log" | tail -1; }
# Export panel: W $1 and H $2 typed in, until the panel shows them.
export_size() {
  local wx wy hx hy
  read -r wx wy hx hy < <(widgets | awk '{print $9, $10, $13, $14}')
  type_into "$wx" "$wy" "$1"
  type_into "$hx" "$hy" "$2"
  wait_for "$log" "^export panel combo at .* size $1 $2\$" 100
}
# Export panel: a click on Export PNG of panel $1 (the one chosen), until the
# log says it was written; prints that line.
export_png() {
  local n bx by
  n=$(grep -c "^export panel $1 " "$log" || true)
  read -r bx by < <(widgets | awk '{print $17, $18}')
  point_at "$bx" "$by"
  xdotool click 1
  wait_count "$log" "^export panel $1 " $((n + 1)) 100 >/dev/null
  grep "^export panel $1 " "$log" | tail -1
}
# Export frames: steps $1 to $2 typed in, then a click on Export frames.
start_frames() {
  local ax ay bx by x y
  read -r ax ay bx by < <(fields | awk '{print $4, $5, $8, $9}')
  type_into "$ax" "$ay" "$1"
  type_into "$bx" "$by" "$2"
  wait_for "$log" "^frames from at .* steps $1 $2\$" 100
  read -r x y < <(fields | awk '{print $12, $13}')
  point_at "$x" "$y"
  xdotool click 1
}
# Export panel: opens its list and picks panel $1 (macro, ve, ...).
choose_export_panel() {
  local x y
  read -r x y < <(grep '^export panel combo at ' "$log" | tail -1 | awk '{print $5, $6}')
  point_at "$x" "$y"
  xdotool click 1
  wait_for "$log" "^export panel choice $1 at " 100
  read -r x y < <(grep "^export panel choice $1 at " "$log" | tail -1 | awk '{print $6, $7}')
  point_at "$x" "$y"
  xdotool click 1
  wait_for "$log" "^export panel chosen $1\$" 100
}
# The committed paper-fidelity cgm2 run (source tree $1) opened in the
# explorer at 1280x1000, with the event log; returns once its 200 points
# are ready. Sets $pid and a trap that ends the explorer.
open_committed_cgm2() {
  local run="$1/docs/runs/cgm2"
  [ -s "$run/steps.bin" ] || { echo "no $run/steps.bin"; exit 1; }
  "$exe" --open "$run" --size 1280x1000 --event-log "$log" --quit-after 280 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wait_for "$log" '^ready scene=.* gauss=200$' 600
}
