#!/bin/sh
# Builds the .deb with cpack, unpacks it with dpkg -x into a scratch root and runs its binary headless.
# Exit 77 (ctest: skipped) when cpack or dpkg-deb is missing.
set -eu
build=${1:?usage: test_package.sh BUILD_DIR}
command -v cpack >/dev/null 2>&1 || { echo "cpack missing: skipped"; exit 77; }
command -v dpkg-deb >/dev/null 2>&1 || { echo "dpkg-deb missing: skipped"; exit 77; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# Only the DEB generator and an output folder of our own, so a parallel test run leaves the build tree alone.
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/out" >"$scratch/cpack.log" 2>&1 ||
  { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/out/*.deb | head -n 1)
echo "package: $(basename "$deb") ($(wc -c <"$deb") bytes)"
dpkg-deb -f "$deb" Package Version Depends
dpkg-deb -x "$deb" "$scratch/root"
for f in usr/bin/waymark usr/share/applications/waymark.desktop usr/share/icons/hicolor/scalable/apps/waymark.svg \
         usr/share/waymark/projects/t1-figure-eight-range-bearing.json; do
  [ -e "$scratch/root/$f" ] || { echo "missing in package: $f"; exit 1; }
done
dpkg-deb -f "$deb" Depends | grep -q libgl1 || { echo "Depends lacks libgl1"; exit 1; }
# Headless: no display at all.
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$scratch/root/usr/bin/waymark" --version)
echo "$out"
case "$out" in "waymark "*) ;; *) echo "unexpected --version output"; exit 1 ;; esac
