#!/usr/bin/env python3
"""Writes the task definitions of the example projects T1..T5 (000 Fig. 2-3) without landmarks.

Landmarks are then placed by `waymark place` (see tools/place_examples.sh); this script only fixes
the geometry, so that every example can be regenerated from it."""
import json, math, sys, pathlib

OUT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "projects")
SENSORS = {"range": "range", "bearing": "bearing", "range-bearing": "range-and-bearing"}

def wp(x, y, dwell=0.0):
    w = {"x": round(x, 4), "y": round(y, 4)}
    if dwell > 0:
        w["dwell"] = dwell
    return w

def sampled(fx, fy, n):
    return [wp(fx(2 * math.pi * k / n), fy(2 * math.pi * k / n)) for k in range(n)]

def tasks():
    yield ("t1", "figure-eight", "T1 figure eight", [{
        "name": "figure eight", "closed": True,
        "waypoints": sampled(lambda s: 7.5 + 5.0 * math.sin(s), lambda s: 7.5 + 3.0 * math.sin(2 * s), 72)}], [], None)
    yield ("t2", "square", "T2 square", [{
        "name": "square", "closed": True,
        "waypoints": [wp(3.5, 3.5), wp(11.5, 3.5), wp(11.5, 11.5), wp(3.5, 11.5)]}], [], None)
    yield ("t3", "curve", "T3 curved shape", [{
        "name": "curve", "closed": True,
        "waypoints": sampled(lambda s: 7.5 + (3.5 + 1.0 * math.sin(3 * s)) * math.cos(s),
                             lambda s: 7.5 + (3.5 + 1.0 * math.sin(3 * s)) * math.sin(s), 72)}], [], None)
    rows = [3.0, 6.0, 9.0, 12.0]
    sweep = []
    for i, y in enumerate(rows):
        xs = (2.5, 12.5) if i % 2 == 0 else (12.5, 2.5)
        sweep += [wp(xs[0], y), wp(xs[1], y)]
    yield ("t4", "sweep", "T4 sweeping", [{"name": "sweep", "closed": False, "waypoints": sweep}], [], None)
    pick, drop = (3.0, 7.5), (12.0, 7.5)
    yield ("t5", "pick-place", "T5 pick and place", [{
        "name": "pick and place", "closed": True,
        "waypoints": [wp(*pick, dwell=3.0), wp(7.5, 10.0), wp(*drop, dwell=3.0), wp(7.5, 5.0)]}],
        [{"name": "pick-up zone", "d_max": 0.2, "rect": [pick[0] - 0.6, pick[1] - 0.6, pick[0] + 0.6, pick[1] + 0.6]},
         {"name": "deposit zone", "d_max": 0.2, "rect": [drop[0] - 0.6, drop[1] - 0.6, drop[0] + 0.6, drop[1] + 0.6]}],
        # 000 VI-A: "we simulated a more precise robotic system ... scaled down the noise values"
        {"sigma_v": 0.05, "sigma_omega": 0.1, "sigma_r": 0.1, "sigma_b": math.radians(5.0)})

def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for key, shape, title, trajectories, regions, robot in tasks():
        for sensor, words in SENSORS.items():
            doc = {
                "format": "waymark-project", "version": 1,
                "name": f"{title} ({words})",
                "description": f"000 Fig. 2-3 task {key.upper()} in a 15 m x 15 m hall, {words} sensor",
                "bounds": [0, 0, 15, 15],
                "robot": dict({"profile": "reference" if robot is None else "precise"}, **(robot or {})),
                "sensor": sensor, "p_min": 0.99, "d_max": 0.5,
                "trajectories": trajectories, "regions": regions, "landmarks": [],
            }
            path = OUT / f"{key}-{shape}-{sensor}.json"
            path.write_text(json.dumps(doc, indent=2) + "\n")
            print(path)
        if key in ("t1", "t5"):
            # The same task for an upward camera reading AprilTags on a 4 m ceiling (docs/model.md, Hardware
            # sensors): the profile brings the lens, the marker size and the camera noise.
            motion = {k: v for k, v in (robot or {}).items() if k in ("sigma_v", "sigma_omega")}
            doc = {
                "format": "waymark-project", "version": 1,
                "name": f"{title} (ceiling camera)",
                "description": f"000 Fig. 2-3 task {key.upper()} in a 15 m x 15 m hall, an upward camera reading "
                               "AprilTag 36h11 markers on a 4 m ceiling",
                "bounds": [0, 0, 15, 15],
                "robot": dict({"profile": "ceiling-camera-apriltag"}, **motion),
                "sensor": "camera-marker", "p_min": 0.99, "d_max": 0.5, "ceiling_height": 4.0,
                "trajectories": trajectories, "regions": regions, "landmarks": [],
            }
            path = OUT / f"{key}-{shape}-camera-marker.json"
            path.write_text(json.dumps(doc, indent=2) + "\n")
            print(path)

main()
