#!/usr/bin/env bash
# What `femxdem run` leaves in its output folder (docs/reliability.md):
# bad input touches nothing; a run owns the files it writes and clears an
# earlier run's; INCOMPLETE marks (and locks) a folder being written; a
# failed run's files go to DIR/failed/ beside FAILED; a run resumed in
# another folder leaves the same files as one that never stopped.
set -u
. "$(dirname "$0")/lib/harness.sh"
files() { (cd "$1" && find . -type f | sed 's|^\./||' | sort); }

# refused NAME REGEX DIR ARGS...: exit 2, stderr matching, DIR not created.
refused() {
  local name=$1 pattern=$2 dir=$3
  shift 3
  "$bin" "$@" >"$work/$name.out" 2>"$work/$name.err"
  local code=$?
  if [ $code -ne 2 ]; then fail "$name: exit $code, expected 2: $(head -c 300 "$work/$name.err")"; return; fi
  if ! grep -Eq -- "$pattern" "$work/$name.err"; then fail "$name: message /$pattern/: $(head -c 300 "$work/$name.err")"; return; fi
  if [ -e "$dir" ]; then fail "$name: $dir was created"; return; fi
  ok "$name: $(head -c 200 "$work/$name.err")"
}

# 1. Options and outputs checked before anything is written.
refused frames_negative "--frames: e11 values are in percent, in \[0, 50\]" "$work/x" \
  run femxdem-tiny --out "$work/x" --frames -1
refused newton_log_folder "--newton-log .*its folder .* does not exist" "$work/x" \
  run femxdem-tiny --out "$work/x" --newton-log "$work/nowhere/log.csv"
echo x >"$work/file"
refused out_is_a_file "--out .*file: exists and is not a folder" "$work/file/sub" run femxdem-tiny --out "$work/file"
refused out_under_a_file "--out .*cannot be created: .*file is not a folder" "$work/file/sub" \
  run femxdem-tiny --out "$work/file/sub"
refused ve_out_is_a_file "--out .*exists and is not a folder" "$work/file/sub" run cgm2-ve-small --out "$work/file"
# /proc takes no new folder, even for root (for whom chmod makes nothing read-only).
refused out_unwritable "--out /proc/femxdem-test: .*(not writable|cannot create)" /proc/femxdem-test \
  run femxdem-tiny --out /proc/femxdem-test
refused ve_options "are for \"fem-biaxial\" scenes" "$work/x" run cgm2-ve-small --out "$work/x" --newton-log "$work/n.csv"

# 2. Memory: a mesh that cannot fit is refused before it is allocated.
if (ulimit -v 4000000; "$bin" scenes >/dev/null 2>&1); then
  (ulimit -v 4000000; "$bin" run femxdem-tiny --set macro.nx=1000 --set macro.ny=1000 --out "$work/big" \
    >"$work/big.out" 2>"$work/big.err")
  code=$?
  if [ $code -eq 2 ] && grep -q "needs about .* GB of memory, more than the .* (ulimit -v)" "$work/big.err" &&
     [ ! -e "$work/big" ]; then
    ok "1000 x 1000 mesh under ulimit -v: $(head -c 200 "$work/big.err")"
  else
    fail "1000 x 1000 mesh under ulimit -v: exit $code: $(head -c 300 "$work/big.err")"
  fi
else
  echo "skip memory limit: this build cannot start under ulimit -v (sanitizers)"
fi

# 3. A fresh run clears an earlier, longer run's files; other files stay.
"$bin" run femxdem-tiny --out "$work/own" --checkpoint-every 1 >/dev/null 2>&1 || fail "first run"
echo "my notes" >"$work/own/notes.txt"
if "$bin" run femxdem-tiny --out "$work/own" --set macro.axial_strain_target=0.0005 >/dev/null 2>&1 &&
   [ "$(ls "$work/own/vtk")" = "$(printf 'gauss_000000.vtu\ngauss_000001.vtu\nmesh_000000.vtu\nmesh_000001.vtu')" ] &&
   [ ! -e "$work/own/checkpoint.bin" ] && [ ! -e "$work/own/INCOMPLETE" ] && [ -f "$work/own/notes.txt" ]; then
  ok "a shorter run into a longer run's folder: no stale vtk step or checkpoint, notes.txt kept"
else
  fail "stale files: $(files "$work/own" | tr '\n' ' ')"
fi

