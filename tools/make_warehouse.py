#!/usr/bin/env python3
"""Generates warehouse sites of any size as Waymark projects (without landmarks).

A hall of W x H metres holds blocks of racks separated by aisles. The routes are closed loops that go up
one aisle and down the next (two aisles a loop), a perimeter loop around the racks and, with --docks, a
dock shuttle along the bottom wall that stops at every dock door in a 1.2 m pick-and-place zone with its
own d_max. Lights and sprinklers above the aisles are forbidden mounting zones; markers may go anywhere
else inside the walls (the mounting area, 1 m in from them).

  tools/make_warehouse.py --size 60x40 --aisles 8 -o projects/warehouse-60x40.json
  tools/make_warehouse.py --size 240x160 --aisles 28 --blocks 2 --docks 12 -o projects/distribution-centre-240x160.json
  tools/make_warehouse.py --length 1600 -o site.json     # the aisle count that gives about 1.6 km of routes
  tools/make_warehouse.py --size 60x40 --racks 10 -o site.json   # with racks 10 m high and walls that block the view
  tools/make_warehouse.py --size 60x40 --inner-walls middle -o two-halls.json   # two halls, a wall between

Prints the route length and the number of steps on stderr. The same arguments give the same file."""
import argparse, json, math, sys


def rect(x0, y0, x1, y1):
    return [[round(x0, 3), round(y0, 3)], [round(x1, 3), round(y0, 3)], [round(x1, 3), round(y1, 3)], [round(x0, 3), round(y1, 3)]]


def wp(x, y, dwell=0.0):
    w = {"x": round(x, 3), "y": round(y, 3)}
    if dwell > 0:
        w["dwell"] = dwell
    return w


def loop_length(pts):
    return sum(math.dist((a["x"], a["y"]), (b["x"], b["y"])) for a, b in zip(pts, pts[1:] + pts[:1]))


def closed(points):
    return points + [points[0]]


def floorplan(W, H, rack_boxes, rack_height, inner_walls):
    """The hall's outer walls (full height), its inner walls (full height, open polylines) and the racks
    (footprints of rack_height metres), as the layers of a floor plan whose outlines block the view
    (docs/model.md, Line of sight)."""
    layers = [{"name": "WALLS", "occludes": True, "height": "full", "outlines": [closed(rect(0.0, 0.0, W, H))]}]
    if inner_walls:
        layers.append({"name": "INNER WALLS", "occludes": True, "height": "full", "outlines": inner_walls})
    if rack_height is not None:
        layers.append({"name": "RACKS", "occludes": True, "height": rack_height,
                       "outlines": [closed(rect(*b)) for b in rack_boxes]})
    return {"path": "tools/make_warehouse.py", "kind": "model", "units": "m", "up": "z",
            "transform": {"scale": 1.0, "rotation_deg": 0.0, "origin": [0.0, 0.0], "flip_y": False}, "opacity": 0.5,
            "layers": layers}


