#!/usr/bin/env bash
# Output paths (issue 36, defects 1 and 7; docs/reliability.md, "Output
# paths"): an output that exists and is not a regular file (a FIFO, a
# symlink, a folder in a file's place) is refused with exit 2 and a message
# naming it, and is left as it was: the atomic writers used to rename their
# temporary over it (a FIFO became a regular file, a symlink was replaced
# instead of its target written). And --newton-log may not be the scene, the
# checkpoint resumed from, or one of the run's own files.
# No device is used: a test must never be able to replace one.
set -u
. "$(dirname "$0")/lib/harness.sh"
cd "$work"

# refused NAME REGEX ARGS...: exit 2 within 60 s, the message on stderr.
refused() {
  local name=$1 pattern=$2
  shift 2
  timeout 60 "$bin" "$@" >"$name.out" 2>"$name.err"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit $code, expected 2: $(head -c 300 "$name.err")"; return 1; fi
  if ! grep -Eq -- "$pattern" "$name.err"; then fail "$name: message /$pattern/: $(head -c 300 "$name.err")"; return 1; fi
  ok "$name: $(head -c 200 "$name.err" | tr '\n' ' ')"
}
small=(cgm2-ve-small --set ve.discs=20)

# prepare --out: a FIFO stays a FIFO; a symlink stays one, its target unchanged.
mkfifo fifo
refused prepare_fifo "--out fifo: exists and is a FIFO, not a regular file" prepare "${small[@]}" --out fifo
[ -p fifo ] && ok "the FIFO is still a FIFO" || fail "the FIFO was replaced"
echo keep >target.txt
ln -s target.txt link.txt
refused prepare_symlink "--out link.txt: exists and is a symlink" prepare "${small[@]}" --out link.txt
[ -L link.txt ] && [ "$(cat target.txt)" = keep ] && ok "the symlink and its target are untouched" ||
  fail "the symlink or its target was replaced"
mkdir folder.txt
refused prepare_folder "--out folder.txt: is a folder" prepare "${small[@]}" --out folder.txt
# A regular file is still replaced, as before.
echo old >packing.txt
timeout 60 "$bin" prepare "${small[@]}" --out packing.txt >/dev/null 2>&1 && ! grep -qx old packing.txt &&
  ok "a regular --out file is replaced" || fail "a regular --out file is replaced"

# run --out DIR: any file the run writes there, FIFO or symlink, is refused
# before anything is written (no INCOMPLETE, no scene.json).
run_refused() {  # NAME REGEX SETUP: SETUP prepares folder d/, then the run
  local name=$1 pattern=$2 setup=$3
  rm -rf d && mkdir d && (cd d && eval "$setup")
  local before
  before=$(cd d && find . | sort)
  refused "$name" "$pattern" run femxdem-tiny --out d || return
  [ "$(cd d && find . | sort)" = "$before" ] && ok "$name: nothing written" ||
    fail "$name: the folder was written: $(ls d)"
}
run_refused run_fifo_csv "d/macro.csv: exists and is a FIFO" 'mkfifo macro.csv'
[ -p d/macro.csv ] && ok "d/macro.csv is still a FIFO" || fail "d/macro.csv was replaced"
run_refused run_symlink_checkpoint "d/checkpoint.bin: exists and is a symlink" \
  'echo keep >../ck_target; ln -s ../ck_target checkpoint.bin'
[ "$(cat ck_target)" = keep ] && ok "the symlink's target is untouched" || fail "the symlink's target was written"
run_refused run_fifo_journal "d/steps.bin: exists and is a FIFO" 'mkfifo steps.bin'
run_refused run_fifo_marker "d/INCOMPLETE: exists and is a FIFO" 'mkfifo INCOMPLETE'
run_refused run_symlink_vtk "d/vtk is a symlink, not a folder" 'mkdir ../elsewhere; ln -s ../elsewhere vtk'
run_refused run_fifo_vtu "d/vtk/mesh_000000.vtu: exists and is a FIFO" 'mkdir vtk; mkfifo vtk/mesh_000000.vtu'
# A ve-biaxial run's files too.
rm -rf v && mkdir v && mkfifo v/ve.csv
refused run_ve_fifo "v/ve.csv: exists and is a FIFO" run "${small[@]}" --out v
[ -p v/ve.csv ] && ok "v/ve.csv is still a FIFO" || fail "v/ve.csv was replaced"

# --newton-log: a FIFO, the scene, the checkpoint, a file of the run.
refused newton_log_fifo "--newton-log fifo: exists and is a FIFO" run femxdem-tiny --out n1 --newton-log fifo
[ ! -e n1 ] && ok "newton_log_fifo: no output folder" || fail "newton_log_fifo: n1 was created"
cp "$src/assets/scenes/femxdem-tiny.json" scene.json
cp scene.json scene.orig
refused newton_log_scene "--newton-log scene.json: is the scene file" run scene.json --out n2 --newton-log scene.json
cmp -s scene.json scene.orig && ok "the scene file is untouched" || fail "the scene file was overwritten"
mkdir n3
refused newton_log_run_file "--newton-log n3/macro.csv: is one of the files the run writes" \
  run femxdem-tiny --out n3 --newton-log n3/macro.csv
"$bin" run femxdem-tiny --out k --checkpoint-every 1 --stop-after-steps 1 >/dev/null 2>&1
[ -f k/checkpoint.bin ] || die "a killed run's checkpoint"
cp k/checkpoint.bin ck.orig
refused newton_log_checkpoint "--newton-log k/checkpoint.bin: is the checkpoint resumed from" \
  run femxdem-tiny --resume k/checkpoint.bin --newton-log k/checkpoint.bin
cmp -s k/checkpoint.bin ck.orig && ok "the checkpoint is untouched" || fail "the checkpoint was overwritten"
refused newton_log_parent_file "--newton-log k/ve_paths.bin: is one of the files" \
  run femxdem-tiny --resume k/checkpoint.bin --out k2 --newton-log k/ve_paths.bin
# A log beside the run's files, but not one of them, is fine.
timeout 300 "$bin" run femxdem-tiny --out n4 --newton-log n4-newton.csv >/dev/null 2>&1 &&
  [ -s n4-newton.csv ] && ok "a --newton-log of its own name is written" ||
  fail "a --newton-log of its own name is written"

# report: report.md (and the other files it writes) as a FIFO.
mkdir rep && mkfifo rep/report.md
refused report_fifo "rep/report.md: exists and is a FIFO" report n4 --out rep
[ -p rep/report.md ] && ok "rep/report.md is still a FIFO" || fail "rep/report.md was replaced"
# bench solver: its solver.md, checked before its two runs.
mkdir bs && mkfifo bs/solver.md
refused bench_solver_fifo "bs/solver.md: exists and is a FIFO" bench solver --scene femxdem-tiny --out bs
[ -p bs/solver.md ] && [ ! -e bs/a ] && ok "bs/solver.md is still a FIFO, no run made" ||
  fail "bench solver: bs/solver.md replaced or a run made"
summary
