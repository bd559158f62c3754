#!/usr/bin/env bash
# The meso-grain map (issue 33 item 4, the paper's §5 question): single VEs of the `standard` preset
# (200 discs) over the share of discs in meso-grains and the ratio of strong to weak bond strength.
#
# - share: bonds.clusters × bonds.cluster_size / ve.discs with cluster_size fixed at 10, so the
#   cluster count alone sets it: 0, 4, 8, 12, 16, 20 grains = 0, 20, 40, 60, 80, 100 % asked for
#   (the measured share is lower where a grain is hemmed in; analyze.py's n_strong0 / n_weak0 give
#   the strong-bond fraction reached); max_weak_in_cluster stays at the shipped 2;
# - ratio: bonds.strong_pstar / bonds.weak_pstar = 1, 2, 4, 8, 16 with weak_pstar 0.5 as shipped;
# - per ratio the CGM3 VE (every bond at that strong p*) and once the CGM1 VE (every bond weak) of
#   the same packings, so CGM2 > CGM3 is judged pair by pair. 0 grains is CGM1 and ratio 1 is
#   CGM1 for every layout (every bond at p* 0.5); the `check` stage runs both once to show it.
#
# Reproducible: every run is one `femxdem run <case>-ve --preset standard ...` call (tag below).
# Resumable: a run whose ve.csv exists is skipped. One run at a time, 1 thread, nice 10.
# Packings outermost, so an interrupted map has whole packings.
#
# usage:  bash bench/ve-calibration/mesomap.sh OUT [stage ...]   stages: check map share (none = all)
#         MESOMAP_SEEDS="1 2 3 4 5 6 7 8" (default, the committed map) sets the packings.
#         then: python3 bench/ve-calibration/analyze.py OUT      (OUT/results.csv)
#               python3 bench/ve-calibration/mesomap.py OUT      (tables, OUT/mesomap.svg)
# 202 runs of 4-10 s each for 8 packings (about 35 min on a shared core), 40 prepares.
set -u
here=$(cd "$(dirname "$0")" && pwd)
BIN=${FEMXDEM_BIN:-$here/../../build/headless/femxdem}
BIN=$(cd "$(dirname "$BIN")" && pwd)/$(basename "$BIN")
[ -x "$BIN" ] || { echo "mesomap: $BIN missing: run bash scripts/setup.sh first" >&2; exit 2; }
[ $# -ge 1 ] || { echo "usage: bash bench/ve-calibration/mesomap.sh OUT [stage ...]" >&2; exit 2; }
mkdir -p "$1"
cd "$1"
shift
EPS=0.03                       # to eps11 = 3 %: every peak of calibrate.sh's runs is before 2 %
SIZE=10                        # discs per meso-grain (fixed: the cluster count sets the share)
GRAINS="4 8 12 16 20"          # x 10 / 200 discs = 20 ... 100 % of the discs asked for
RATIOS="2 4 8 16"              # strong / weak p*; ratio 1 is CGM1 (see the check stage)
WEAK=0.5
SEEDS=${MESOMAP_SEEDS:-1 2 3 4 5 6 7 8}
mkdir -p runs
: >> runs.log

# run CASE SEED PARAM VALUE [--set k=v ...]; the tag is analyze.py's group__param=value__case__preset__sS
run() {
  local case=$1 seed=$2 param=$3 value=$4; shift 4
  local tag="mesomap__${param}=${value}__${case}__standard__s${seed}"
  local dir="runs/$tag"
  [ -s "$dir/ve.csv" ] && return 0
  local t0 t1
  t0=$(date +%s.%N)
  nice -n 10 "$BIN" run "$case-ve" --preset standard --threads 1 \
      --set seed="$seed" --set test.axial_strain=$EPS --set 'test.snapshots=[]' "$@" \
      --out "$dir" > "$dir.log" 2>&1
  local rc=$?
  t1=$(date +%s.%N)
  echo "$tag,$case,standard,$seed,mesomap,$param,$value,$(echo "$t1 - $t0" | bc),$rc,$*" >> runs.log
  mv "$dir.log" "$dir/run.log" 2>/dev/null || true
}

pstar() { awk -v r="$1" -v w=$WEAK 'BEGIN { printf "%g", r * w }'; }

cgm2() {  # cgm2 SEED GRAINS RATIO
  run cgm2 "$1" cell "g${2}_r${3}" --set bonds.clusters="$2" --set bonds.cluster_size=$SIZE \
      --set bonds.max_weak_in_cluster=2 --set bonds.weak_pstar=$WEAK \
      --set bonds.strong_pstar="$(pstar "$3")"
}

stage_check() {  # 0 grains and ratio 1 against CGM1, packing 1 (mesomap.py compares them)
  run cgm1 1 cell weak --set bonds.weak_pstar=$WEAK
  cgm2 1 0 4
  cgm2 1 8 1
}

stage_map() {
  local s r g
  for s in $SEEDS; do
    run cgm1 "$s" cell weak --set bonds.weak_pstar=$WEAK
    for r in $RATIOS; do
      run cgm3 "$s" cell "strong_r${r}" --set bonds.strong_pstar="$(pstar "$r")"
      for g in $GRAINS; do cgm2 "$s" "$g" "$r"; done
    done
  done
}

# The share of discs the grains reach (a grain stops early when hemmed in, a rattler joins none):
# `femxdem prepare` of each packing and grain count (the bonds do not change the packing, so one
# ratio stands for all), the discs whose cluster id (4th field of a disc line) is a grain.
stage_share() {
  local s g line
  [ -s shares.csv ] || echo "seed,grains_asked,cluster_size,discs,discs_in_grains,grains" > shares.csv
  for s in $SEEDS; do for g in $GRAINS; do
    grep -q "^$s,$g,$SIZE," shares.csv && continue
    nice -n 10 "$BIN" prepare cgm2-ve --preset standard --set seed="$s" --set bonds.clusters="$g" \
        --set bonds.cluster_size=$SIZE --set bonds.max_weak_in_cluster=2 --out packing.tmp \
        > packing.log 2>&1 || { echo "mesomap: prepare seed $s grains $g failed" >&2; continue; }
    line=$(awk -v g="$g" -v sz=$SIZE -v s="$s" '
      /^discs / { n = $2; start = NR; next }
      start && NR > start && NR <= start + n { if ($4 >= 0) { k++; id[$4] = 1 } }
      END { m = 0; for (i in id) m++; printf "%s,%s,%s,%d,%d,%d", s, g, sz, n, k, m }' packing.tmp)
    echo "$line" >> shares.csv
  done; done
  rm -f packing.tmp packing.log
}

stages=${*:-check map share}
for st in $stages; do echo "== stage $st"; "stage_$st"; done
