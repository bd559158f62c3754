# Sourced by the web scripts: the environment Debian's emscripten needs here.
#   source scripts/web-env.sh BUILD_DIR
# - EMSDK_PYTHON: Debian's python3, the one Debian's emscripten is packaged
#   for (not whichever python3 comes first on PATH, e.g. a pyenv one).
# - NODE_PATH: Debian's node modules (acorn, for emscripten's JS optimiser);
#   Debian's own nodejs finds them there, other builds of node do not.
# - EM_CACHE: Debian ships emscripten's system libraries prebuilt in a frozen
#   cache (nothing is ever built or fetched into it); emscripten still takes
#   a lock file in the cache folder, so a user who cannot write there gets a
#   cache folder of their own in BUILD_DIR that links the prebuilt libraries.
[ -x /usr/bin/python3 ] && export EMSDK_PYTHON=/usr/bin/python3
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
_femxdem_cache=/usr/share/emscripten/cache
if [ ! -w "$_femxdem_cache" ] && [ -z "${EM_CACHE:-}" ]; then
  mkdir -p "$1/em-cache"
  ln -sfn "$_femxdem_cache/sysroot" "$1/em-cache/sysroot"
  [ -e "$_femxdem_cache/sysroot_install.stamp" ] && cp -f "$_femxdem_cache/sysroot_install.stamp" "$1/em-cache/"
  export EM_CACHE=$PWD/$1/em-cache
fi
unset _femxdem_cache
