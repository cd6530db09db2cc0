#!/usr/bin/env bash
# The headless demo: analyses an example project and renders it to an image; prints where it is.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${1:-build}"
waymark="$build_dir/app/waymark"
project=projects/t1-figure-eight-range-bearing.json
mkdir -p out
"$waymark" analyze "$project"
if "$waymark" render --help >/dev/null 2>&1; then
  "$waymark" render "$project" -o out/t1-figure-eight.png --headless
else
  "$waymark" analyze "$project" --json out/t1-figure-eight-analysis.json
fi
