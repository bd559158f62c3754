#!/usr/bin/env bash
# femxdem-explorer's options are checked before any window (issue 36,
# defect 9): a bad value ends it with exit 2 and a reason naming the option
# and what it allows. They used to be taken as they came: --select
# 1073741825:2 overflowed into element 1, --select 99:1 on a run folder of 8
# elements showed "element 99", --size 100000x100000 gave an X error, --size
# abc printed the usage without a reason, --quit-after abc never quit, and
# --screenshot FOLDER ended with exit 0 and no file.
#   gui_options.sh EXPLORER FEMXDEM WORKDIR
set -uo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1024x768x24" bash "$0" --inner "$@"
shift
exe=$1
femxdem=$2
work=$3
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
rm -rf "$work"
mkdir -p "$work/folder"
"$femxdem" run femxdem-tiny --out "$work/run" >/dev/null 2>&1 || { echo "FAIL the reference run"; exit 1; }
failed=0

refused() {  # NAME REGEX ARGS...: exit 2 within 60 s, the reason on stderr
  local name=$1 pattern=$2
  shift 2
  timeout 60 "$exe" "$@" >"$work/$name.out" 2>"$work/$name.err"
  local code=$?
  if [ $code -eq 2 ] && grep -Eq -- "$pattern" "$work/$name.err"; then
    echo "ok   $name: $(head -c 200 "$work/$name.err")"
  else
    echo "FAIL $name: exit $code, expected 2 and /$pattern/: $(head -c 300 "$work/$name.err")"
    failed=$((failed + 1))
  fi
}
q=(--quit-after 5)  # an old build that took the option quits on its own
refused select_overflow "--select '1073741825:2': wants ELEMENT:GP" --open "$work/run" --select 1073741825:2 "${q[@]}"
refused select_beyond_run "--select: the run has 8 elements" --open "$work/run" --select 99:1 "${q[@]}"
refused select_text "--select 'a:b': wants ELEMENT:GP" --open "$work/run" --select a:b "${q[@]}"
refused size_huge "--size '100000x100000': wants WIDTHxHEIGHT, width in \[320, 8192\]" \
  --open "$work/run" --size 100000x100000 "${q[@]}"
refused size_text "--size 'abc': wants WIDTHxHEIGHT" --open "$work/run" --size abc "${q[@]}"
refused quit_after_text "--quit-after 'abc': wants seconds" --open "$work/run" --quit-after abc
refused screenshot_folder "--screenshot '.*folder': exists and is a folder" \
  --open "$work/run" --screenshot "$work/folder" "${q[@]}"
refused screenshot_no_folder "--screenshot '.*': its folder .*missing does not exist" \
  --open "$work/run" --screenshot "$work/missing/shot.png" "${q[@]}"
refused steps_text "--screenshot-after-steps 'x': wants a step count" --open "$work/run" --screenshot-after-steps x "${q[@]}"
refused ui_scale_text "--ui-scale 'big': wants a number in \[0.5, 4\]" --open "$work/run" --ui-scale big "${q[@]}"
refused ui_scale_high "--ui-scale '5': wants a number in \[0.5, 4\]" --open "$work/run" --ui-scale 5 "${q[@]}"
refused ui_scale_low "--ui-scale '0.25': wants a number in \[0.5, 4\]" --open "$work/run" --ui-scale 0.25 "${q[@]}"
refused ui_scale_nan "--ui-scale 'nan': wants a number in \[0.5, 4\]" --open "$work/run" --ui-scale nan "${q[@]}"
echo "$failed failed"
[ $failed -eq 0 ]
