#!/usr/bin/env bash
# Branching (run/branch.hpp): `femxdem run --resume CKPT --branch --out NEW`
# continues a checkpoint's run with changed Newton settings into a new folder.
# A branch that changes nothing is the uninterrupted run (macro.csv without
# its wall_s column); a changed setting is recorded in branch.json and
# scene.json; the parent folder is never written; anything but macro.newton.*
# is refused naming the key, as are a missing parent scene.json and --out
# pointing at the parent. The branch's own checkpoints resume as usual.
set -u
. "$(dirname "$0")/lib/harness.sh"
cd "$work"
csv() { cut -d, -f1-8,10- "$1"; }  # macro.csv without wall_s
hash_dir() { (cd "$1" && find . -type f | sort | xargs sha256sum); }

"$bin" run femxdem-tiny --out full >/dev/null 2>&1 || die "reference run"
"$bin" run femxdem-tiny --out a --checkpoint-every 1 --stop-after-steps 1 >/dev/null 2>&1
[ -f a/checkpoint.bin ] || die "parent checkpoint at step 1"
before=$(hash_dir a)

if "$bin" run femxdem-tiny --resume a/checkpoint.bin --branch --out same >/dev/null 2>&1 &&
  cmp -s <(csv full/macro.csv) <(csv same/macro.csv) &&
  python3 -c 'import json,sys; j=json.load(open("same/branch.json")); sys.exit(not (j["changes"] == [] and j["parent_step"] == 1))'; then
  ok "a branch that changes nothing is the uninterrupted run"
else
  fail "a branch that changes nothing is the uninterrupted run"
fi

if "$bin" run femxdem-tiny --resume a/checkpoint.bin --branch --out b --checkpoint-every 1 \
  --set macro.newton.max_cuts=5 --set macro.newton.max_iterations=44 >b.log 2>&1 &&
  grep -q 'branch: macro.newton.max_cuts = 5 (was ' b.log &&
  python3 - <<'PY'
import json, sys
j = json.load(open("b/branch.json"))
keys = sorted(c["key"] for c in j["changes"])
s = json.load(open("b/scene.json"))
sys.exit(not (keys == ["macro.newton.max_cuts", "macro.newton.max_iterations"]
              and s["macro"]["newton"]["max_iterations"] == 44))
PY
then
  ok "changed Newton settings are recorded in branch.json and scene.json"
else
  fail "changed Newton settings are recorded in branch.json and scene.json"
  cat b.log
fi
# Its VEs replay (docs/replay.md): the journal holds the parent's steps, then its own.
# (A build without the headless renderer, as the debug-asan preset, skips it.)
if "$bin" render b --step 3 --frame-gauss 3:2 --out b_replay >b_replay.log 2>&1 &&
  [ -n "$(find b_replay -name '*.png' | head -1)" ]; then
  ok "the branch's VEs replay from its folder"
elif grep -q "built without the renderer" b_replay.log; then
  echo "skip the branch's VEs replay from its folder (no renderer in this build)"
else
  fail "the branch's VEs replay from its folder"
  cat b_replay.log
fi
cmp -s full/ve_paths.bin same/ve_paths.bin && ok "an unchanged branch's ve_paths.bin is the uninterrupted run's" ||
  fail "an unchanged branch's ve_paths.bin is the uninterrupted run's"
[ "$(hash_dir a)" = "$before" ] && ok "the parent folder is untouched" || fail "the parent folder is untouched"

# The branch's checkpoint is its own scene's: a plain resume of it works.
rm -rf b2 && cp -r b b2 && rm -f b2/INCOMPLETE
if "$bin" run femxdem-tiny --resume b2/checkpoint.bin --set macro.newton.max_cuts=5 \
  --set macro.newton.max_iterations=44 >/dev/null 2>&1; then
  ok "the branch's checkpoint resumes"
else
  fail "the branch's checkpoint resumes"
fi

# A branch stopped and resumed into another folder is still a branch: its
# branch.json comes along (issue 36, defect 8: it was lost).
"$bin" run femxdem-tiny --resume a/checkpoint.bin --branch --out bs --checkpoint-every 1 \
  --set macro.newton.max_cuts=5 --stop-after-steps 2 >/dev/null 2>&1
[ -f bs/checkpoint.bin ] && [ -f bs/branch.json ] || fail "a stopped branch with its checkpoint"
if "$bin" run femxdem-tiny --resume bs/checkpoint.bin --out bs2 --set macro.newton.max_cuts=5 \
  >bs2.log 2>&1 && cmp -s bs/branch.json bs2/branch.json; then
  ok "a resumed branch keeps its branch.json"
else
  fail "a resumed branch keeps its branch.json: $(ls bs2 2>&1 | tr '\n' ' ') $(tail -c 300 bs2.log)"
fi

refuse() {  # NAME REGEX ARGS...: exit 2, the message, no output folder
  local name=$1 pattern=$2
  shift 2
  rm -rf refused
  "$bin" run femxdem-tiny "$@" >refuse.log 2>&1
  local rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$pattern" refuse.log && [ ! -e refused ]; then
    ok "$name"
  else
    fail "$name (exit $rc)"
    cat refuse.log
  fi
}
refuse "a changed load step is refused, naming the key" '"macro.load_step" differs' \
  --resume a/checkpoint.bin --branch --out refused --set macro.load_step=0.00025
refuse "a changed physics key is refused, naming the key" '"contact.friction" differs' \
  --resume a/checkpoint.bin --branch --out refused --set contact.friction=0.3
refuse "--branch without --out is refused" 'needs --resume CHECKPOINT and --out' \
  --resume a/checkpoint.bin --branch
mkdir -p lonely && cp a/checkpoint.bin lonely/
refuse "a checkpoint without its folder's scene.json is refused" 'lonely/scene.json' \
  --resume lonely/checkpoint.bin --branch --out refused
refuse "--out inside the parent's folder is refused" "is inside the checkpoint's folder" \
  --resume a/checkpoint.bin --branch --out a/vtk
[ "$(hash_dir a)" = "$before" ] && [ ! -e a/vtk/branch.json ] && ok "a branch into a/vtk writes nothing in a" ||
  fail "a branch into a/vtk wrote into the parent"
rm -rf refuse.log
"$bin" run femxdem-tiny --resume a/checkpoint.bin --branch --out a >refuse.log 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "is the checkpoint's folder" refuse.log && [ "$(hash_dir a)" = "$before" ] &&
  ok "--out at the parent's folder is refused" || fail "--out at the parent's folder is refused (exit $rc)"
summary
