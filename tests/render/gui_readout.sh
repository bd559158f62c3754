#!/usr/bin/env bash
# Issue 35, defect 1: the hover read-out of a node field. docs/runs/cgm2 has
# 181 nodes and 200 Gauss points; the tooltip of the out-of-balance force (a
# node field) used to read the node array by Gauss-point index (points
# 181-199 past its end, 1.68e-321 and such). Opened, that field picked with
# a real click, the mouse moved over points of the last elements: each
# read-out names a node of the mesh and a value in [0, 100] % of RNORM; a
# Gauss field over the same point reads that point.
#   gui_readout.sh EXPLORER SOURCE_DIR WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
gui_work "$1" "$3"
open_committed_cgm2 "$2"
wait_for "$log" '^gp 199 at ' 300
wait_for "$log" '^field [0-9]* at .* out-of-balance' 100
read -r k x y < <(awk '$1 == "field" && /out-of-balance/ {print $2, $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 1
# Over points of elements 46-50 (points 180-199, most beyond the node count).
for gp in 199 196 190 183 181 180; do
  read -r gx gy < <(awk -v g=$gp '$1 == "gp" && $2 == g {print $4, $5; exit}' "$log")
  point_at "$gx" "$gy"
  wait_for "$log" "^hover point $gp field $k " 100
  line=$(grep "^hover point $gp field $k " "$log" | tail -1)
  echo "$line"
  set -- $line
  [ "$6" = node ] || { echo "point $gp: a node field read at a '$6'"; exit 1; }
  [ "$7" -ge 0 ] && [ "$7" -lt 181 ] || { echo "point $gp: node $7 not in the mesh's 181"; exit 1; }
  awk -v v="$9" 'BEGIN { exit !(v == v + 0 && v >= 0 && v <= 100) }' ||
    { echo "point $gp: value $9 not a share of RNORM in [0, 100]"; exit 1; }
done
# A Gauss field (field 0) over the last point reads the point itself.
read -r x y < <(awk '$1 == "field" && $2 == 0 {print $4, $5; exit}' "$log")
point_at "$x" "$y"
xdotool click 1
read -r gx gy < <(awk '$1 == "gp" && $2 == 199 {print $4, $5; exit}' "$log")
point_at "$gx" "$gy"
wait_for "$log" '^hover point 199 field 0 ' 100
grep "^hover point 199 field 0 " "$log" | tail -1 | grep -q ' gauss 199 value ' ||
  { echo "a Gauss field read elsewhere than its point"; grep '^hover' "$log"; exit 1; }
kill -TERM $pid
echo "node fields read at nodes, Gauss fields at points"
