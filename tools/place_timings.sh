#!/usr/bin/env bash
# Whole `waymark place` commands on the shipped sites, two builds interleaved in one run (one run each,
# 2 threads): the placement-time row of docs/performance.md. Writes nothing into the projects.
#   tools/place_timings.sh BASELINE_WAYMARK [WAYMARK]
set -euo pipefail
cd "$(dirname "$0")/.."
base="${1:?usage: tools/place_timings.sh BASELINE_WAYMARK [WAYMARK]}"
new="${2:-build/app/waymark}"
# shellcheck source=tools/common.sh
source tools/common.sh
echo "| site | build | seconds | landmarks |"
echo "| --- | --- | --- | --- |"
run() {  # name, extra arguments
  local name=$1 project=$2
  shift 2
  for w in "$base" "$new"; do
    /usr/bin/time -o "$scratch/t" -f "%e" "$w" place "projects/$project.json" --threads 2 "$@" -o "$scratch/p.json" \
      >/dev/null 2>&1 || true
    echo "| $name | $w | $(cat "$scratch/t") | $(landmarks "$scratch/p.json") |"
  done
}
run "T1 range-and-bearing" t1-figure-eight-range-bearing
run "warehouse 60x40" warehouse-60x40
run "NAV350 60x40 with racks" warehouse-60x40-nav350-racks
run "distribution centre" distribution-centre-240x160
run "distribution centre, radius 0" distribution-centre-240x160 --linearization-radius 0
