#!/usr/bin/python3
"""Reads a Waymark DXF with ezdxf (an independent reader): audits it and prints what a CAD user pulls
from it, one fact a line, for tests/cli/test_export_readers.cpp to compare with the plan.
Usage: check_dxf.py FILE.dxf"""
import sys

import ezdxf

doc = ezdxf.readfile(sys.argv[1])
auditor = doc.audit()
print("errors", len(auditor.errors))
print("fixes", len(auditor.fixes))
print("insunits", doc.header.get("$INSUNITS", 0))
print("extmin", *doc.header.get("$EXTMIN", (0, 0, 0))[:2])
print("extmax", *doc.header.get("$EXTMAX", (0, 0, 0))[:2])
vport = doc.viewports.get("*Active")
if vport:
    v = vport[0]
    print("view", v.dxf.center[0], v.dxf.center[1], v.dxf.height)
print("block", "MARKER" in doc.blocks)
print("layers", " ".join(sorted(l.dxf.name for l in doc.layers)))
for insert in doc.modelspace().query('INSERT[name=="MARKER"]'):
    attribs = {a.dxf.tag: a.dxf.text for a in insert.attribs}
    x, y, z = insert.dxf.insert
    fields = [attribs.get("ID"), attribs.get("CODE"), attribs.get("NAME"), f"{x:.6f}", f"{y:.6f}", f"{z:.6f}",
              f"{insert.dxf.xscale:.6f}", attribs.get("HEIGHT"), attribs.get("SIZE"), attribs.get("FAMILY")]
    print("\t".join(["marker"] + [str(f) for f in fields]))  # tabs: an attribute may be empty
    # The orientation: the YAW attribute and the block's turn (its +y is the printed image's top edge).
    print("\t".join(["yaw", attribs.get("ID"), attribs.get("YAW"), attribs.get("FACE"), f"{insert.dxf.rotation:.6f}"]))
