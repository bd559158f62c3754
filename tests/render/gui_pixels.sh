#!/usr/bin/env bash
# GUI = headless: the explorer (under Xvfb) does two steps of femxdem-tiny with
# element 3, gp 1 selected and saves its macro view; `femxdem run --frames`
# renders the same state (macro view only, same size, same point) headless; the
# two PNGs must match (per-channel tolerance 8, at most 0.5 % of pixels).
#   gui_pixels.sh EXPLORER FEMXDEM COMPARE WORKDIR
set -euo pipefail
if [ "${1:-}" != "--inner" ]; then
  exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
fi
shift
. "$(dirname "$0")/lib/gui_harness.sh"
exe=$1
cli=$2
compare=$3
work=$4
rm -rf "$work"
mkdir -p "$work"
log="$work/events.log"
gui="$work/gui_macro.png"
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}

"$exe" --scene femxdem-tiny --size 900x600 --select 3:1 --screenshot-after-steps 2 \
  --macro-screenshot "$gui" --event-log "$log" --quit-after 280 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wait_for "$log" '^macro-screenshot ' 150 || exit 1
kill -TERM $pid 2>/dev/null || true
wait $pid || true
trap - EXIT
line=$(grep '^macro-screenshot ' "$log") || { echo "no macro screenshot"; cat "$log"; exit 1; }
echo "$line"
# macro-screenshot FILE W H step N eps11 E selected P field F ok
read -r _ _ w h _ step _ eps _ sel _ field status <<<"$line"
[ "$status" = ok ] && [ "$step" = 2 ] && [ "$sel" = 8 ] && [ "$field" = 0 ] || { echo "unexpected: $line"; exit 1; }

"$cli" run femxdem-tiny --out "$work/headless" --frames "$eps" --frame-size "${w}x${h}" \
  --frame-views macro --frame-gauss 3:1 >"$work/headless.log" 2>&1 || { cat "$work/headless.log"; exit 1; }
frame=$(printf '%s/headless/frames/frame_eps%.3f.png' "$work" "$eps")
if [ ! -s "$frame" ]; then
  echo "no headless frame $frame"
  grep -q 'frames rendered headless' "$work/headless.log" ||
    echo "(femxdem ignored --frames: run_macro_scene must call FrameWriter, see headless/frames.hpp)"
  cat "$work/headless.log"
  exit 1
fi
"$compare" "$frame" "$gui" 8 0.005 "$work/diff.png"
