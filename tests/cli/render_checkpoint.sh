#!/usr/bin/env bash
# `femxdem render CHECKPOINT` (docs/explorer.md): a femxdem-tiny run writes
# checkpoints; rendering the last one gives one PNG of the requested size
# (checked in its IHDR chunk) in OUT/frames/ (default: beside the checkpoint);
# missing and corrupt checkpoints and bad options are refused with exit code 2.
# Needs the headless renderer (headless/CMakeLists.txt; ctest leaves this
# test out of a build without it).
set -u
. "$(dirname "$0")/lib/harness.sh"

# png_size FILE: prints "W H" from the IHDR chunk if FILE is a PNG, else nothing.
png_size() {
  local sig
  sig=$(od -An -tx1 -N8 "$1" | tr -d ' \n')
  [ "$sig" = 89504e470d0a1a0a ] || return 1
  [ "$(od -An -c -j12 -N4 "$1" | tr -d ' \n')" = IHDR ] || return 1
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  echo "$w $h"
}

# expect_refusal NAME REGEX ARGS...: exit code 2 and a message matching REGEX.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  "$bin" "$@" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit code $code, expected 2"; cat "$work/$name.stderr"; return; fi
  if ! grep -Eq "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  ok "$name: $(head -c 200 "$work/$name.stderr")"
}

# 1. A run with a checkpoint after every step.
run=$work/run
if "$bin" run femxdem-tiny --out "$run" --checkpoint-every 1 >"$work/run.log" 2>&1 && [ -s "$run/checkpoint.bin" ]; then
  ok "run with --checkpoint-every 1"
else
  fail "run with --checkpoint-every 1"; cat "$work/run.log"
fi

# 2. Render it at a requested size into --out.
if "$bin" render "$run/checkpoint.bin" --out "$work/r" --frame-size 640x240 >"$work/render.log" 2>&1; then
  pngs=$(find "$work/r/frames" -name 'render_step*.png' 2>/dev/null)
  count=$(printf '%s' "$pngs" | grep -c . || true)
  if [ "$count" -ne 1 ]; then
    fail "render: expected one render_stepNNNNNN.png in --out/frames, found $count"; cat "$work/render.log"
  elif ! printf '%s\n' "$pngs" | grep -Eq '/render_step[0-9]{6}\.png$'; then
    fail "render: file name $pngs is not render_stepNNNNNN.png"
  else
    size=$(png_size "$pngs")
    if [ "$size" = "640 240" ]; then
      ok "render: $(basename "$pngs") is a 640x240 PNG"
    else
      fail "render: $pngs is not a 640x240 PNG (IHDR: '${size:-not a PNG}')"
    fi
  fi
else
  fail "render (exit code $?)"; cat "$work/render.log"
fi

# 3. Default --out: the checkpoint's folder; default size 1600x500.
if "$bin" render "$run/checkpoint.bin" --frame-field void_ratio --frame-gauss 1:1 >"$work/render2.log" 2>&1; then
  png=$(find "$run/frames" -name 'render_step*.png' 2>/dev/null | head -n 1)
  if [ -n "$png" ] && [ "$(png_size "$png")" = "1600 500" ]; then
    ok "render with the default --out: $(basename "$png") beside the checkpoint, 1600x500"
  else
    fail "render with the default --out: no 1600x500 PNG in $run/frames"; ls -R "$run" | head -20
  fi
else
  fail "render with the default --out (exit code $?)"; cat "$work/render2.log"
fi

# 4. Refusals, exit code 2.
cp "$run/checkpoint.bin" "$work/corrupt.bin"
size=$(wc -c <"$work/corrupt.bin")
printf '\xff\xfe\xfd\xfc' | dd of="$work/corrupt.bin" bs=1 seek=$((size / 2)) conv=notrunc 2>/dev/null
expect_refusal corrupt 'checksum|corrupt' render "$work/corrupt.bin" --out "$work/r-corrupt"
head -c 100 "$run/checkpoint.bin" >"$work/truncated.bin"
expect_refusal truncated 'truncated' render "$work/truncated.bin" --out "$work/r-truncated"
echo "not a checkpoint" >"$work/text.bin"
expect_refusal not-a-checkpoint 'not a femxdem checkpoint' render "$work/text.bin"
expect_refusal missing 'cannot open' render "$work/missing.bin"
expect_refusal bad-size 'frame-size' render "$run/checkpoint.bin" --frame-size 10x10
expect_refusal bad-gauss 'frame-gauss' render "$run/checkpoint.bin" --frame-gauss 9999:1
expect_refusal bad-field 'frame-field' render "$run/checkpoint.bin" --frame-field nope
if [ -e "$work/r-corrupt" ] || [ -e "$work/r-truncated" ]; then
  fail "a refused render created its output folder"
else
  ok "refused renders wrote nothing"
fi

summary
