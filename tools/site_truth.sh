#!/usr/bin/env bash
# The real loop on warehouse sites, before and after the linearization radius (docs/model.md): for the two
# shipped sites and two generated ones, per route class (aisle loop, perimeter, shuttle), the a-priori worst
# a_t/d_max, p_MC and p_run by `waymark validate`, and the landmarks. Prints a Markdown table.
#   bash tools/site_truth.sh [build/app/waymark] [episodes per route, default 500]
set -euo pipefail
cd "$(dirname "$0")/.."
waymark="${1:-build/app/waymark}"
episodes="${2:-500}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 tools/make_warehouse.py --size 120x80 --aisles 14 --docks 6 --name "Generated 120 m x 80 m" \
  -o "$work/generated-120x80.json" 2>/dev/null
python3 tools/make_warehouse.py --size 180x120 --aisles 20 --blocks 2 --docks 8 --name "Generated 180 m x 120 m" \
  -o "$work/generated-180x120.json" 2>/dev/null
cp projects/warehouse-60x40.json projects/distribution-centre-240x160.json "$work/"
echo "| site | route class | routes | a-priori worst a_t/d_max before / after | p_MC before / after (worst route) | p_run before / after (mean) | routes meeting p_min before / after | landmarks before / after |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for site in warehouse-60x40 distribution-centre-240x160 generated-120x80 generated-180x120; do
  for plan in before after; do
    radius=auto
    [ "$plan" = before ] && radius=0
    "$waymark" place "$work/$site.json" --linearization-radius "$radius" -o "$work/$site-$plan.json" >/dev/null 2>&1
    "$waymark" analyze "$work/$site-$plan.json" --json "$work/$site-$plan.analysis.json" >/dev/null 2>&1 || true
    "$waymark" validate "$work/$site-$plan.json" --episodes "$episodes" --json "$work/$site-$plan.validation.json" \
      >/dev/null 2>&1 || true
  done
  python3 - "$work" "$site" <<'PY'
import json, sys
work, site = sys.argv[1], sys.argv[2]
def load(plan):
    a = json.load(open(f"{work}/{site}-{plan}.analysis.json"))
    v = json.load(open(f"{work}/{site}-{plan}.validation.json"))
    n = len(json.load(open(f"{work}/{site}-{plan}.json"))["landmarks"])
    worst = {t["name"]: max(s["a"] / s["d_max"] for s in t["steps"]) for t in a["trajectories"]}
    return worst, {t["name"]: t for t in v["trajectories"]}, n
def kind(name):
    return "perimeter" if "perimeter" in name else "shuttle" if "shuttle" in name else "aisle loop"
b, a = load("before"), load("after")
for k in ("aisle loop", "perimeter", "shuttle"):
    names = [n for n in b[1] if kind(n) == k]
    if not names: continue
    w = lambda p: max(p[0][n] for n in names)
    pm = lambda p: min(p[1][n]["p_mc"] for n in names)
    pr = lambda p: sum(p[1][n]["p_run"] for n in names) / len(names)
    meets = lambda p: sum(p[1][n]["verdict"] == "meets" for n in names)
    print(f"| {site} | {k} | {len(names)} | {w(b):.3f} / {w(a):.3f} | {pm(b):.5f} / {pm(a):.5f} | "
          f"{pr(b):.3f} / {pr(a):.3f} | {meets(b)} / {meets(a)} of {len(names)} | {b[2]} / {a[2]} |")
PY
done
