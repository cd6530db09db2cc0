#!/usr/bin/env bash
# Regenerates the example projects T1..T5 x 3 sensors: task geometry, then landmarks by `waymark place`.
set -euo pipefail
cd "$(dirname "$0")/.."
waymark="${1:-build/app/waymark}"
python3 tools/make_examples.py projects >/dev/null
for f in projects/t[1-5]-*.json; do
  summary=$("$waymark" place "$f" -o "$f" --threads 1 2>/dev/null)
  echo "$f: ${summary%%$'\n'*}"
done
