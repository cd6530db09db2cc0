#!/usr/bin/python3
"""Reads the marker orientation back from an installation document with Python's own readers, one line
per marker: "NUMBER YAW_DEG TOP_EDGE_DEG" (csv, json) or "NUMBER TOP_EDGE_DEG" (svg: from the drawn
symbol, whose first point is its tip). For tests/cli/test_marker_yaw.cpp.
Usage: check_yaw.py csv|json|svg FILE"""
import csv
import json
import math
import sys
import xml.etree.ElementTree as ET

kind, path = sys.argv[1], sys.argv[2]
if kind == "csv":
    with open(path, encoding="utf-8-sig", newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head = rows[0]
    for r in rows[1:]:
        m = dict(zip(head, r))
        print(m["number"], float(m["yaw_deg"]), float(m["top_edge_deg"]), m["face"])
elif kind == "json":
    for m in json.load(open(path))["markers"]:
        print(m["number"], m["yaw_deg"], m["top_edge_deg"], m["face"])
else:
    ns = {"svg": "http://www.w3.org/2000/svg"}
    for g in ET.parse(path).getroot().iter("{http://www.w3.org/2000/svg}g"):
        gid = g.get("id") or ""
        if not gid.startswith("marker-"):
            continue
        poly = g.find("svg:polygon", ns)
        pts = [tuple(map(float, p.split(","))) for p in poly.get("points").split()]
        tip, rest = pts[0], pts[1:]
        cx, cy = sum(p[0] for p in rest) / len(rest), sum(p[1] for p in rest) / len(rest)
        print(gid[len("marker-"):], math.degrees(math.atan2(-(tip[1] - cy), tip[0] - cx)))  # SVG y points down
