#!/usr/bin/env bash
# The two-strategy comparison of `femxdem bench solver` over several packings
# (docs/solver.md "Over packings"): for each seed, A = the scene as it is and
# B = the same with half the load step (both converge every step; the CTO at
# every iteration does not on every packing), then one report over all the
# runs, whose ensembles (A, B) give the mean curves and the seed scatter, and
# the strategies' mean-curve gap against that scatter.
#   bash bench/solver-seeds.sh OUT [--scene S] [--seeds 1,2,3,4,5] [--set KEY=V ...] [--b KEY=V ...]
# --set changes both strategies (e.g. driver.fixed_relax_steps=0: relaxation
# to rest), --b only B (default: macro.load_step=0.001).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || { echo "usage: bash bench/solver-seeds.sh OUT [--scene S] [--seeds 1,2,3,4,5] [--set KEY=V ...] [--b KEY=V ...]" >&2; exit 2; }
root=$1
shift
scene=cgm2-teaching
seeds=1,2,3,4,5
b=()
both=()
while [ $# -gt 0 ]; do
  case $1 in
    --scene) scene=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --b) b+=(--b "$2"); shift 2 ;;
    --set) both+=(--a "$2" --b "$2"); shift 2 ;;
    *) echo "solver-seeds: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ ${#b[@]} -eq 0 ] && b=(--b macro.load_step=0.001)
bin=${FEMXDEM_BIN:-build/headless/femxdem}
mkdir -p "$root"
IFS=, read -r -a seed_list <<<"$seeds"
dirs_a=()
dirs_b=()
for s in "${seed_list[@]}"; do
  out=$root/s$s
  # done: each strategy has its run, or stopped for good (failed/: a step
  # that cannot converge, whose converged steps still count below).
  done_run() { [ -f "$out/$1/macro.csv" ] || [ -f "$out/$1/failed/FAILED" ]; }
  if ! done_run a || ! done_run b; then
    "$bin" bench solver --scene "$scene" --out "$out" --a "seed=$s" --b "seed=$s" "${both[@]}" "${b[@]}" >"$root/s$s.log" 2>&1 ||
      echo "solver-seeds: seed $s: exit $? (see $root/s$s.log)"
  fi
  # bench solver writes A and B in full; name them for the ensemble report.
  for x in a b; do
    if [ -f "$out/$x/macro.csv" ]; then
      ln -sfn "s$s/$x" "$root/$x-s$s"
    elif [ -f "$out/$x/failed/macro.csv" ]; then
      ln -sfn "s$s/$x/failed" "$root/$x-s$s"
    else
      continue
    fi
    if [ $x = a ]; then dirs_a+=("$root/$x-s$s"); else dirs_b+=("$root/$x-s$s"); fi
  done
done
"$bin" report "${dirs_a[@]}" "${dirs_b[@]}" --out "$root/report" --eps 1,3,6 --allow-incomplete >"$root/report.log" 2>&1
python3 - "$root/report/observables.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
# label x-sN: strategy x (a or b), packing N. Curves are compared packing by
# packing; the means at each strain are over the packings that both
# strategies reach there (a run that stopped counts up to its last step).
curves = {}
for r in runs:
    x, seed = r["label"].split("-s")
    curves[(x, int(seed))] = r["curve"]
seeds = sorted({s for (_, s) in curves})
def interp(xs, ys, x0):
    for k in range(len(xs) - 1):
        if xs[k] <= x0 <= xs[k + 1]:
            t = (x0 - xs[k]) / (xs[k + 1] - xs[k]) if xs[k + 1] > xs[k] else 0
            return ys[k] + t * (ys[k + 1] - ys[k])
    return None
def mean_sd(v):
    m = sum(v) / len(v) if v else float("nan")
    sd = (sum((x - m) ** 2 for x in v) / (len(v) - 1)) ** 0.5 if len(v) > 1 else float("nan")
    return m, sd
stopped = [f"{x.upper()} packing {s} (to {100 * c['eps11'][-1]:.2f} %)" for (x, s), c in sorted(curves.items())
           if c["eps11"] and c["eps11"][-1] < 0.0595]
print("| e11 [%] | mean q/s3 A (std) | mean q/s3 B (std) | packings | |A - B| / mean | largest single-packing |A - B| / max |")
print("|---|---|---|---|---|---|")
worst = 0
for k in range(1, 31):
    e = 0.002 * k
    pairs = []
    for s in seeds:
        if ("a", s) in curves and ("b", s) in curves:
            qa = interp(curves[("a", s)]["eps11"], curves[("a", s)]["q_over_sigma3"], e)
            qb = interp(curves[("b", s)]["eps11"], curves[("b", s)]["q_over_sigma3"], e)
            if qa is not None and qb is not None:
                pairs.append((qa, qb))
    if not pairs:
        continue
    (ma, sa), (mb, sb) = mean_sd([p[0] for p in pairs]), mean_sd([p[1] for p in pairs])
    gap = abs(ma - mb) / (0.5 * (ma + mb))
    single = max(abs(a - b) / max(abs(a), abs(b)) for a, b in pairs)
    worst = max(worst, gap)
    if k % 3 == 0:
        print(f"| {100*e:.1f} | {ma:.3f} ({sa:.3f}) | {mb:.3f} ({sb:.3f}) | {len(pairs)} | {100*gap:.1f} % | {100*single:.1f} % |")
print(f"\nlargest gap of the mean curves (every 0.2 %, packings that both reach): {100*worst:.1f} %")
if stopped:
    print("stopped before 6 % (a step that cannot converge): " + ", ".join(stopped))
PY
