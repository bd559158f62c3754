#!/usr/bin/env bash
# `femxdem render --field-range MIN:MAX` and `--field-log` (docs/explorer.md,
# "Headless frames"): the macro field's colour scale set by hand, as the
# explorer's colour-bar lock and log scale set it (frame::FieldScale, the one
# code path). A range a thousand times wider than the field's values puts
# every value in the middle of the colour map: the field becomes nearly one
# colour, where its own range spreads it over the map. A log scale changes
# the frame. Bad ranges are refused (exit 2, the flag named, no file
# written). Needs the headless renderer.
set -u
. "$(dirname "$0")/lib/harness.sh"
stats="python3 $(dirname "$0")/lib/png_stats.py"

# expect_refusal NAME REGEX ARGS...: exit 2, a message matching REGEX, no frame.
expect_refusal() {
  local name=$1 pattern=$2
  shift 2
  rm -rf "$work/refused"
  "$bin" "$@" --out "$work/refused" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit code $code, expected 2"; cat "$work/$name.stderr"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  if ls "$work/refused/frames/"*.png >/dev/null 2>&1; then fail "$name: a frame was written"; return; fi
  ok "$name: $(head -c 160 "$work/$name.stderr")"
}

run=$work/run
"$bin" run femxdem-tiny --out "$run" >"$work/run.log" 2>&1 || die "run femxdem-tiny"

# render NAME ARGS...: the macro view of the last step into $work/NAME.png.
render() {
  local name=$1
  shift
  "$bin" render "$run" --step 3 --frame-views macro --frame-size 800x600 --out "$work/$name" "$@" \
    >"$work/$name.log" 2>&1 || { fail "render $name: $(tail -n 2 "$work/$name.log")"; return 1; }
  cp "$work/$name/frames/render_step000003.png" "$work/$name.png"
}
top() { $stats "$1" | awk '{print $4}'; }

render own || die "render without a range"
render wide --field-range=-1000:1000 || die "render --field-range -1000:1000"
a=$(top "$work/own.png")
b=$(top "$work/wide.png")
echo "most common field colour: $a of the colourful pixels on the field's own range, $b on -1000:1000"
# The colour bar (all of the map) is drawn in both; the field alone differs.
if awk -v a="$a" -v b="$b" 'BEGIN { exit !(b > 3 * a && b > 0.2) }'; then
  ok "a range wider than the data makes the field one colour ($a -> $b)"
else
  fail "--field-range -1000:1000 did not flatten the field ($a -> $b)"
fi

# The data range of eps_invariant at step 3 is inside (1e-6, 1): a log scale
# over that range colours the same values otherwise than a linear one.
render lin --field-range 1e-6:1 || die "render --field-range 1e-6:1"
render log --field-range 1e-6:1 --field-log || die "render --field-log"
if cmp -s "$work/lin.png" "$work/log.png"; then
  fail "--field-log drew the same frame as the linear scale"
else
  ok "--field-log changes the frame"
fi

expect_refusal inverted '--field-range: expected MIN:MAX' \
  render "$run" --step 3 --frame-views macro --field-range 5:1
expect_refusal not_numbers '--field-range: expected MIN:MAX' \
  render "$run" --step 3 --frame-views macro --field-range low:high
expect_refusal one_number '--field-range: expected MIN:MAX' \
  render "$run" --step 3 --frame-views macro --field-range 1:
expect_refusal not_finite '--field-range: expected MIN:MAX' \
  render "$run" --step 3 --frame-views macro --field-range nan:1
expect_refusal log_of_negative '--field-log: .*MIN > 0' \
  render "$run" --step 3 --frame-views macro --field-range=-1:1 --field-log
# s22 is compressive (negative) everywhere: no log of its own range.
expect_refusal log_of_data '--field-log: .*min > 0' \
  render "$run" --step 3 --frame-views macro --frame-field s22 --field-log
expect_refusal no_macro_view '--field-range: the frame has no macro view' \
  render "$run" --step 3 --frame-views ve --frame-gauss 1:1 --field-range 0:1

summary
