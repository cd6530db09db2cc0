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
depends=$(dpkg-deb -f "$deb" Depends)
# Every library the binary links must come from a package that Depends names.
names=$(echo "$depends" | tr ',|' '\n\n' | sed -E 's/\(.*\)//; s/:.*//; s/ //g' | grep -v '^$')
for lib in $(objdump -p "$scratch/root/usr/bin/waymark" 2>/dev/null | awk '/NEEDED/ {print $2}'); do
  path=$(ldconfig -p | awk -v l="$lib" '$1 == l {print $NF; exit}')
  [ -n "$path" ] || { echo "library $lib not found on this machine"; exit 1; }
  pkg=""
  for f in "$(readlink -f "$path")" "$path" "/usr$(readlink -f "$path")"; do
    pkg=$(dpkg -S "$f" 2>/dev/null | head -n 1 | cut -d: -f1) && [ -n "$pkg" ] && break
  done
  [ -n "$pkg" ] || { echo "no Debian package owns $path ($lib)"; exit 1; }
  echo "$names" | grep -qx "$pkg" || { echo "Depends lacks $pkg (for $lib): $depends"; exit 1; }
done
for pkg in libgl1 libegl-mesa0 libgl1-mesa-dri fonts-dejavu-core; do
  echo "$names" | grep -qx "$pkg" || { echo "Depends lacks $pkg (loaded at run time): $depends"; exit 1; }
done
# Headless: no display at all.
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$scratch/root/usr/bin/waymark" --version)
echo "$out"
case "$out" in "waymark "*) ;; *) echo "unexpected --version output"; exit 1 ;; esac
