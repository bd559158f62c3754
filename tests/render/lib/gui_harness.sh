# The preamble of the desktop end-to-end tests (sourced, not a test): run
# under their own Xvfb, and the helpers they share. Before sourcing, a
# script sets nothing; after it, it has:
#   wait_for LOG PATTERN TENTHS   until LOG has a line matching PATTERN (the
#                                 explorer, $pid, must stay alive meanwhile)
#   key NAME                      a key press held 0.5 s (ImGui 1.86 polls
#                                 key state once a frame, and a frame under
#                                 Xvfb's software GL can outlast a tap)
#   focus_explorer                gives the explorer's window the keyboard
#   gui_work EXE WORKDIR          sets $exe, $work (made) and $log
#                                 ($work/events.log, emptied)
#   wait_count LOG PATTERN N TENTHS  until LOG has at least N lines matching
#                                 PATTERN (for a line the log had already)
# The caller re-executes itself under Xvfb first:
#   [ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
wait_for() {
  for _ in $(seq "$3"); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || { echo "explorer exited early"; cat "$1" 2>/dev/null; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for '$2'"; cat "$1" 2>/dev/null; return 1
}
key() {
  xdotool keydown "$1"
  sleep 0.5
  xdotool keyup "$1"
  sleep 0.3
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
  for _ in $(seq "$4"); do
    [ "$(grep -c "$2" "$1" 2>/dev/null || true)" -ge "$3" ] && return 0
    kill -0 "$pid" 2>/dev/null || { echo "explorer exited early"; cat "$1"; return 1; }
    sleep 0.1
  done
  echo "timed out waiting for $3 x '$2'"; cat "$1"; return 1
}
