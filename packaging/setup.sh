#!/usr/bin/env bash
# Waymark set-up on Debian 12: installs the Debian packages that are missing (as root, idempotent,
# quiet when all is there), configures and builds, then runs the main job or all tests.
#   bash packaging/setup.sh run    the editor when a display is there, else the headless demo
#   bash packaging/setup.sh test   all tests (ctest)
#   bash packaging/setup.sh build  set-up and build only
# With CI=true (or WAYMARK_SANITIZERS=1), `test` also runs the unit tests under ASan+UBSan and TSan.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"
build_dir="${WAYMARK_BUILD_DIR:-build}"
jobs="${WAYMARK_JOBS:-$(nproc)}"

packages=(
  g++ make cmake pkg-config git ca-certificates
  libeigen3-dev nlohmann-json3-dev libcli11-dev libnlopt-cxx-dev libtbb-dev
  libassimp-dev libstb-dev libcairo2-dev libdxflib-dev
  libimgui-dev libglfw3-dev libegl-dev libgl-dev libgles-dev
  libgl1 libegl1 libegl-mesa0 libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth x11-apps netpbm
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: these Debian packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${WAYMARK_CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j"$jobs"

case "$mode" in
  build) ;;
  test)
    ctest --test-dir "$build_dir" --output-on-failure -j"$jobs"
    # In CI (CI=true) or when asked, the unit tests again under ASan + UBSan and under TSan.
    if [ -n "${CI:-}${WAYMARK_SANITIZERS:-}" ]; then
      bash packaging/sanitizers.sh
    fi
    ;;
  run)
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && "$build_dir/app/waymark" editor --help >/dev/null 2>&1; then
      exec "$build_dir/app/waymark" editor projects/t1-figure-eight-range-bearing.json
    fi
    exec bash packaging/demo.sh "$build_dir"
    ;;
  *) echo "usage: $0 run|test|build" >&2; exit 2 ;;
esac
