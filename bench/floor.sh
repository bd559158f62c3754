#!/usr/bin/env bash
# The VE noise floor that Newton sees (docs/solver.md "The floor"): the
# second difference of the stress a VE returns for an increment ΔF ± δ,
# |δ| = η·|ΔF| for η = 1e-6 (far below any physical scale), 1e-2 and 5e-2
# (late Newton corrections), re-run from the committed VE (restart) or
# continued from the VE at ΔF (continue), before, at and after the peak,
# over the knobs that set it: VE size, relaxation length and rest
# criterion, local damping, stress averaging; then the FNORM/RNORM floor on
# the teaching mesh (and, with --paper, on the paper mesh before the peak).
# About 10 minutes on 2 cores.
#   bash bench/floor.sh [--paper] > floor.txt
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${FEMXDEM_BIN:-build/headless/femxdem}
[ -x "$bin" ] || { echo "floor: $bin missing: run bash scripts/setup.sh first" >&2; exit 2; }
eps=0.3,1.0,2.0,4.0
ve() {  # label, then bench floor arguments
  local label=$1; shift
  echo "## $label"
  "$bin" bench floor --eps "$eps" "$@" 2>/dev/null | grep -v '^# [0-9.]* s$'
  echo
}
for eta in 1e-6 1e-2 5e-2; do
  echo "# ===== eta = $eta (relative size of the change of the increment) ====="
  ve "teaching VE (80 discs, 400 fixed steps, damping 0.2)" --eta $eta --scene cgm2-ve --preset teaching
  ve "standard VE (200 discs, 600 fixed steps)" --eta $eta --scene cgm2-ve --preset standard
  ve "paper VE (400 discs, 1000 fixed steps)" --eta $eta --scene cgm2-ve --preset paper
  ve "teaching VE, 200 fixed steps" --eta $eta --scene cgm2-ve --preset teaching --set driver.fixed_relax_steps=200
  ve "teaching VE, 1000 fixed steps" --eta $eta --scene cgm2-ve --preset teaching --set driver.fixed_relax_steps=1000
  ve "teaching VE, relaxation to rest (adaptive: unbalanced 0.02, cap 3000)" --eta $eta --scene cgm2-ve --preset teaching --set driver.fixed_relax_steps=0
  ve "teaching VE, local damping 0.7 (PFC's default)" --eta $eta --scene cgm2-ve --preset teaching --set dem.local_damping=0.7
  ve "teaching VE, stress averaged over the last 100 steps" --eta $eta --scene cgm2-ve --preset teaching --set driver.average_last_steps=100
  echo "## teaching mesh (cgm2-teaching: 4 x 8, 80 discs): FNORM/RNORM floor"
  "$bin" bench floor --scene cgm2-teaching --eps 0.4,1.0,2.0,4.0 --samples 3 --eta $eta 2>/dev/null
  echo
done
if [ "${1:-}" = "--paper" ]; then
  echo "## paper mesh (cgm2: 5 x 10, 400 discs): FNORM/RNORM floor, eta 1e-2, before the peak"
  "$bin" bench floor --scene cgm2 --eps 0.2,0.5 --samples 2 --eta 1e-2 2>/dev/null
fi
