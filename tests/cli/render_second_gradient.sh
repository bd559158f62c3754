#!/usr/bin/env bash
# A regularised run folder (macro.regularisation "second_gradient",
# docs/second-gradient.md) renders as the live run drew it: the VE replayed
# from ve_paths.bin, the double_stress field from steps.bin. Needs the
# headless renderer (tests/CMakeLists.txt).
set -u
. "$(dirname "$0")/lib/harness.sh"
sg="--set macro.regularisation=second_gradient"
"$bin" run femxdem-tiny $sg --set macro.second_gradient.modulus=1e3 --out "$work/fr" --frames 0.1,0.15 \
  --frame-gauss 3:2 --frame-field double_stress >"$work/fr.log" 2>&1 || { cat "$work/fr.log"; die "run with frames"; }
for k in 2 3; do
  e=$([ $k = 2 ] && echo 0.100 || echo 0.150)
  "$bin" render "$work/fr" --step $k --frame-gauss 3:2 --frame-field double_stress --out "$work/frr" \
    >"$work/frr$k.log" 2>&1 || { cat "$work/frr$k.log"; fail "render of the regularised run folder, step $k"; }
  cmp -s "$work/fr/frames/frame_eps$e.png" "$work/frr/frames/render_step00000$k.png" &&
    ok "regularised run folder, step $k: the live frame (double_stress, replayed VE) byte for byte" ||
    fail "regularised run folder, step $k: the rendered frame differs from the live one"
done
summary
