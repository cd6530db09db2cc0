#!/bin/sh
# The set-up names the Debian package when a dependency check fails after the install step: here CMake
# is told to ignore Eigen's config file, as on a machine without libeigen3-dev.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
rc=0
WAYMARK_BUILD_DIR="$scratch/build" WAYMARK_CMAKE_ARGS="-DCMAKE_IGNORE_PATH=/usr/share/eigen3/cmake" \
  bash "$src/packaging/setup.sh" configure >"$scratch/out" 2>"$scratch/err" || rc=$?
cat "$scratch/err"
[ "$rc" -eq 1 ] || { echo "expected exit 1, got $rc"; exit 1; }
grep -q "Debian provides it in: libeigen3-dev" "$scratch/err" || { echo "no package named"; exit 1; }
grep -q "apt-get install -y --no-install-recommends libeigen3-dev" "$scratch/err" || { echo "no apt-get line"; exit 1; }
if grep -q "CMake Error" "$scratch/err"; then echo "CMake's raw message leaked"; exit 1; fi
echo "setup names the missing package"
