#!/usr/bin/env bash
# The reproductions of issue 16 that aborted (exit 134/139) or ran silently
# wrong: each now ends with exit 2, a message naming the key or file and what
# is allowed, and no output folder.
set -u
. "$(dirname "$0")/lib/harness.sh"

refused() {  # NAME REGEX ARGS... (run with --out WORK/out-NAME appended for run)
  local name=$1 pattern=$2
  shift 2
  local out="$work/out-$name"
  if [ "$1" = run ] && [[ " $* " != *" --out "* ]]; then set -- "$@" --out "$out"; fi
  "$bin" "$@" >"$work/$name.out" 2>"$work/$name.err"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit $code, expected 2: $(head -c 300 "$work/$name.err")"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.err"; then fail "$name: message /$pattern/: $(head -c 300 "$work/$name.err")"; return; fi
  if [ -e "$out" ]; then fail "$name: $out was created"; return; fi
  ok "$name: $(head -c 160 "$work/$name.err" | tr '\n' ' ')"
}

echo '[1,2,3]' >"$work/array.json"
echo 'null' >"$work/null.json"
printf '{"kind": "ve-biaxial", "sigma3": 1e400}' >"$work/huge.json"
printf '{"kind": "ve-biaxial", "seed": 1, "seed": 7}' >"$work/twice.json"
{ printf '{"kind": "ve-biaxial", "ve": {"discs": '; head -c 100000 /dev/zero | tr '\0' '['; head -c 100000 /dev/zero | tr '\0' ']'; printf '}}'; } >"$work/deep.json"
mkdir "$work/folder"
refused array_scene "array.json: the scene must be a JSON object" run "$work/array.json"
refused null_scene "null.json: the scene must be a JSON object .*null" run "$work/null.json"
refused huge_number "huge.json: sigma3: 1e400 is too large for a number" run "$work/huge.json"
refused duplicate_key "twice.json: seed: given twice" run "$work/twice.json"
refused deep_nesting "deep.json: ve.discs.*nested deeper than 64 levels" run "$work/deep.json"
refused null_set "--set ve.discs=null: null is not a value" run cgm2-ve-small --set ve.discs=null
refused folder_scene "scene .*folder: is a folder, not a scene file" run "$work/folder"
refused folder_packing "ve.packing_file = .*folder\": is a folder" run cgm2-ve-small --set ve.packing_file="$work/folder"
refused folder_checkpoint "checkpoint .*folder: is a folder, not a checkpoint file" run femxdem-tiny --resume "$work/folder"
refused folder_render "checkpoint .*folder: is a folder, not a checkpoint file" render "$work/folder"
echo x >"$work/file"
refused out_file "--out .*file: exists and is not a folder" run femxdem-tiny --out "$work/file"
refused tiny_increment "test.strain_increment = 1e-300 gives .* increments .*allowed range \[1e-08, 0.01\]" \
  run cgm2-ve-small --set test.strain_increment=1e-300
refused tiny_load_step "macro.load_step = 1e-300 gives .* load steps .*allowed range" \
  run femxdem-tiny --set macro.load_step=1e-300
refused tiny_sigma3 "sigma3 = 4.94066e-324 is out of range \[0.001, 1e\+12\]" run cgm2-ve-small --set sigma3=5e-324
grep -q "time_step_factor =" "$work/tiny_sigma3.err" && fail "tiny_sigma3 blames time_step_factor"
# Issue 36: a sigma3 whose forces underflow (q/sigma3 = 0 on every row, a
# force ratio of 0) is refused by its range, for a VE and a macro scene.
refused underflow_sigma3 "sigma3 = 1e-200 is out of range \[0.001, 1e\+12\]" \
  run cgm2-ve-small --set sigma3=1e-200 --set test.axial_strain=0.002
