"""Minimal reader for floatsph's appended-raw VTU snapshots."""
import os
import re
import xml.etree.ElementTree as ET

import numpy as np

_TYPES = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "Int64": "<i8",
          "UInt8": "<u1", "Int8": "<i1", "UInt32": "<u4", "UInt64": "<u8"}


def read_vtu(path):
    """Returns {name: array} with 'points' (n, 3) and the point fields."""
    with open(path, "rb") as f:
        raw = f.read()
    i = raw.find(b"<AppendedData")
    j = raw.find(b"_", i) + 1
    head = raw[:i].decode("utf-8", "replace")
    m = re.search(r'header_type="(\w+)"', head)
    htype = _TYPES[m.group(1)] if m else "<u4"
    hsize = np.dtype(htype).itemsize
    out = {}
    in_points = False
    for m in re.finditer(r"<(/?)(Points|DataArray)([^>]*)>", head):
        closing, tag, attrs = m.group(1), m.group(2), m.group(3)
        if tag == "Points":
            in_points = not closing and not attrs.rstrip().endswith("/")
            continue
        a = dict(re.findall(r'(\w+)="([^"]*)"', attrs))
        if a.get("format") != "appended":
            continue
        off = j + int(a["offset"])
        nbytes = int(np.frombuffer(raw[off:off + hsize], dtype=htype)[0])
        arr = np.frombuffer(raw[off + hsize:off + hsize + nbytes], dtype=_TYPES[a["type"]])
        nc = int(a.get("NumberOfComponents", "1"))
        if nc > 1:
            arr = arr.reshape(-1, nc)
        out["points" if in_points else a["Name"]] = arr
    return out


def snapshots(out_dir):
    """[(time, path)] from particles.pvd, sorted by time."""
    pvd = os.path.join(out_dir, "particles.pvd")
    if not os.path.isfile(pvd):
        return []
    root = ET.parse(pvd).getroot()
    res = []
    for ds in root.iter("DataSet"):
        res.append((float(ds.get("timestep")), os.path.join(out_dir, ds.get("file"))))
    res.sort()
    return res
