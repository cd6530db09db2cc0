#!/usr/bin/env bash
# The line-of-sight table of docs/line-of-sight.md: each line-of-sight example placed as if its walls and
# racks were glass and as shipped, the old plan's steps counted through an occluder, and both plans in the
# real loop with occlusion on. Usage: tools/sight_table.sh [waymark] [episodes]
set -euo pipefail
cd "$(dirname "$0")/.."
waymark="${1:-build/app/waymark}"
episodes="${2:-1000}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for name in warehouse-60x40-nav350-racks warehouse-60x40-uwb-walls two-halls-60x40-camera; do
  shipped="projects/$name.json"
  # The same project with no layer occluding: placed as before line of sight (no surfaces either).
  python3 - "$shipped" "$work/glass.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
for layer in p["floorplan"]["layers"]:
    layer["occludes"] = False
p["landmarks"] = []
json.dump(p, open(sys.argv[2], "w"))
PY
  "$waymark" place "$work/glass.json" -o "$work/glass.json" --threads 2 >/dev/null 2>&1
  # The glass plan in the real building: the shipped project with the glass plan's landmarks.
  python3 - "$shipped" "$work/glass.json" "$work/old.json" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
p["landmarks"] = json.load(open(sys.argv[2]))["landmarks"]
json.dump(p, open(sys.argv[3], "w"))
PY
  old_n=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['landmarks']))" "$work/old.json")
  new_n=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['landmarks']))" "$shipped")
  loss=$("$waymark" analyze "$work/old.json" --ignore-sight 2>/dev/null | head -1)
  old_apriori=$("$waymark" analyze "$work/old.json" 2>/dev/null | grep -c "guarantee holds" || true)
  new_apriori=$("$waymark" analyze "$shipped" 2>/dev/null | grep -c "guarantee holds" || true)
  routes=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['trajectories']))" "$shipped")
  old_mc=$("$waymark" validate "$work/old.json" --episodes 200 2>/dev/null | grep "^overall" || true)
  new_mc=$("$waymark" validate "$shipped" --episodes "$episodes" 2>/dev/null | grep "^overall" || true)
  echo "$name"
  echo "  as if glass: $old_n landmarks; a priori with occlusion holds on $old_apriori of $routes routes"
  echo "    $loss"
  echo "    real loop, 200 episodes: $old_mc"
  echo "  with line of sight: $new_n landmarks; a priori holds on $new_apriori of $routes routes"
  echo "    real loop, $episodes episodes: $new_mc"
done