# 4. A folder being written is locked: flock(1) holds INCOMPLETE as a run does.
mkdir -p "$work/busy" && touch "$work/busy/INCOMPLETE"
flock "$work/busy/INCOMPLETE" sleep 30 &
holder=$!
sleep 0.3
"$bin" run cgm2-ve-small --out "$work/busy" >"$work/busy.out" 2>"$work/busy.err"
code=$?
kill $holder 2>/dev/null; wait $holder 2>/dev/null
if [ $code -eq 2 ] && grep -q "another femxdem run is writing into this folder" "$work/busy.err"; then
  ok "a second run into a folder being written: refused"
else
  fail "locked folder: exit $code: $(head -c 300 "$work/busy.err")"
fi

# 5. A failed run: DIR holds failed/ only, with FAILED and the partial files;
#    the earlier result is not left to be mistaken for this run's.
"$bin" run femxdem-tiny --out "$work/fail" >/dev/null 2>&1 || fail "a good run before the failing one"
"$bin" run femxdem-tiny --out "$work/fail" --set macro.newton.max_iterations=1 --set macro.newton.max_cuts=0 \
  --set macro.newton.tol_force=1e-9 >"$work/fail.out" 2>"$work/fail.err"
code=$?
top=$(cd "$work/fail" && ls -A)
if [ $code -eq 3 ] && [ "$top" = failed ] && grep -q "failed: macro step 1: Newton-Raphson failed" "$work/fail/failed/FAILED" &&
   [ -f "$work/fail/failed/macro.csv" ] && [ -f "$work/fail/failed/vtk/mesh_000000.vtu" ]; then
  ok "failed run: exit 3, only failed/ left ($(files "$work/fail/failed" | tr '\n' ' '))"
else
  fail "failed run: exit $code, folder: $top; $(files "$work/fail" | tr '\n' ' ')"
fi
if "$bin" run femxdem-tiny --out "$work/fail" --set macro.axial_strain_target=0.0005 >/dev/null 2>&1 &&
   [ ! -e "$work/fail/failed" ]; then
  ok "the next good run into that folder removes failed/"
else
  fail "failed/ left after a good run"
fi

# 6. Killed (--stop-after-steps exits as kill -9 does): INCOMPLETE stays until
#    the resumed run ends. Resumed in another folder, every file equals the
#    uninterrupted run's (macro.csv but its wall_s column), fabric.csv and the
#    VE snapshots included.
snap='macro.output.ve_snapshots={"gauss":"band","eps11":[0.0005,0.0015]}'
"$bin" run femxdem-tiny --out "$work/ref" --set "$snap" >/dev/null 2>&1 || fail "reference run"
"$bin" run femxdem-tiny --out "$work/a" --set "$snap" --checkpoint-every 1 --stop-after-steps 1 >/dev/null 2>&1
[ -f "$work/a/INCOMPLETE" ] && ok "a killed run leaves INCOMPLETE" || fail "no INCOMPLETE after a kill"
if "$bin" run femxdem-tiny --set "$snap" --resume "$work/a/checkpoint.bin" --out "$work/b" >"$work/b.log" 2>&1; then
  bad=""
  for f in $(files "$work/ref"); do
    # steps.bin holds each step's measured wall time too: the unit test
    # "step journal: a resumed run's journal is the uninterrupted run's" compares the rest.
    if [ "$f" = steps.bin ]; then
      [ -s "$work/b/$f" ] || bad="$bad $f"
    elif [ "$f" = macro.csv ]; then
      cmp -s <(cut -d, -f1-8,10- "$work/ref/$f") <(cut -d, -f1-8,10- "$work/b/$f") || bad="$bad $f"
    else
      cmp -s "$work/ref/$f" "$work/b/$f" || bad="$bad $f"
    fi
  done
  extra=$(comm -13 <(files "$work/ref") <(files "$work/b"))
  if [ -z "$bad" ] && [ -z "$extra" ]; then
    ok "resumed into another folder: $(files "$work/ref" | wc -l) files identical to the uninterrupted run"
  else
    fail "resumed elsewhere: differ:$bad; extra: $extra"
  fi
  [ -f "$work/a/INCOMPLETE" ] && ok "the checkpoint's folder is left as it was" || fail "the source folder changed"
else
  fail "resume into another folder"; cat "$work/b.log"
fi
# A resume whose earlier files are gone is refused before anything is written.
rm "$work/a/fabric.csv"
refused resume_without_fabric "fabric.csv is missing for the steps up to the checkpoint" "$work/c" \
  run femxdem-tiny --set "$snap" --resume "$work/a/checkpoint.bin" --out "$work/c"

summary
