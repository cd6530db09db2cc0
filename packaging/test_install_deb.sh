#!/bin/sh
# The .deb on a machine without a build tree: builds the package, installs it with apt (which pulls what
# its Depends declare), removes the build tree and runs the installed waymark headless.
# Needs root and a Debian 12 machine; meant for a pristine one:
#   ../shared/tools/fresh-debian 'bash packaging/setup.sh build && sh packaging/test_install_deb.sh'
set -eu
build=${1:-build}
[ "$(id -u)" -eq 0 ] || { echo "test_install_deb.sh: needs root (it installs the package)"; exit 1; }
out=$(mktemp -d)
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$out/cpack.log" 2>&1 || { cat "$out/cpack.log"; exit 1; }
deb=$(ls "$out"/*.deb | head -n 1)
echo "package: $(basename "$deb")"
dpkg-deb -f "$deb" Depends
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$deb" >/dev/null
rm -rf "$build"
cd /tmp
env -u DISPLAY -u WAYLAND_DISPLAY waymark --version
env -u DISPLAY -u WAYLAND_DISPLAY waymark render /usr/share/waymark/projects/t1-figure-eight-range-bearing.json \
  -o /tmp/installed-render.png --size 400x300
[ -s /tmp/installed-render.png ] || { echo "render wrote nothing"; exit 1; }
echo "test_install_deb.sh: the installed package runs headless"
