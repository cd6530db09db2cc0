#!/usr/bin/env python3
"""Writes the two free-navigation examples from the shipped 60 m x 40 m hall (docs/model.md, Free navigation):
projects/warehouse-60x40-amr.json (ceiling camera markers) and projects/warehouse-60x40-nav350-amr.json (NAV350
reflectors on the racks). The hall's aisles and cross-aisles are one area; the racks and walls of
warehouse-60x40-nav350-racks.json are its floor plan, so the area's drivable part leaves them out by itself.
Both are written without landmarks; tools/place_examples.sh places them."""
import json
import pathlib

root = pathlib.Path(__file__).resolve().parent.parent / "projects"
racks = json.loads((root / "warehouse-60x40-nav350-racks.json").read_text())
camera = json.loads((root / "two-halls-60x40-camera.json").read_text())

area = {"name": "hall floor", "outline": [[0, 0], [60, 0], [60, 40], [0, 40]], "speed": 1.0,
        "lane_spacing": 1.0, "headings": 8}


def project(name, description, base, sensor, extra):
    p = {"format": "waymark-project", "version": racks["version"], "name": name, "description": description,
         "bounds": [0, 0, 60, 40], "robot": base["robot"], "sensor": sensor, "p_min": 0.99, "d_max": 0.5,
         "trajectories": [], "regions": [], "areas": [area], "landmarks": [], "floorplan": racks["floorplan"]}
    p.update(extra)
    return p


amr = project("Warehouse 60 m x 40 m, AMRs driving freely, ceiling camera markers",
              "The hall of warehouse-60x40-nav350-racks.json, its aisles and cross-aisles one free-navigation area: "
              "AMRs plan their own paths at 1 m/s. Upward camera, AprilTag markers on the 6 m ceiling.",
              camera, "camera-marker", {"ceiling_height": 6.0, "mounting": {"min_spacing": 0.5, "allowed": [],
                                                                            "forbidden": []}})
nav = project("Warehouse 60 m x 40 m, AMRs driving freely, NAV350 reflectors on the racks",
              "The hall of warehouse-60x40-nav350-racks.json, its aisles and cross-aisles one free-navigation area: "
              "AMRs plan their own paths at 1 m/s. SICK NAV350, reflectors on the rack faces and walls, three in "
              "view to navigate.", racks, racks["sensor"], {"mounting": racks["mounting"]})
# A NAV350 truck is about 1.2 m wide: it keeps 0.6 m from the racks, which also keeps its scanner beyond the
# reflectors' 0.5 m minimum range on the faces it drives along.
nav["robot"] = dict(racks["robot"], radius=0.6)
for name, p in (("warehouse-60x40-amr.json", amr), ("warehouse-60x40-nav350-amr.json", nav)):
    (root / name).write_text(json.dumps(p, indent=2) + "\n")
    print(root / name)
