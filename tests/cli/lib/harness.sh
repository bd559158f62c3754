# The preamble every CLI test script sources (not itself a test: the ctest
# glob takes tests/cli/*.sh only). A script is run as SCRIPT FEMXDEM SOURCE_DIR
# (tests/CMakeLists.txt) and gets:
#   $bin, $src  the femxdem binary and the source tree;
#   $work       a scratch folder, removed on exit;
#   ok NAME, fail NAME  a case that passed, or failed (the script goes on);
#   die NAME    a failure the later cases cannot go on from (they read its
#               outputs): counted, the counts printed, exit 1 at once;
#   summary     the last command of a script: prints the counts and fails the
#               script if any case failed.
bin=${1:?usage: SCRIPT FEMXDEM SOURCE_DIR}
src=${2:-}
# Frames are drawn by Mesa's llvmpipe, which the reference images are from,
# whatever else the machine offers.
export GALLIUM_DRIVER=llvmpipe
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1"; failed=$((failed + 1)); }
summary() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
die() {
  fail "$1"
  summary
  exit 1
}
