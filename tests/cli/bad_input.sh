#!/usr/bin/env bash
# Bad input gets a clear message naming the key (or line) and the allowed
# range, exit code 2, and leaves no output behind.
set -u
. "$(dirname "$0")/lib/harness.sh"

expect_error() {  # name, expected-regex, femxdem args...
  local name=$1 pattern=$2
  shift 2
  local out="$work/out-$name"
  "$bin" "$@" --out "$out" >"$work/$name.stdout" 2>"$work/$name.stderr"
  local code=$?
  if [ "$code" -ne 2 ]; then
    fail "$name: exit code $code, expected 2"; return
  fi
  if ! grep -Eq "$pattern" "$work/$name.stderr"; then
    fail "$name: message does not match /$pattern/:"; cat "$work/$name.stderr"; return
  fi
  if [ -e "$out" ]; then
    fail "$name: output folder $out was created"; return
  fi
  ok "$name: $(head -c 200 "$work/$name.stderr")"
}

small="$src/assets/scenes/cgm2-ve-small.json"
printf '{"kind": "ve-biaxial", "ve": {"discs": 100,}' >"$work/malformed.json"
expect_error malformed_json "malformed JSON" run "$work/malformed.json"
expect_error unknown_key "contact\.frction .*not a known key" run "$small" --set contact.frction=0.3
expect_error unknown_section "sparkle .*not a known key" run "$small" --set sparkle.x=1
expect_error negative_diameter "ve\.mean_diameter = -0\.001 is out of range \(0, 1000\]" run "$small" --set ve.mean_diameter=-0.001
expect_error zero_discs "ve\.discs = 0 is out of range \[16, 100000\]" run "$small" --set ve.discs=0
expect_error negative_pstar "bonds\.weak_pstar = -1 is out of range \[0, 1e\+09\]" run "$small" --set bonds.weak_pstar=-1
expect_error wrong_type "contact\.friction must be a number" run "$small" --set 'contact.friction="high"'
expect_error nan_value "sigma3 must be a number" run "$small" --set sigma3=NaN
expect_error time_step_above_critical "dem\.time_step_factor = 2 .*above the critical time step.*allowed range" run "$small" --set dem.time_step_factor=2
expect_error missing_packing "ve\.packing_file .*no such file" run "$small" --set ve.packing_file=/nonexistent/packing.txt
expect_error missing_scene "no such file, and no embedded scene" run "$work/nope.json"
expect_error bad_balance "balance: even not in \{cost,cyclic\}" run femxdem-tiny --balance even

# A packing file with a negative radius: the message names the file and line.
cat >"$work/bad-packing.txt" <<'P'
# femxdem packing v1
cell 0.01 0 0 0.01
discs 2
0.001 0.001 0.0005 -1
0.005 0.005 -0.0005 -1
bonds 0
P
expect_error negative_radius "bad-packing\.txt:5: disc radius must be in \(0, inf\)" run "$small" --set ve.packing_file="$work/bad-packing.txt"

summary
