#!/usr/bin/env bash
# Any VE at any step (docs/replay.md): a DEM run writes ve_paths.bin and
# ve_start.bin; `femxdem render DIR --step N --frame-gauss E:G` draws the
# replayed VEs of those points at committed step N; steps, views and scenes
# it cannot replay are refused with exit code 2; macro.output.ve_paths false
# writes neither file; a failed run's journal goes to failed/ with the rest.
# (A resumed run's journal equals the uninterrupted run's: run_folder.sh
# compares every file.) Needs the headless renderer (tests/CMakeLists.txt).
set -u
. "$(dirname "$0")/lib/harness.sh"

# expect_refusal NAME REGEX ARGS...: exit code 2 and a message matching REGEX.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit code $code, expected 2"; cat "$work/$name.stderr"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  ok "$name: $(head -c 200 "$work/$name.stderr")"
}
is_png() { [ "$(od -An -tx1 -N8 "$1" 2>/dev/null | tr -d ' \n')" = 89504e470d0a1a0a ]; }

# 1. The run writes both files; a journal starts with its magic.
run=$work/run
"$bin" run femxdem-tiny --out "$run" --checkpoint-every 3 --frames 0.1,0.15 --frame-gauss 3:2 \
  >"$work/run.log" 2>&1 || die "run femxdem-tiny"
if [ "$(head -c 8 "$run/ve_paths.bin")" = FXDMJRNL ] && [ "$(head -c 8 "$run/ve_start.bin")" = FXDMJRNL ]; then
  ok "run: ve_paths.bin ($(wc -c <"$run/ve_paths.bin") bytes) and ve_start.bin ($(wc -c <"$run/ve_start.bin") bytes)"
else
  die "run: no ve_paths.bin / ve_start.bin journals in $run"
fi

# 2. Render replayed VEs at a step between the outputs, then at the last step by default.
if "$bin" render "$run" --step 2 --frame-gauss 3:1,5:2 --frame-size 800x400 --out "$work/r" \
    >"$work/render.log" 2>&1 && is_png "$work/r/frames/render_step000002.png"; then
  ok "render DIR --step 2: $(tail -n 1 "$work/render.log")"
else
  fail "render DIR --step 2"; cat "$work/render.log"
fi
if "$bin" render "$run" --frame-gauss 1:1 >"$work/render2.log" 2>&1 && is_png "$run/frames/render_step000003.png"; then
  ok "render DIR without --step: the last step, into DIR/frames"
else
  fail "render DIR without --step"; cat "$work/render2.log"
fi
# The checkpoint render is unchanged beside it.
if "$bin" render "$run/checkpoint.bin" --out "$work/ck" >"$work/ck.log" 2>&1 && is_png "$work/ck/frames/render_step000003.png"; then
  ok "render CHECKPOINT still draws the checkpoint's state"
else
  fail "render CHECKPOINT"; cat "$work/ck.log"
fi

# 2b. The frames of the run folder (steps.bin: the macro field and the
# plots as the run had them; the VE replayed) and of its checkpoint (the
# histories from steps.bin beside it) are the frames the live run drew at
# those steps, byte for byte.
for k in 2 3; do
  e=$([ $k = 2 ] && echo 0.100 || echo 0.150)
  "$bin" render "$run" --step $k --frame-gauss 3:2 --out "$work/full" >"$work/full$k.log" 2>&1 ||
    { fail "render DIR --step $k (all views)"; cat "$work/full$k.log"; }
  if cmp -s "$run/frames/frame_eps$e.png" "$work/full/frames/render_step00000$k.png"; then
    ok "render DIR --step $k: the live run's frame at e11 = $e %, byte for byte"
  else
    fail "render DIR --step $k differs from the live frame frame_eps$e.png"
  fi
done
"$bin" render "$run/checkpoint.bin" --frame-gauss 3:2 --out "$work/ckf" >"$work/ckf.log" 2>&1 ||
  { fail "render CHECKPOINT --frame-gauss 3:2"; cat "$work/ckf.log"; }
if cmp -s "$run/frames/frame_eps0.150.png" "$work/ckf/frames/render_step000003.png"; then
  ok "render CHECKPOINT: the live run's frame at its step, byte for byte"
else
  fail "render CHECKPOINT differs from the live frame frame_eps0.150.png"; cat "$work/ckf.log"
fi

# 3. Refusals.
expect_refusal step_beyond 'holds committed steps 0 … 3' render "$run" --step 9 --frame-gauss 1:1 --out "$work/x"
mkdir -p "$work/old"  # a folder of an earlier femxdem: no steps.bin
cp "$run/scene.json" "$run/ve_paths.bin" "$run/ve_start.bin" "$work/old/"
expect_refusal views 'steps.bin is missing .*the VE view only' render "$work/old" --frame-views macro,ve --frame-gauss 1:1 --out "$work/x"
expect_refusal no_gauss '--frame-gauss: rendering a run folder without steps.bin needs' render "$work/old" --out "$work/x"
expect_refusal gauss_out '--frame-gauss 9:1: the mesh has 8 elements' render "$run" --frame-gauss 9:1 --out "$work/x"
expect_refusal other_scene 've_paths.bin: written for another scene' \
  render "$run" --scene femxdem-tiny --set seed=2 --frame-gauss 1:1 --out "$work/x"
expect_refusal step_of_checkpoint '--step: a checkpoint holds one step' render "$run/checkpoint.bin" --step 1
mkdir -p "$work/empty"
expect_refusal no_journal 've_paths.bin: missing' render "$work/empty" --step 1 --scene femxdem-tiny --frame-gauss 1:1
expect_refusal not_a_run_folder 'is a folder, not a checkpoint file' render "$work/empty"
[ ! -e "$work/x" ] && ok "refusals wrote nothing" || fail "a refusal created $work/x"

# 4. Turned off: neither file.
"$bin" run femxdem-tiny --out "$work/off" --set macro.output.ve_paths=false --set macro.axial_strain_target=0.0005 \
  >"$work/off.log" 2>&1 || fail "run with macro.output.ve_paths=false"
if [ -f "$work/off/macro.csv" ] && [ ! -e "$work/off/ve_paths.bin" ] && [ ! -e "$work/off/ve_start.bin" ]; then
  ok "macro.output.ve_paths=false: no ve_paths.bin, no ve_start.bin"
else
  fail "macro.output.ve_paths=false: $(ls "$work/off")"
fi

# 5. A failed run: both files in failed/, the journal readable (render refuses only the step).
"$bin" run femxdem-tiny --out "$work/fail" --set macro.newton.max_iterations=2 >"$work/fail.log" 2>&1
code=$?
if [ $code -eq 3 ] && [ -f "$work/fail/failed/ve_paths.bin" ] && [ -f "$work/fail/failed/ve_start.bin" ] &&
   [ ! -e "$work/fail/ve_paths.bin" ]; then
  ok "failed run: ve_paths.bin and ve_start.bin in failed/"
else
  fail "failed run: exit $code; $(cd "$work/fail" 2>/dev/null && find . -type f | tr '\n' ' ')"
fi
expect_refusal failed_step 'holds committed steps 0 … 0' render "$work/fail/failed" --step 1 --frame-gauss 1:1

summary
