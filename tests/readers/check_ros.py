#!/usr/bin/python3
"""Reads Waymark's ROS marker maps the way their consumers do, and prints one fact a line for
tests/cli/test_localizer_readers.cpp to compare with the plan. Exits 1 with the reason where a consumer
would refuse the file or silently ignore part of it.

  check_ros.py ros1 TAGS.yaml SETTINGS.yaml
      rosparam (PyYAML) loads both files into the node's namespace; apriltag_ros (ROS 1,
      common_functions.cpp) takes tag_family from settings.yaml and the standalone tags and bundles
      from tags.yaml.
  check_ros.py ros2 PARAMS.yaml LAUNCH.xml NODE
      rcl's parameter file parser: top-level keys are node names ("/**" matches every node), then
      ros__parameters, nested keys joined by "."; arrays must be homogeneous. NODE is the fully
      qualified name the node runs as (apriltag_ros' launch file: /apriltag/apriltag). apriltag_ros'
      AprilTagNode then needs family among its eight, and tag.ids, tag.frames, tag.sizes of one length.
      LAUNCH.xml is read as ros2 launch reads an XML launch file; each node must be tf2_ros'
      static_transform_publisher with its named arguments.
  check_ros.py fiducial LAUNCH [NAME:=VALUE ...]
      roslaunch (ROS 1, xmlloader.py) reads the launch file beside fiducial_slam's map.txt: an <arg>
      without a default must be given on the command line, $(arg NAME) and $(dirname) are substituted,
      and a <param> value is typed as roslaunch types it (int, float, bool, else str). aruco_detect needs
      an int dictionary among OpenCV's 21 and a float fiducial_len; fiducial_slam a map_file."""
import argparse
import re
import sys
import xml.etree.ElementTree as ET

import yaml

FAMILIES_ROS1 = {"tag36h11", "tag25h9", "tag16h5", "tagCustom48h12", "tagCircle21h7", "tagCircle49h12",
                 "tagStandard41h12", "tagStandard52h13"}
FAMILIES_ROS2 = {f[3:] for f in FAMILIES_ROS1}
FRAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")  # what tf2 and a launch argument take without quoting


def fail(why):
    print("refused", why)
    sys.exit(1)


def frame(name):
    if not isinstance(name, str) or not FRAME.match(name):
        fail(f"frame name {name!r} is not a TF frame name")
    return name


def ros1(tags_file, settings_file):
    tags = yaml.safe_load(open(tags_file))
    settings = yaml.safe_load(open(settings_file))
    family = settings.get("tag_family")
    if family not in FAMILIES_ROS1:
        fail(f"tag_family {family!r}")
    print("family", family)
    seen = set()
    for t in tags.get("standalone_tags", []):
        if not isinstance(t["id"], int) or not isinstance(t["size"], float):
            fail(f"standalone tag {t}")
        if t["id"] in seen:
            fail(f"id {t['id']} twice: the node keeps one description per id")
        seen.add(t["id"])
        print("tag", t["id"], frame(t["name"]), t["size"])
    for b in tags.get("tag_bundles", []):
        frame(b["name"])
        ids = set()
        for t in b["layout"]:
            if t["id"] in ids:
                fail(f"id {t['id']} twice in bundle {b['name']}")
            ids.add(t["id"])
            print("bundle", t["id"], *(float(t[k]) for k in ("size", "x", "y", "z", "qw", "qx", "qy", "qz")))


def node_matches(key, node):
    if key in ("/**", "**"):
        return True
    return ("/" + key.lstrip("/")) == node


def flatten(prefix, value, out):
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(prefix + ("." if prefix else "") + str(k), v, out)
    else:
        out[prefix] = value


