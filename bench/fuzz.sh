#!/usr/bin/env bash
# A longer run of the CLI fuzzer (tests/fuzz, docs/reliability.md) than the
# 400 cases of `ctest -R fuzz`: 5000 cases by default, about 10 minutes on 2
# cores. Any femxdem_fuzz option may follow, e.g.
#   bash bench/fuzz.sh --cases 20000 --seed 7 --jobs 2
#   FEMXDEM_BUILD=build-asan bash bench/fuzz.sh --cases 500   # the ASan/UBSan build
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FEMXDEM_BUILD:-build}
args=("$@")
[[ " $* " == *" --cases "* ]] || args+=(--cases 5000)
explorer=()
[ -x "$build/gui/explorer/femxdem-explorer" ] && explorer=(--explorer "$build/gui/explorer/femxdem-explorer")
exec "$build/tests/fuzz/femxdem_fuzz" --bin "$build/headless/femxdem" "${explorer[@]}" "${args[@]}"
