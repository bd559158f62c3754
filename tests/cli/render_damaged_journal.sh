#!/usr/bin/env bash
# A finished run's journals, damaged or forged (issue 36, defects 2, 3 and 5;
# docs/reliability.md, "Journal damage"): `femxdem render DIR` refuses them
# with exit 2 and a message naming the file, never exit 0 on a misread and
# never exit 3 after allocating what a forged count asks for.
#  * a bit flipped in record 1 of ve_paths.bin, in a folder without
#    INCOMPLETE, is damage (it used to be read as a torn tail: step 0 drawn
#    as "the last recorded step"); with INCOMPLETE (a killed run) the same
#    bytes are a torn tail and the steps before it are used;
#  * steps.bin with a valid checksum but a node index out of range, or an
#    element or field-key count far beyond the bytes left.
set -u
. "$(dirname "$0")/lib/harness.sh"
cd "$work"
forge() { python3 "$src/tests/cli/lib/journal_forge.py" "$@"; }

refused() {  # NAME REGEX ARGS...
  local name=$1 pattern=$2
  shift 2
  timeout 120 "$bin" "$@" >"$name.out" 2>"$name.err"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit $code, expected 2: $(head -c 300 "$name.err")"; return; fi
  if ! grep -Eq -- "$pattern" "$name.err"; then fail "$name: message /$pattern/: $(head -c 300 "$name.err")"; return; fi
  ok "$name: $(head -c 200 "$name.err" | tr '\n' ' ')"
}

"$bin" run femxdem-tiny --out run >/dev/null 2>&1 || die "the reference run"
[ ! -e run/INCOMPLETE ] && [ -s run/ve_paths.bin ] && [ -s run/steps.bin ] || die "a finished run folder"

# 3. Damage in the middle of a finished run's ve_paths.bin.
cp -r run d3
forge d3/ve_paths.bin flip 1 20
refused ve_paths_damage "d3/ve_paths.bin: damaged: record 1 .*no INCOMPLETE marker" \
  render d3 --frame-gauss 3:2 --out o3
refused ve_paths_damage_step "d3/ve_paths.bin: damaged: record 1" render d3 --step 2 --frame-gauss 3:2 --out o3
touch d3/INCOMPLETE  # a killed run: the same bytes are its torn tail
timeout 120 "$bin" render d3 --frame-gauss 3:2 --out o3k >o3k.out 2>o3k.err &&
  grep -q "step 0" o3k.err && ok "a killed run's torn tail is dropped, its steps before it drawn" ||
  fail "a killed run's torn tail: $(head -c 300 o3k.err)"
# steps.bin damaged in the same way.
cp -r run d3s
forge d3s/steps.bin flip 1 20
refused steps_damage "d3s/steps.bin: damaged: record 1 .*no INCOMPLETE marker" render d3s --frame-gauss 3:2 --out o3s

# 2. steps.bin with a valid checksum and a node index out of range.
cp -r run d2
forge d2/steps.bin steps-node 99999
refused forged_node "d2/steps.bin: step record 0: element 0 refers to node 99999, allowed 0\.\." \
  render d2 --frame-gauss 3:2 --out o2

cp -r run d2f
forge d2f/steps.bin steps-short-field
refused forged_short_field "d2f/steps.bin: step record 0: field '.*' has [0-9]+ values, expected [0-9]+ \(one per" \
  render d2f --frame-gauss 3:2 --out o2f

# 5. Forged counts: refused before anything is allocated for them.
cp -r run d5
forge d5/steps.bin steps-elements $((1 << 40))
refused forged_element_count "d5/steps.bin: corrupt payload \(an array of 1099511627776 elements does not fit" \
  render d5 --frame-gauss 3:2 --out o5
cp -r run d5k
forge d5k/steps.bin steps-field-keys $((1 << 61))
refused forged_field_keys "d5k/steps.bin: corrupt payload \(an array of 2305843009213693952 elements" \
  render d5k --frame-gauss 3:2 --out o5k
summary