refused underflow_sigma3_macro "sigma3 = 1e-300 is out of range \[0.001, 1e\+12\]" run femxdem-tiny --set sigma3=1e-300
refused underflow_sigma3_elastic "sigma3 = 1e-200 is out of range" run elastic-biaxial --set sigma3=1e-200
# ve.discs = 2 was inside its range and always ended with exit 3 ("periodic
# cell too thin"): the range is now one that runs.
refused few_discs "ve.discs = 2 is out of range \[16, 100000\]" run cgm2-ve-small --set ve.discs=2
"$bin" run cgm2-ve-small --set ve.discs=16 --out "$work/sixteen" >/dev/null 2>"$work/sixteen.err" &&
  ok "ve.discs = 16 runs" || fail "ve.discs = 16: $(tail -c 300 "$work/sixteen.err")"
# A NUL byte after the scene's object ended the parse silently.
{ cat "$src/assets/scenes/cgm2-ve-small.json"; printf '\0 garbage }}}'; } >"$work/nul.json"
refused nul_after_object "nul.json: a NUL byte at byte [0-9]+ \(line [0-9]+\)" run "$work/nul.json"
printf '{"kind": "ve-biaxial", "seed"\0: 1}' >"$work/nul_inside.json"
refused nul_inside_object "nul_inside.json: a NUL byte at byte 29 \(line 1\)" run "$work/nul_inside.json"

# A packing with a NaN radius, and one with 1e999: named as such.
"$bin" prepare cgm2-ve-small --set ve.discs=20 --out "$work/p.txt" >/dev/null 2>&1 || fail "prepare"
awk 'NR==4 { $3 = "nan" } { print }' "$work/p.txt" >"$work/nan.txt"
awk 'NR==4 { $3 = "1e999" } { print }' "$work/p.txt" >"$work/inf.txt"
refused nan_radius "nan.txt:4: disc radius r 'nan' is not a finite number" run cgm2-ve-small --set ve.packing_file="$work/nan.txt"
refused inf_radius "inf.txt:4: disc radius r '1e999' is not a finite number" run cgm2-ve-small --set ve.packing_file="$work/inf.txt"
# Radii that do not fit the cell are named as such, not blamed on sigma3 and
# dem.density; a binary file's bytes are shown escaped (issue 36, defect 12).
awk 'NR==4 { $3 = "1e300" } { print }' "$work/p.txt" >"$work/big_r.txt"
awk 'NR==4 { $3 = "1e-200" } { print }' "$work/p.txt" >"$work/small_r.txt"
refused huge_radius "big_r.txt:4: disc radius r = 1e\+300 m is out of range \[.*\] m" run cgm2-ve-small --set ve.packing_file="$work/big_r.txt"
refused tiny_radius "small_r.txt:4: disc radius r = 1e-200 m is out of range" run cgm2-ve-small --set ve.packing_file="$work/small_r.txt"
grep -q "sigma3\|dem.density" "$work/huge_radius.err" "$work/tiny_radius.err" && fail "a radius is blamed on sigma3 or dem.density"
printf '\x7fELF\x02\x01\x01\xff\xfe garbage\n' >"$work/binary.txt"
refused binary_packing "binary.txt:1: expected 'cell', found '\\\\x7fELF\\\\x02" run cgm2-ve-small --set ve.packing_file="$work/binary.txt"
LC_ALL=C grep -q $'[\x80-\xff\x01-\x08]' "$work/binary_packing.err" && fail "binary_packing: raw bytes in the message"

# A checkpoint whose payload-size field is 2^64 - 16.
"$bin" run elastic-biaxial --out "$work/el" --checkpoint-every 1 --stop-after-steps 1 >/dev/null 2>&1
cp "$work/el/checkpoint.bin" "$work/size.bin"
printf '\xf0\xff\xff\xff\xff\xff\xff\xff' | dd of="$work/size.bin" bs=1 seek=20 conv=notrunc status=none
refused payload_size "size.bin: truncated .*a payload of 18446744073709551600 bytes" \
  run elastic-biaxial --resume "$work/size.bin"

summary
