#!/bin/sh
# The real editor window under Xvfb, opened as a desktop opens a file: `waymark PROJECT --screenshot OUT --frames N`.
# Exit 77 (skipped) when xvfb-run is not installed.
set -eu
waymark="$1"; project="$2"; out="$3"
command -v xvfb-run >/dev/null 2>&1 || { echo "xvfb-run not installed: skipped"; exit 77; }
rm -f "$out"
HOME="$(mktemp -d)" xvfb-run -a -s "-screen 0 1600x1000x24" \
  "$waymark" "$project" --no-config --size 1280x800 --screenshot "$out" --frames 10
test -s "$out"
size=$(wc -c < "$out")
[ "$size" -gt 20000 ] || { echo "screenshot suspiciously small: $size bytes"; exit 1; }
echo "ok: $out ($size bytes)"
