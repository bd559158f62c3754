#!/usr/bin/env bash
# The explorer, with or without a display.
#   scripts/explore.sh [EXPLORER OPTIONS]     e.g. --scene cgm2-teaching
# With a display ($DISPLAY or $WAYLAND_DISPLAY) it starts the desktop explorer
# (build/gui/explorer/femxdem-explorer). Without one it renders the same views
# headless: `femxdem run SCENE --frames 0.3,1.15,6.0 --out out/explorer-frames`,
# and says where the PNG frames are and how to get the GUI.
# FEMXDEM_BUILD_DIR selects the build tree (default: build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FEMXDEM_BUILD_DIR:-build}
explorer="$build/gui/explorer/femxdem-explorer"
cli="$build/headless/femxdem"

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  if [ ! -x "$explorer" ]; then
    echo "explore.sh: $explorer is not built (bash scripts/setup.sh builds it)" >&2
    exit 1
  fi
  exec "$explorer" "$@"
fi

# No display: headless frames of the explorer's scene (its default, or --scene).
scene=""
args=("$@")
for ((k = 0; k < ${#args[@]}; ++k)); do
  [ "${args[k]}" = "--scene" ] && [ $((k + 1)) -lt ${#args[@]} ] && scene=${args[k + 1]}
done
if [ -z "$scene" ]; then
  if [ -x "$explorer" ]; then
    scene=$("$explorer" --print-default-scene)
  else
    scene=femxdem-tiny
  fi
fi
if [ ! -x "$cli" ]; then
  echo "explore.sh: $cli is not built (bash scripts/setup.sh builds it)" >&2
  exit 1
fi
frames=${FEMXDEM_FRAMES:-0.3,1.15,6.0}
# The tiny test scene stops at 0.15 %: frames along its short run instead.
[ "$scene" = femxdem-tiny ] && [ -z "${FEMXDEM_FRAMES:-}" ] && frames=0.05,0.1,0.15
out=out/explorer-frames
echo "explore.sh: no display (\$DISPLAY and \$WAYLAND_DISPLAY are unset): rendering the explorer's" \
     "views headless instead." >&2
echo "explore.sh: $cli run $scene --frames $frames --out $out" >&2
"$cli" run "$scene" --frames "$frames" --out "$out"
shopt -s nullglob
pngs=("$out"/frames/frame_eps*.png)
echo
if [ ${#pngs[@]} -gt 0 ]; then
  echo "Frames of $scene (macro field, VE of the most strained Gauss point, plots):"
  for p in "${pngs[@]}"; do echo "  $p"; done
else
  echo "No frame was written (see the messages above)."
fi
cat <<NOTE
Run outputs (macro.csv, gauss.csv, VTK) are in $out/.
For the live GUI, run this script from a desktop session, or under a virtual display:
  xvfb-run -a -s "-screen 0 1280x800x24" $explorer --screenshot explorer.png --quit-after 20
(the explorer needs an X11 or Wayland display; frames like these are the same views it draws).
NOTE
