#!/usr/bin/env bash
# Single-VE calibration of the DEM parameters the paper's Table 1 leaves out (issue 18, item 1).
# Reproducible: every run is one `femxdem run <case>-ve --preset P --set ...` call, listed below.
# Resumable: a run whose ve.csv exists is skipped. One run at a time, 1 thread, nice 5.
#
# usage:  bash bench/ve-calibration/calibrate.sh OUT [stage ...]
#         stages: base paper alpha rolling lambda kappa mu damping kt combo diag (none = all),
#         identify (the runs identify.py adds: geometry grid, contact set around kappa 400;
#         not in "all": run it by name, after the others or with their results.csv);
#         then: python3 bench/ve-calibration/analyze.py OUT   (OUT/results.csv, OUT/tables.md)
# About 30 min of runs on one core (444 runs); docs/calibration.md is its write-up.
set -u
here=$(cd "$(dirname "$0")" && pwd)
BIN=${FEMXDEM_BIN:-$here/../../build/headless/femxdem}
BIN=$(cd "$(dirname "$BIN")" && pwd)/$(basename "$BIN")
[ -x "$BIN" ] || { echo "calibrate: $BIN missing: run bash scripts/setup.sh first" >&2; exit 2; }
[ $# -ge 1 ] || { echo "usage: bash bench/ve-calibration/calibrate.sh OUT [stage ...]" >&2; exit 2; }
mkdir -p "$1"
cd "$1"
shift
EPS=0.03                               # run to eps11 = 3 % (the peak is before 2 % in every case)
SEEDS_STD="1 2 3 4"                    # packings at the standard preset (200 discs)
SEEDS_PAPER="1 2"                      # packings at the paper preset (400 discs)
CASES="cgm1 cgm2 cgm3"
mkdir -p runs
: >> runs.log

# run CASE PRESET SEED GROUP PARAM VALUE [--set k=v ...]
run() {
  local case=$1 preset=$2 seed=$3 group=$4 param=$5 value=$6; shift 6
  local tag="${group}__${param}=${value}__${case}__${preset}__s${seed}"
  local dir="runs/$tag"
  [ -s "$dir/ve.csv" ] && return 0
  local t0 t1
  t0=$(date +%s.%N)
  nice -n 5 "$BIN" run "$case-ve" --preset "$preset" --threads 1 \
      --set seed="$seed" --set test.axial_strain=$EPS --set 'test.snapshots=[]' "$@" \
      --out "$dir" > "$dir.log" 2>&1
  local rc=$?
  t1=$(date +%s.%N)
  echo "$tag,$case,$preset,$seed,$group,$param,$value,$(echo "$t1 - $t0" | bc),$rc,$*" >> runs.log
  mv "$dir.log" "$dir/run.log" 2>/dev/null || true
}

# one-at-a-time sweep: GROUP PARAM KEY "values"
sweep() {
  local group=$1 param=$2 key=$3 values=$4
  for v in $values; do for c in $CASES; do for s in $SEEDS_STD; do
    run "$c" standard "$s" "$group" "$param" "$v" --set "$key=$v"
  done; done; done
}

stage_base()    { for c in $CASES; do for s in $SEEDS_STD; do run "$c" standard "$s" base default 0; done; done; }
stage_paper()   { for c in $CASES; do for s in $SEEDS_PAPER; do run "$c" paper "$s" base default 0; done; done; }
stage_alpha()   { sweep alpha alpha contact.alpha "0.25 0.5 2"; }
stage_rolling() { sweep rolling rolling_length_factor contact.rolling_length_factor "0.02 0.05 0.2";
                  for c in $CASES; do for s in $SEEDS_STD; do
                    run "$c" standard "$s" rolling rolling off --set contact.rolling=false; done; done; }
stage_lambda()  { sweep lambda lambda contact.lambda "1 5"; }
stage_kappa()   { sweep kappa kappa contact.stiffness_level "300 3000 10000"; }
stage_mu()      { sweep mu mu contact.friction "0.3 0.8"; }
stage_damping() { sweep damping local_damping dem.local_damping "0.7"; }
stage_kt()      { sweep kt kt_over_kn contact.kt_over_kn "0.5"; }

# combinations chosen from the one-at-a-time results (see calibration.md)
combo() {  # combo NAME "--set a=b --set c=d" [presets]
  local name=$1 sets=$2 presets=${3:-standard}
  for p in $presets; do
    local seeds=$SEEDS_STD; [ "$p" = paper ] && seeds=$SEEDS_PAPER
    for c in $CASES; do for s in $seeds; do
      # shellcheck disable=SC2086
      run "$c" "$p" "$s" combo "$name" 1 $sets
    done; done
  done
}
stage_combo() {
  source "$here/combos.sh"
}

# failure-mode diagnostic: dense snapshots (every 0.02 % to 1.5 %), read by diag.py; kept out of runs/
SNAPS="[$(seq -s, 0.0002 0.0002 0.015)]"
diag() {  # diag NAME [--set ...]
  local name=$1; shift
  for c in $CASES; do
    local dir="runs-diag/${name}__${c}"
    [ -s "$dir/ve.csv" ] && continue
    mkdir -p runs-diag
    nice -n 5 "$BIN" run "$c-ve" --preset standard --threads 1 --set seed=1 \
        --set test.axial_strain=0.015 --set "test.snapshots=$SNAPS" "$@" --out "$dir" > "$dir.log" 2>&1
  done
}
stage_diag() { diag default; source "$here/diags.sh"; }

# The runs the identification adds (identify.py, docs/calibration.md "Fitting procedure"), around
# the best contact set of the runs above (k400: kappa 400, the rest the defaults):
# - the meso-grain geometry, CGM2 only, since it sets only CGM2's bonds (CGM1 and CGM3 of the same
#   contact set and seed are the combo runs): the share of the 200 discs in meso-grains
#   30 / 45 / 60 % by grains of 10 / 15 / 30 discs (clusters = share * 200 / size) at 2 weak links
#   per grain at most, for k400 and for the runner-up k500_lam1; then 0 and 4 weak links at
#   grains of 15 for k400 (the shipped 6 x 15 / 2 is in results.csv already);
# - the contact set around k400, all three cases: alpha 0.7 / 1.5, rolling length factor
#   0.05 / 0.2 (mu_r = mu * l), lambda 1.
# Ordered most-informative first; 148 runs.
geom() {  # geom CONTACT_NAME "--set ..." CLUSTERS SIZE MAX_WEAK
  local name=$1 sets=$2 cl=$3 sz=$4 mw=$5
  [ "$cl/$sz/$mw" = 6/15/2 ] && return 0
  for s in $SEEDS_STD; do
    # shellcheck disable=SC2086
    run cgm2 standard "$s" geom "$name" "c${cl}s${sz}w${mw}" $sets \
        --set bonds.clusters="$cl" --set bonds.cluster_size="$sz" --set bonds.max_weak_in_cluster="$mw"
  done
}
geom_grid() {  # geom_grid CONTACT_NAME "--set ..." "MAX_WEAK ..." "CLUSTERS:SIZE ..."
  local mw pair
  for mw in $3; do
    for pair in $4; do
      geom "$1" "$2" "${pair%%:*}" "${pair##*:}" "$mw"
    done
  done
}
GRID9="6:10 4:15 2:30 9:10 6:15 3:30 12:10 8:15 4:30"
stage_identify() {
  local k400="--set contact.stiffness_level=400"
  geom_grid k400 "$k400" "2" "$GRID9"
  combo "k400_a0.7"  "$k400 --set contact.alpha=0.7"
  combo "k400_a1.5"  "$k400 --set contact.alpha=1.5"
  combo "k400_l0.05" "$k400 --set contact.rolling_length_factor=0.05"
  combo "k400_l0.2"  "$k400 --set contact.rolling_length_factor=0.2"
  combo "k400_lam1"  "$k400 --set contact.lambda=1"
  geom_grid k500_lam1 "--set contact.stiffness_level=500 --set contact.lambda=1" "2" "$GRID9"
  geom_grid k400 "$k400" "0 4" "4:15 6:15 8:15"
}

stages=${*:-base paper alpha rolling lambda kappa mu damping kt combo diag}
for st in $stages; do echo "== stage $st"; "stage_$st"; done
