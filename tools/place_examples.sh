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
# The facility-scale examples: a small warehouse and a distribution centre (tools/make_warehouse.py).
python3 tools/make_warehouse.py --size 60x40 --aisles 8 -o projects/warehouse-60x40.json 2>/dev/null
python3 tools/make_warehouse.py --size 240x160 --aisles 28 --blocks 2 --docks 12 \
  -o projects/distribution-centre-240x160.json 2>/dev/null
# The small warehouse with UWB anchors: slant range to anchors 3.5 m up (the uwb-anchors profile).
python3 tools/make_warehouse.py --size 60x40 --aisles 8 --sensor range --profile uwb-anchors --ceiling 8 \
  --name "Warehouse 60 m x 40 m (UWB anchors)" -o projects/warehouse-60x40-uwb.json 2>/dev/null
# The small warehouse for a SICK NAV350: reflectors in the 2 m scan plane, racks 10 m high and the outer
# walls blocking the view (line of sight).
python3 tools/make_warehouse.py --size 60x40 --aisles 8 --profile sick-nav350 --racks 10 \
  --name "Warehouse 60 m x 40 m (NAV350 reflectors, 10 m racks)" -o projects/warehouse-60x40-nav350-racks.json 2>/dev/null
# A UWB hall whose inner walls (floor to ceiling) part the aisle loops: anchors on the walls.
python3 tools/make_warehouse.py --size 60x40 --aisles 8 --sensor range --profile uwb-anchors --ceiling 8 \
  --inner-walls loops --name "UWB hall 60 m x 40 m with inner walls" -o projects/warehouse-60x40-uwb-walls.json 2>/dev/null
# Two halls of 30 m x 40 m read by a ceiling camera, a full-height wall between them.
python3 tools/make_warehouse.py --size 60x40 --aisles 8 --sensor camera-marker --profile ceiling-camera-apriltag \
  --ceiling 6 --inner-walls middle --name "Two camera halls 30 m x 40 m, a full-height wall between" \
  -o projects/two-halls-60x40-camera.json 2>/dev/null
for f in projects/warehouse-60x40.json projects/distribution-centre-240x160.json projects/warehouse-60x40-uwb.json \
  projects/warehouse-60x40-nav350-racks.json projects/warehouse-60x40-uwb-walls.json projects/two-halls-60x40-camera.json; do
  summary=$("$waymark" place "$f" -o "$f" --threads 1 2>/dev/null)
  echo "$f: ${summary%%$'\n'*}"
done
# The free-navigation examples: the 60x40 hall as one area, ceiling camera markers and NAV350 reflectors
# (tools/make_amr_examples.py writes them without landmarks).
python3 tools/make_amr_examples.py >/dev/null
for f in projects/warehouse-60x40-amr.json projects/warehouse-60x40-nav350-amr.json; do
  summary=$("$waymark" place "$f" -o "$f" --threads 1 2>/dev/null)
  echo "$f: ${summary%%$'\n'*}"
done
