#!/usr/bin/env bash
# Set-up for the browser build (web/, docs/explorer.md "In a browser"):
# - Debian's emscripten (clang + binaryen + its prebuilt, frozen system
#   library cache: nothing is fetched or built into the cache);
# - Dear ImGui's core sources (imgui.cpp, imgui_draw.cpp, ...), which
#   libimgui-dev does not ship: the Debian source package of the same
#   version as the installed headers (1.86), unpacked under build-web/deps/.
#   Never committed.
# Idempotent; prints where the imgui sources are on its last line.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
deps=${FEMXDEM_WEB_DEPS:-$root/build-web/deps}

sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
apt=("${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=300)

# Packages: emscripten (compiler), the host's header-only libraries the
# engine uses (as in scripts/setup.sh), the imgui headers whose version picks
# the source package. (scripts/test-web.sh adds chromium.)
packages=(emscripten libeigen3-dev nlohmann-json3-dev libimgui-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
updated=0
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-web: installing ${missing[*]}" >&2
  "${apt[@]}" update -qq
  updated=1
  "${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}"
fi

# imgui sources: the Debian source package matching the installed headers.
version=$(dpkg-query -W -f='${source:Version}' libimgui-dev)  # e.g. 1.86+ds-1
upstream=${version%-*}                                        # 1.86+ds
src_dir=$deps/imgui-$upstream
if [ ! -f "$src_dir/imgui.cpp" ]; then
  list=/etc/apt/sources.list.d/femxdem-src.sources
  if ! grep -rqs "^Types:.*deb-src" /etc/apt/sources.list.d/ && ! grep -qs "^deb-src" /etc/apt/sources.list; then
    echo "setup-web: adding a deb-src entry ($list) for the imgui source package" >&2
    codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
    printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      "$codename" | "${sudo_cmd[@]}" tee "$list" >/dev/null
    updated=0
  fi
  [ "$updated" -eq 1 ] || "${apt[@]}" update -qq
  mkdir -p "$deps"
  (cd "$deps" && apt-get source --download-only -qq "imgui=$version")
  orig=$(ls "$deps"/imgui_"${upstream}".orig.tar.* 2>/dev/null | head -1)
  [ -n "$orig" ] || { echo "setup-web: no imgui_${upstream}.orig tarball in $deps" >&2; exit 1; }
  rm -rf "$src_dir.tmp" && mkdir -p "$src_dir.tmp"
  tar -xf "$orig" -C "$src_dir.tmp" --strip-components=1
  [ -f "$src_dir.tmp/imgui.cpp" ] || { echo "setup-web: $orig has no imgui.cpp" >&2; exit 1; }
  rm -rf "$src_dir" && mv "$src_dir.tmp" "$src_dir"
fi
echo "$src_dir"
