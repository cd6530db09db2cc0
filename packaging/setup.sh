#!/usr/bin/env bash
# Waymark set-up on Debian 12: installs the Debian packages that are missing (as root, idempotent,
# quiet when all is there), configures and builds, then runs the main job or all tests.
#   bash packaging/setup.sh run    the editor when a display is there, else the headless demo
#   bash packaging/setup.sh test   all tests (ctest)
#   bash packaging/setup.sh build  set-up and build only
#   bash packaging/setup.sh configure  set-up and configure only
# With CI=true (or WAYMARK_SANITIZERS=1), `test` also runs the unit tests under ASan+UBSan and TSan.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"
case "$mode" in run|test|build|configure) ;; *) echo "usage: $0 run|test|build|configure" >&2; exit 2 ;; esac
build_dir="${WAYMARK_BUILD_DIR:-build}"
jobs="${WAYMARK_JOBS:-$(nproc)}"

packages=(
  g++ make cmake ninja-build pkg-config git ca-certificates dpkg-dev file
  libeigen3-dev nlohmann-json3-dev libcli11-dev libnlopt-cxx-dev libtbb-dev
  libassimp-dev libstb-dev libcairo2-dev libdxflib-dev libapriltag-dev libopencv-dev libopencv-contrib-dev
  libimgui-dev libglfw3-dev libegl-dev libgl-dev libopengl-dev libgles-dev
  libgl1 libegl1 libegl-mesa0 libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth x11-apps netpbm xdotool
  libsdformat-dev
  python3-ezdxf python3-yaml python3-pandas python3-jsonschema qpdf poppler-utils librsvg2-bin
)

# The Debian package that provides what a CMake find_package, pkg-config module or header check names.
debian_package_for() {
  case "$1" in
    Eigen3|eigen3) echo libeigen3-dev ;;
    nlohmann_json) echo nlohmann-json3-dev ;;
    Threads) echo libc6-dev ;;
    PkgConfig) echo pkg-config ;;
    nlopt|NLOPT) echo libnlopt-cxx-dev ;;
    TBB|tbb) echo libtbb-dev ;;
    CLI11) echo libcli11-dev ;;
    assimp) echo libassimp-dev ;;
    cairo|cairo-svg|cairo-pdf|CAIRO) echo libcairo2-dev ;;
    dxflib|DXFLIB) echo libdxflib-dev ;;
    apriltag|APRILTAG) echo libapriltag-dev ;;
    OpenCV|opencv4) echo "libopencv-dev libopencv-contrib-dev" ;;
    STB_INCLUDE_DIR|stb_image.h|stb) echo libstb-dev ;;
    glfw3|glfw) echo libglfw3-dev ;;
    OpenGL|OPENGL_opengl_LIBRARY|OPENGL_gl_LIBRARY) echo "libopengl-dev libgl-dev" ;;
    EGL|OPENGL_egl_LIBRARY|OPENGL_EGL_INCLUDE_DIR) echo libegl-dev ;;
    OPENGL_INCLUDE_DIR|OPENGL_GLX_INCLUDE_DIR) echo libgl-dev ;;
    GLESv2|OPENGL_gles2_LIBRARY) echo libgles-dev ;;
    imgui|IMGUI) echo libimgui-dev ;;
    GTest|GMock) echo "libgtest-dev libgmock-dev" ;;
    benchmark) echo libbenchmark-dev ;;
    sdformat12|SDFORMAT) echo libsdformat-dev ;;
    *) return 1 ;;
  esac
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: these Debian packages are missing, and installing them needs root. Run:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Configure; when a dependency check fails, name the Debian package instead of CMake's raw message.
# A new build folder gets Ninja: on two cores it compiles a layer while the one below still links, where
# Make waits (a quarter off a clean build); a folder configured before keeps its generator.
generator=()
if [ ! -f "$build_dir/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
configure_log=$(mktemp)
trap 'rm -f "$configure_log"' EXIT
# shellcheck disable=SC2086
if ! cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DWAYMARK_UNITY=ON ${WAYMARK_CMAKE_ARGS:-} >"$configure_log" 2>&1; then
  names=$(grep -oE "Could NOT find [A-Za-z0-9_]+|provided by \"[A-Za-z0-9_]+\"|No package '[^']+' found|Package '[^']+'[^,]*, not found|Could not find [A-Za-z0-9_]+ using|missing: [A-Za-z0-9_ ]+\)" "$configure_log" |
          sed -E "s/Could NOT find //; s/provided by \"(.*)\"/\1/; s/No package '(.*)' found/\1/; s/Package '([^']+)'.*/\1/; s/Could not find (.*) using/\1/; s/missing: (.*)\)/\1/" |
          tr ' ' '\n' | sort -u)
  need=() unknown=()
  for n in $names; do
    if pkgs=$(debian_package_for "$n"); then need+=($pkgs); else unknown+=("$n"); fi
  done
  if [ ${#need[@]} -gt 0 ]; then
    mapfile -t need < <(printf '%s\n' "${need[@]}" | sort -u)
    echo "setup: configuring failed: a dependency is missing; Debian provides it in: ${need[*]}" >&2
    echo "  install it with: apt-get install -y --no-install-recommends ${need[*]}" >&2
    [ ${#unknown[@]} -eq 0 ] || echo "  (CMake also named: ${unknown[*]})" >&2
  else
    echo "setup: configuring failed; CMake said:" >&2
    tail -25 "$configure_log" >&2
  fi
  echo "  the whole log: $build_dir/configure.log" >&2
  mkdir -p "$build_dir" && cp "$configure_log" "$build_dir/configure.log"
  exit 1
fi
[ "$mode" = configure ] && exit 0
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
      exec "$build_dir/app/waymark" projects/t1-figure-eight-range-bearing.json
    fi
    exec bash packaging/demo.sh "$build_dir"
    ;;
esac
