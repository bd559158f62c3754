#!/usr/bin/env bash
# Issue 35 item 4, instruments: the read-out of a disc and its contact under
# the cursor in the VE view. femxdem-tiny run headless with a VE snapshot of
# element 3, gp 2 at its last step (macro.output.ve_snapshots: the run's own
# file of that VE, with every force-carrying contact's i, j, fn, ft and
# bond), then opened with that point selected (its VE replayed to the last
# step). The mouse is moved with xdotool over discs the event log places
# ("ve disc point 9 disc D at X Y"): each read-out ("hover ve point 9 disc D
# r R m, N contacts, ...; contact I-J fn FN N ft FT N BOND") must name that
# disc, its number of contacts, and a contact whose fn, ft and bond are the
# snapshot file's for that pair.
#   gui_ve_readout.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
femxdem=$2
rm -rf "$3"
gui_work "$1" "$3"
"$femxdem" run femxdem-tiny --out "$work/run" \
  --set 'macro.output.ve_snapshots={"gauss": ["3:2"], "eps11": [0.0015]}' >/dev/null 2>&1 ||
  { echo "femxdem run femxdem-tiny with a VE snapshot failed"; exit 1; }
snapshot=$(ls "$work"/run/ve/ve_eps*_e3_gp2.txt | head -1)
[ -s "$snapshot" ] || { echo "no VE snapshot of element 3, gp 2"; exit 1; }

open_tiny_run 3:2
wait_count "$log" '^ve disc point 9 disc [0-9]* at ' 6 300
focus_explorer
: >"$work/readouts.txt"
while read -r d x y; do
  point_at "$x" "$y"
  wait_for "$log" "^hover ve point 9 disc $d " 100
  grep "^hover ve point 9 disc $d " "$log" | tail -1 | tee -a "$work/readouts.txt"
done < <(awk '$1 == "ve" && $2 == "disc" && $4 == 9 {print $6, $8, $9}' "$log" | head -6)
kill -TERM $pid
python3 - "$snapshot" "$work/readouts.txt" <<'PY'
import math, re, sys
snap, readouts = sys.argv[1], sys.argv[2]
lines = open(snap).read().split("\n")
at = next(k for k, l in enumerate(lines) if l.startswith("contacts "))
contacts = []
for l in lines[at + 1 : at + 1 + int(lines[at].split()[1])]:
    i, j, shx, shy, fn, ft, m, bond = l.split()
    contacts.append((int(i), int(j), float(fn), float(ft), int(bond)))
pat = re.compile(r"^hover ve point 9 disc (\d+) r \S+ m, (\d+) contacts, \d+ broken bonds; "
                 r"contact (\d+)-(\d+) fn (\S+) N ft (\S+) N (strong bond|weak bond|no bond|broken bond)$")
checked = 0
for line in open(readouts).read().splitlines():
    m = pat.match(line)
    if not m:
        assert "no force-carrying contact" in line, f"not a read-out: {line}"
        d = int(line.split()[5])
        assert not any(d in (c[0], c[1]) for c in contacts), f"disc {d}: the snapshot has contacts"
        continue
    d, n, i, j = (int(m.group(k)) for k in (1, 2, 3, 4))
    fn, ft, bond = float(m.group(5)), float(m.group(6)), m.group(7)
    mine = [c for c in contacts if d in (c[0], c[1])]
    assert n == len(mine), f"disc {d}: {n} contacts read out, the snapshot has {len(mine)}"
    assert d in (i, j), f"disc {d}: the contact {i}-{j} is not the disc's"
    pair = [c for c in contacts if (c[0], c[1]) == (i, j)]
    assert pair, f"contact {i}-{j} is not in the snapshot"
    c = pair[0]
    assert math.isclose(fn, c[2], rel_tol=1e-5, abs_tol=1e-9), f"{i}-{j}: fn {fn}, snapshot {c[2]}"
    assert math.isclose(ft, c[3], rel_tol=1e-5, abs_tol=1e-9), f"{i}-{j}: ft {ft}, snapshot {c[3]}"
    assert (c[4] >= 0) == (bond in ("strong bond", "weak bond")), f"{i}-{j}: {bond}, snapshot bond {c[4]}"
    assert math.isclose(abs(fn), max(abs(x[2]) for x in mine), rel_tol=1e-5), f"disc {d}: not its largest |fn| at its centre"
    checked += 1
assert checked >= 3, f"only {checked} read-outs with a contact"
print(f"{checked} read-outs: the disc, its contact count and its strongest contact's fn, ft, bond = the VE snapshot's")
PY
echo "the VE read-out under the cursor is the run's VE snapshot"