def site(W, H, aisles, blocks, docks, sensor, d_max, profile="reference", ceiling=None, rack_height=None,
         inner="none"):
    margin = 4.0                      # perimeter road inside the walls
    dock_band = 8.0 if docks else 0.0  # the dock road along the bottom wall
    y_lo, y_hi = margin + dock_band, H - margin
    x_lo, x_hi = margin, W - margin
    cross = 3.0                        # cross-aisle width between blocks
    block_h = (y_hi - y_lo - cross * (blocks - 1)) / blocks
    pitch = (x_hi - x_lo) / aisles     # aisle centre to aisle centre
    trajectories, forbidden, racks = [], [], []
    aisle_half = 1.5                   # the racks stand 1.5 m from an aisle's centre line
    for b in range(blocks):
        y0 = y_lo + b * (block_h + cross) + 1.0
        y1 = y0 + block_h - 2.0
        # Racks between neighbouring aisles and beside the outer ones, clear of the loops' turns at y0 and y1.
        centres = [x_lo + (k + 0.5) * pitch for k in range(aisles)]
        edges = [x_lo - 1.0] + [0.5 * (u + v) for u, v in zip(centres, centres[1:])] + [x_hi + 1.0]
        for k in range(aisles + 1):
            left = centres[k - 1] + aisle_half if k > 0 else x_lo - 1.0
            right = centres[k] - aisle_half if k < aisles else x_hi + 1.0
            if right - left > 0.5 and y1 - y0 > 4.0:
                racks.append((left, y0 + 1.5, right, y1 - 1.5))
        for k in range(aisles // 2):
            xa = x_lo + (2 * k + 0.5) * pitch
            xb = x_lo + (2 * k + 1.5) * pitch
            pts = [wp(xa, y0), wp(xa, y1), wp(xb, y1), wp(xb, y0)]
            trajectories.append({"name": f"block {b + 1} aisles {2 * k + 1}-{2 * k + 2}", "closed": True, "waypoints": pts})
        for k in range(aisles):
            xc = x_lo + (k + 0.5) * pitch
            # a light every 8 m above each aisle, a sprinkler head between racks
            y = y0 + 4.0
            while y < y1 - 2.0:
                forbidden.append(rect(xc - 0.4, y - 0.4, xc + 0.4, y + 0.4))
                y += 8.0
    per = [wp(x_lo - 2.0, y_lo - 2.0), wp(x_hi + 2.0, y_lo - 2.0), wp(x_hi + 2.0, y_hi + 2.0), wp(x_lo - 2.0, y_hi + 2.0)]
    # Inner walls between neighbouring aisle loops, floor to ceiling, with a 4 m door where the perimeter
    # road passes: "loops" puts one between every two loops, "middle" only the one nearest the hall's middle.
    walls = []
    centres = [x_lo + (k + 0.5) * pitch for k in range(aisles)]
    between = [0.5 * (centres[2 * k + 1] + centres[2 * k + 2]) for k in range(aisles // 2 - 1)]
    if inner == "middle" and between:
        between = [min(between, key=lambda x: abs(x - 0.5 * W))]
    if inner != "none":
        doors = sorted([y_lo - 2.0, y_hi + 2.0] + ([margin + 2.0, margin + 5.0] if docks else []))
        for x in between:
            y = 0.0
            for d in doors:
                if d - 2.0 > y:
                    walls.append([[round(x, 3), round(y, 3)], [round(x, 3), round(d - 2.0, 3)]])
                y = d + 2.0
            walls.append([[round(x, 3), round(y, 3)], [round(x, 3), H]])
    trajectories.append({"name": "perimeter", "closed": True, "waypoints": per})
    regions = []
    if docks:
        y_road = margin + 2.0
        doors = [x_lo + (i + 0.5) * (x_hi - x_lo) / docks for i in range(docks)]
        out = [wp(x, y_road, dwell=2.0) for x in doors]
        back = [wp(x_hi, y_road + 3.0), wp(x_lo, y_road + 3.0)]
        trajectories.append({"name": "dock shuttle", "closed": True, "waypoints": out + back})
        for i, x in enumerate(doors):
            regions.append({"name": f"dock {i + 1}", "d_max": 0.2, "rect": [round(x - 0.6, 3), round(y_road - 0.6, 3),
                                                                              round(x + 0.6, 3), round(y_road + 0.6, 3)]})
    length = sum(loop_length(t["waypoints"]) for t in trajectories)
    doc = {
        "format": "waymark-project", "version": 2,
        "name": f"Warehouse {W:g} m x {H:g} m",
        "description": f"generated by tools/make_warehouse.py: {aisles} aisles in {blocks} block(s), "
                       f"{docks} dock doors, about {length:.0f} m of routes",
        "bounds": [0, 0, W, H],
        "robot": {"profile": profile},
        "sensor": sensor, "p_min": 0.99, "d_max": d_max,
        "trajectories": trajectories, "regions": regions, "landmarks": [],
        "mounting": {"allowed": [rect(1.0, 1.0, W - 1.0, H - 1.0)], "forbidden": forbidden, "min_spacing": 0.5},
    }
    if ceiling is not None:
        doc["ceiling_height"] = ceiling
    if rack_height is not None or walls:
        doc["floorplan"] = floorplan(W, H, racks, rack_height, walls)
        # Reflectors and anchors mount on the walls and racks themselves (their faces are the surfaces).
        doc["mounting"]["allowed"] = [rect(0.0, 0.0, W, H)]
    return doc, length


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", default="60x40", help="hall W x H in metres")
    ap.add_argument("--aisles", type=int, default=0, help="aisles per block (even); 0: from --length or 8")
    ap.add_argument("--blocks", type=int, default=1, help="blocks of racks, stacked along y")
    ap.add_argument("--docks", type=int, default=0, help="dock doors (pick-and-place zones) on the bottom wall")
    ap.add_argument("--length", type=float, default=0.0, help="aim for about this many metres of routes")
    ap.add_argument("--sensor", default="range-bearing",
                    choices=["range", "bearing", "range-bearing", "camera-marker"])
    ap.add_argument("--profile", default="reference", help="robot profile (reference, uwb-anchors, ...)")
    ap.add_argument("--ceiling", type=float, default=None, help="ceiling height in metres")
    ap.add_argument("--name", default=None, help="project name")
    ap.add_argument("--d-max", type=float, default=0.5)
    ap.add_argument("--racks", type=float, default=None, metavar="H",
                    help="also write the floor plan: racks H metres high and full-height outer walls, which block "
                         "the view (line of sight)")
    ap.add_argument("--inner-walls", choices=["none", "middle", "loops"], default="none",
                    help="full-height inner walls between aisle loops, with doors for the perimeter road: one in "
                         "the middle (two halls) or one between every two loops; they block the view")
    ap.add_argument("-o", "--output", default="-")
    a = ap.parse_args()
    W, H = (float(v) for v in a.size.lower().split("x"))
    aisles = a.aisles or 8
    if a.length > 0 and not a.aisles:
        aisles = 2
        while site(W, H, aisles + 2, a.blocks, a.docks, a.sensor, a.d_max)[1] <= a.length and aisles < 400:
            aisles += 2
    if aisles < 2 or aisles % 2:
        sys.exit("make_warehouse: --aisles must be even and at least 2")
    doc, length = site(W, H, aisles, a.blocks, a.docks, a.sensor, a.d_max, a.profile, a.ceiling, a.racks,
                       a.inner_walls)
    if a.name:
        doc["name"] = a.name
    text = json.dumps(doc, indent=1) + "\n"
    if a.output == "-":
        sys.stdout.write(text)
    else:
        with open(a.output, "w") as f:
            f.write(text)
    print(f"{a.output}: {len(doc['trajectories'])} routes, {length:.0f} m, about {length / 0.05:.0f} steps", file=sys.stderr)


main()
