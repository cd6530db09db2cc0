#!/usr/bin/python3
"""Reads a marker's pose back from each document as its consumer does, and prints one line a marker:
"KEY VALUE x y z nx ny nz ax ay az": the centre of the printed face, the face's normal (the marker's z axis)
and the marker's x axis, in the plan's frame (x east, y north, z up; metres). KEY is "number" where the
document numbers its markers, "code" where it keeps them by code (the localizers' maps).

  check_pose.py fiducial MAP.txt        fiducial_slam's loadMap: id x y z rx ry rz (deg, R = Rz Ry Rx) ...
  check_pose.py ros1 TAGS.yaml          apriltag_ros' bundle layout: id x y z qw qx qy qz (PyYAML)
  check_pose.py ros2 LAUNCH.xml CODES   tf2's static_transform_publisher arguments; CODES maps frame -> code
                                        ("frame=code,frame=code", from the parameters file)
  check_pose.py sdf WORLD.sdf           SDFormat: each marker plate's <pose> (x y z roll pitch yaw) and <box>;
                                        the face is the plate's +z side
  check_pose.py gltf SCENE.gltf         glTF 2.0: each marker node's matrix (column-major, y up) over the
                                        shared square that faces -y in its own frame
  check_pose.py dxf PLAN.dxf            ezdxf: each MARKER insert's point (z its elevation), its rotation
                                        (the block's +y is the top edge, or where a vertical plate faces) and
                                        its FACE attribute"""
import json
import math
import re
import sys
import xml.etree.ElementTree as ET


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def col(m, j):
    return [m[0][j], m[1][j], m[2][j]]


def quat(w, x, y, z):
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def show(key, value, p, r):
    print(key, value, *(f"{v:.6f}" for v in list(p) + col(r, 2) + col(r, 0)))


kind, path = sys.argv[1], sys.argv[2]
if kind == "fiducial":
    for line in open(path):
        f = line.split()
        i, x, y, z, a, b, c = int(f[0]), *map(float, f[1:7])
        show("code", i, (x, y, z), mul(rz(math.radians(c)), mul(ry(math.radians(b)), rx(math.radians(a)))))
elif kind == "ros1":
    import yaml
    for t in yaml.safe_load(open(path))["tag_bundles"][0]["layout"]:
        show("code", t["id"], (t["x"], t["y"], t["z"]), quat(t["qw"], t["qx"], t["qy"], t["qz"]))
elif kind == "ros2":
    codes = dict(kv.split("=") for kv in sys.argv[3].split(","))
    for n in ET.parse(path).getroot().findall("node"):
        a = n.get("args").split()
        v = {a[k][2:]: a[k + 1] for k in range(0, len(a), 2)}
        r = quat(*(float(v[k]) for k in ("qw", "qx", "qy", "qz")))
        show("code", codes[v["child-frame-id"]], (float(v["x"]), float(v["y"]), float(v["z"])), r)
elif kind == "sdf":
    for m in ET.parse(path).getroot().iter("model"):
        name = m.get("name")
        if not name.startswith("marker_"):
            continue
        x, y, z, a, b, c = map(float, m.find("pose").text.split())
        t = float(m.find(".//box/size").text.split()[2])
        r = mul(rz(c), mul(ry(b), rx(a)))
        n = col(r, 2)
        show("number", name.rsplit("_", 1)[1], (x + 0.5 * t * n[0], y + 0.5 * t * n[1], z + 0.5 * t * n[2]), r)
elif kind == "gltf":
    for node in json.load(open(path))["nodes"]:
        if "matrix" not in node or node.get("name", "") == "ceiling":
            continue
        m = node["matrix"]  # column-major
        g = [[m[0], m[4], m[8]], [m[1], m[5], m[9]], [m[2], m[6], m[10]]]
        # glTF (x, y up, z) is the plan's (x, z, -y): C maps plan to glTF.
        C = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]
        Ct = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
        plan = mul(Ct, mul(g, C))  # the node's turn (with its scale) in the plan's frame
        unit = lambda v: [e / math.sqrt(sum(q * q for q in v)) for e in v]
        normal = unit([-plan[i][2] for i in range(3)])  # the square faces -y in glTF: -z of the plan, turned
        xaxis = unit([plan[i][0] for i in range(3)])
        r = [[xaxis[i], 0.0, normal[i]] for i in range(3)]
        show("number", node["name"].split()[0], (m[12], -m[14], m[13]), r)
elif kind == "dxf":
    import ezdxf
    doc = ezdxf.readfile(path)
    for ins in doc.modelspace().query('INSERT[name=="MARKER"]'):
        att = {a.dxf.tag: a.dxf.text for a in ins.attribs}
        x, y, z = ins.dxf.insert
        k = 1000.0 if doc.header.get("$INSUNITS", 6) == 4 else 1.0
        top = math.radians(ins.dxf.rotation) + math.pi / 2  # where the block's +y points on the plan
        face = att["FACE"]
        if face == "VERTICAL":
            n, xa = (math.cos(top), math.sin(top), 0.0), (-math.sin(top), math.cos(top), 0.0)
        elif face == "DOWN":
            n, xa = (0.0, 0.0, -1.0), (math.cos(top + math.pi / 2), math.sin(top + math.pi / 2), 0.0)
        else:
            n, xa = (0.0, 0.0, 1.0), (math.cos(top - math.pi / 2), math.sin(top - math.pi / 2), 0.0)
        r = [[xa[i], 0.0, n[i]] for i in range(3)]
        show("number", att["ID"], (x / k, y / k, z / k), r)
else:
    sys.exit("unknown kind " + kind)
