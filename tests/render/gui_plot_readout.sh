#!/usr/bin/env bash
# Issue 35 item 4, instruments: the read-out of plot values under the
# cursor. femxdem-tiny run headless and opened with element 3, gp 2
# selected (at its last step, 3). The mouse is moved with xdotool across
# the axes of the global response plot and of the Newton plot (their
# rectangles from the event log, "plot K axes at X Y size W H"): each
# read-out ("hover plot K series S index I x X y Y at PX PY mouse MX MY") must be a
# data point of the run's own files: on the global plot, (X, Y) a row of
# macro.csv (100 eps11 and q_over_sigma3, or 100 eps_v); on the Newton plot
# of step 3, Y its iteration X's force_ratio or disp_ratio in the run's
# --newton-log (a log axis: the value, not its log10), or a tolerance.
# Moving left to right reads points left to right; the mouse put on the
# point read reads that same point.
#   gui_plot_readout.sh EXPLORER FEMXDEM WORKDIR
set -euo pipefail
[ "${1:-}" != "--inner" ] && exec xvfb-run -a -s "-screen 0 1280x1024x24" bash "$0" --inner "$@"
shift
. "$(dirname "$0")/lib/gui_harness.sh"
femxdem=$2
rm -rf "$3"
gui_work "$1" "$3"
"$femxdem" run femxdem-tiny --out "$work/run" --newton-log "$work/newton.csv" >/dev/null 2>&1 ||
  { echo "femxdem run femxdem-tiny --newton-log failed"; exit 1; }

open_tiny_run 3:2
# The seven plots (the polar plot comes with the replayed VE): their final cells.
wait_for "$log" '^plots 7 point 9 ' 300
wait_for "$log" '^plot 6 axes at ' 200
focus_explorer
: >"$work/readouts.txt"
for k in 0 1; do
  read -r x y w h < <(grep "^plot $k axes at " "$log" | tail -1 | awk '{print $5, $6, $8, $9}')
  for f in 0.1 0.35 0.6 0.85; do
    px=$(awk -v x="$x" -v w="$w" -v f="$f" 'BEGIN {printf "%d", x + f * w}')
    py=$((y + h / 2))
    n=$(grep -c "^hover plot $k " "$log" || true)
    point_at "$px" "$py"
    wait_count "$log" "^hover plot $k " $((n + 1)) 100 || { echo "no read-out of plot $k at $px $py"; exit 1; }
    line=$(grep "^hover plot $k " "$log" | tail -1)
    echo "$line" | tee -a "$work/readouts.txt"
    # On the point read: the same point.
    read -r qx qy < <(echo "$line" | awk '{print $13, $14}')
    if [ "$qx $qy" != "$px $py" ]; then
      point_at "$qx" "$qy"
      wait_for "$log" "^hover plot $k .* mouse $qx $qy\$" 100
      same=$(grep "^hover plot $k .* mouse $qx $qy\$" "$log" | tail -1 | awk '{print $5, $7}')
      [ "$same" = "$(echo "$line" | awk '{print $5, $7}')" ] || { echo "at the point read ($qx $qy): $same"; exit 1; }
    fi
  done
done
kill -TERM $pid
python3 - "$work/run" "$work/readouts.txt" "$work/newton.csv" <<'PY'
import csv, json, math, sys
run, readouts, newton_csv = sys.argv[1], sys.argv[2], sys.argv[3]
rows = list(csv.DictReader(open(f"{run}/macro.csv")))
newton = [r for r in csv.DictReader(open(newton_csv)) if int(r["step"]) == 3]
close = lambda a, b, rel=1e-6: math.isclose(a, b, rel_tol=rel, abs_tol=1e-12)
last_x = {0: -math.inf, 1: -math.inf}
for line in open(readouts).read().splitlines():
    t = line.split()
    k, s, i, x, y = int(t[2]), int(t[4]), int(t[6]), float(t[8]), float(t[10])
    assert x >= last_x[k], f"plot {k}: read x {x} left of the last one {last_x[k]}"
    last_x[k] = x
    if k == 0:
        hits = [r for r in rows if close(100 * float(r["eps11"]), x) and
                (close(float(r["q_over_sigma3"]), y) or close(100 * float(r["eps_v"]), y))]
        assert hits, f"global plot: ({x}, {y}) is no row of macro.csv"
    else:
        assert y > 0, f"Newton plot: y {y} is a log10, not a ratio"
        # The series: FNORM/RNORM, UNORM/DNORM per iteration, the two tolerances.
        newton_cfg = json.load(open(f"{run}/scene.json"))["macro"].get("newton", {})
        if s == 0:
            ok = close(float(newton[i]["force_ratio"]), y, 1e-4) and x == i + 1
        elif s == 1:
            ok = close(float(newton[i]["disp_ratio"]), y, 1e-4) and x == i + 1
        else:
            ok = any(close(newton_cfg.get(t, -1), y) for t in ("tol_force", "tol_disp"))
        assert ok, f"Newton plot: series {s} point {i} ({x}, {y}) is not step 3's in newton.csv"
print(f"{len(open(readouts).read().splitlines())} read-outs: data points of macro.csv and newton.csv")
PY
echo "plot read-outs under the cursor are the run's data"
