#!/usr/bin/env bash
# One set-up for both README commands and CI: install the Debian packages the
# build needs (idempotent), then configure and build the Release tree in build/.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config libeigen3-dev catch2 nlohmann-json3-dev libcli11-dev libstb-dev
          libimgui-dev libglfw3-dev libosmesa6-dev libegl-dev libgl-dev xvfb xauth xdotool fonts-dejavu-core
          python3  # python3: the module-layer test (tests/arch/module_graph.py)
          ffmpeg  # videos of a step range (render --steps A:B --video, Export frames) and their tests
          libopenmpi-dev openmpi-bin)  # MPI ranks (mpirun -np N femxdem run) and their tests (tests/mpi)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=300 update -qq
  "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=300 install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
