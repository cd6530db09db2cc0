#!/usr/bin/python3
"""Random missions for a Waymark project's free-navigation areas, drawn by a generator that is not Waymark's:
Python's random.Random(seed), ends uniform in the area's drivable part at least 10 m apart, joined by the
shortest any-angle path of a visibility graph over the corners of the racks (grown by the robot's radius), not
by Waymark's grid A*. Writes the missions as a project of routes for `waymark validate`.

  outside_missions.py PROJECT.json OUT.json N SEED

The drivable part is rebuilt here from the file: inside the area's outline, outside its holes and the closed
outlines of occluding layers that are not walls, and at least robot.radius from every edge (walls included)."""
import heapq
import json
import math
import random
import sys

WALL_WORDS = ("WALL", "WAND", "MUR", "PARED")


def seg_dist(p, a, b):
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    l2 = dx * dx + dy * dy
    s = 0.0 if l2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / l2))
    return math.hypot(ax + s * dx - p[0], ay + s * dy - p[1])


def inside(poly, p):
    c = False
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > p[1]) != (y2 > p[1]) and p[0] < x1 + (p[1] - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


def ring_edges(poly):
    return [(poly[i], poly[(i + 1) % len(poly)]) for i in range(len(poly))]


def main():
    src, out, n, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    p = json.load(open(src))
    radius = p.get("robot", {}).get("radius", 0.3)
    edges, solids = [], []
    for layer in (p.get("floorplan") or {}).get("layers", []):
        if not layer.get("occludes", False):
            continue
        wall = any(w in layer["name"].upper() for w in WALL_WORDS)
        for o in layer["outlines"]:
            pts = [tuple(q) for q in o]
            closed = len(pts) > 2 and pts[0] == pts[-1]
            if closed:
                pts = pts[:-1]
            edges += ring_edges(pts) if closed else list(zip(pts, pts[1:]))
            if closed and not wall:
                solids.append(pts)
    missions = []
    for area in p["areas"]:
        outline = [tuple(q) for q in area["outline"]]
        holes = [[tuple(q) for q in h] for h in area.get("holes", [])]
        all_edges = edges + ring_edges(outline) + [e for h in holes for e in ring_edges(h)]

        def free(q, r=radius):
            return (inside(outline, q) and not any(inside(h, q) for h in holes)
                    and not any(inside(s, q) for s in solids)
                    and all(seg_dist(q, a, b) >= r for a, b in all_edges))

        def clear(a, b):
            k = max(1, int(math.ceil(math.dist(a, b) / 0.1)))
            return all(free((a[0] + (b[0] - a[0]) * i / k, a[1] + (b[1] - a[1]) * i / k), radius + 0.02)
                       for i in range(k + 1))

        # Corners of the racks and holes, pushed out diagonally past the clearance.
        corners = []
        for poly in solids + holes:
            cx = sum(q[0] for q in poly) / len(poly)
            cy = sum(q[1] for q in poly) / len(poly)
            for q in poly:
                dx, dy = math.copysign(1, q[0] - cx), math.copysign(1, q[1] - cy)
                c = (q[0] + dx * (radius + 0.1), q[1] + dy * (radius + 0.1))
                if free(c, radius + 0.05):
                    corners.append(c)
        xs, ys = [q[0] for q in outline], [q[1] for q in outline]
        rng = random.Random(seed)
        k = 0
        for _ in range(200 * n):
            if k == n:
                break
            a = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
            b = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
            if math.dist(a, b) < 10 or not free(a, radius + 0.05) or not free(b, radius + 0.05):
                continue
            nodes = [a, b] + corners
            best, back, heap = {0: 0.0}, {}, [(0.0, 0)]
            while heap:
                d, i = heapq.heappop(heap)
                if i == 1:
                    break
                if d > best.get(i, math.inf):
                    continue
                for j in range(len(nodes)):
                    if j != i and d + math.dist(nodes[i], nodes[j]) < best.get(j, math.inf) and clear(nodes[i], nodes[j]):
                        best[j] = d + math.dist(nodes[i], nodes[j])
                        back[j] = i
                        heapq.heappush(heap, (best[j], j))
            if 1 not in back:
                continue
            path, i = [b], 1
            while i != 0:
                i = back[i]
                path.append(nodes[i])
            path.reverse()
            k += 1
            missions.append({"name": "%s / outside mission %d" % (area["name"], k), "closed": False,
                             "cruise_speed": area.get("speed", p.get("robot", {}).get("cruise_speed", 0.5)),
                             "waypoints": [{"x": q[0], "y": q[1]} for q in path]})
        if "d_max" in area:
            p.setdefault("regions", []).append({"name": area["name"], "d_max": area["d_max"],
                                                "polygon": area["outline"]})
    p["areas"] = []
    p["trajectories"] = missions
    json.dump(p, open(out, "w"), indent=1)
    print(len(missions))


if __name__ == "__main__":
    main()