def ros2(params_file, launch_file, node):
    doc = yaml.safe_load(open(params_file))
    params = {}
    for key, body in doc.items():
        if not isinstance(body, dict) or "ros__parameters" not in body:
            fail(f"{key}: no ros__parameters")
        if node_matches(key, node):
            flatten("", body["ros__parameters"], params)
    if not params:
        fail(f"no parameters for node {node} (keys: {', '.join(doc)})")
    for name, value in params.items():
        if isinstance(value, list) and len({type(v) for v in value}) > 1:
            fail(f"{name}: an array of mixed types")
    family, size = params.get("family", "36h11"), params.get("size", 1.0)
    if family not in FAMILIES_ROS2:
        fail(f"family {family!r}")
    if not isinstance(size, float) or size <= 0:
        fail(f"size {size!r}")
    ids, frames, sizes = params.get("tag.ids", []), params.get("tag.frames", []), params.get("tag.sizes", [])
    if not (len(ids) == len(frames) == len(sizes)):
        fail("tag.ids, tag.frames and tag.sizes differ in length")
    if len(set(ids)) != len(ids):
        fail("an id twice in tag.ids: the node maps each id to one frame")
    print("family", family)
    print("size", size)
    for i, f, s in zip(ids, frames, sizes):
        if not isinstance(i, int) or not isinstance(s, float):
            fail(f"tag {i}: id or size of the wrong type")
        print("tag", i, frame(f), s)
    args = argparse.ArgumentParser(add_help=False)
    for a in ("x", "y", "z", "qx", "qy", "qz", "qw", "roll", "pitch", "yaw"):
        args.add_argument("--" + a, type=float)
    args.add_argument("--frame-id", required=True)
    args.add_argument("--child-frame-id", required=True)
    root = ET.parse(launch_file).getroot()
    if root.tag != "launch":
        fail("the launch file's root is not <launch>")
    names = set()
    for n in root:
        if n.tag != "node" or n.get("pkg") != "tf2_ros" or n.get("exec") != "static_transform_publisher":
            fail(f"not a static_transform_publisher: {n.attrib}")
        if n.get("name") in names:
            fail(f"node name {n.get('name')} twice")
        names.add(n.get("name"))
        a = args.parse_args(n.get("args").split())
        print("tf", frame(a.frame_id), frame(a.child_frame_id), a.x, a.y, a.z, a.qw, a.qx, a.qy, a.qz)


def typed(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.strip().lower(), text)


def fiducial(launch_file, given):
    import os
    root = ET.parse(launch_file).getroot()
    if root.tag != "launch":
        fail("the root is not <launch>")
    args = {}
    for a in root.findall("arg"):
        name = a.get("name")
        if name in given:
            args[name] = given[name]
        elif a.get("value") is not None or a.get("default") is not None:
            args[name] = a.get("value") if a.get("value") is not None else a.get("default")
    def resolve(text):
        def arg(m):
            if m.group(1) not in args:
                fail(f"arg '{m.group(1)}' is not set")
            return args[m.group(1)]
        text = re.sub(r"\$\(arg ([A-Za-z_][A-Za-z0-9_]*)\)", arg, text)
        return text.replace("$(dirname)", os.path.dirname(os.path.abspath(launch_file)))
    params = {}
    for n in root.findall("node"):
        key = f"{n.get('pkg')}/{n.get('type')}"
        params[key] = {p.get("name"): typed(resolve(p.get("value"))) for p in n.findall("param")}
    detect, slam = params.get("aruco_detect/aruco_detect"), params.get("fiducial_slam/fiducial_slam")
    if detect is None or slam is None:
        fail(f"aruco_detect and fiducial_slam are not both launched: {sorted(params)}")
    if not isinstance(detect.get("dictionary"), int) or not 0 <= detect["dictionary"] <= 20:
        fail(f"dictionary {detect.get('dictionary')!r} is not one of OpenCV's")
    if not isinstance(detect.get("fiducial_len"), (int, float)) or detect["fiducial_len"] <= 0:
        fail(f"fiducial_len {detect.get('fiducial_len')!r} is not a length")
    print("dictionary", detect["dictionary"])
    print("fiducial_len", float(detect["fiducial_len"]))
    print("map_file", slam.get("map_file"))


if sys.argv[1] == "ros1":
    ros1(sys.argv[2], sys.argv[3])
elif sys.argv[1] == "fiducial":
    fiducial(sys.argv[2], dict(a.split(":=", 1) for a in sys.argv[3:]))
else:
    ros2(sys.argv[2], sys.argv[3], sys.argv[4])
