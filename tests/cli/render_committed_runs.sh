#!/usr/bin/env bash
# The run folders committed under docs/runs open with this femxdem
# (docs/explorer.md: `femxdem-explorer --open docs/runs/cgm2`): steps.bin
# and ve_paths.bin read for the scene.json beside them, and a frame of the
# step nearest the paper's peak (e11 = 1.15 %, load step 23) drawn from them
# (macro field and plots; no VE replayed: that costs seconds a point). A
# format change that leaves them unreadable fails here: rerun the run
# (bench/paper-runs.sh) or mark it as from an older version.
set -u
. "$(dirname "$0")/lib/harness.sh"
for run in "$src"/docs/runs/*/; do
  name=$(basename "$run")
  [ -f "$run/steps.bin" ] || { echo "skip $name: no steps.bin (docs/runs/README.md says why)"; continue; }
  out="$work/$name"
  if "$bin" render "$run" --step 23 --frame-views macro,plots --frame-size 1200x400 --out "$out" \
      >"$out.log" 2>&1 && [ -s "$out/frames/render_step000023.png" ]; then
    ok "docs/runs/$name opens: $(grep -o 'e11 = [0-9.]* %' "$out.log" | head -1)"
  else
    fail "docs/runs/$name does not open"; cat "$out.log"
  fi
done
summary
