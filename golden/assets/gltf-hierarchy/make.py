#!/usr/bin/env python3
"""Writes hierarchy.gltf: a small glTF 2.0 file of our own for mmm's hierarchical goldens.

A parent node (a flat plate, turned 20 degrees about z and moved down) whose rotation about y
is animated, with a child node (a column standing on the plate, turned 30 degrees about y)
whose mesh has one morph target (the top four corners pushed out and up: a flared column) and
a weights animation. Plus a camera node looking at the plate from the front and above.

Animation "Sway" (LINEAR, keys at 0, 1 and 2 s):
  parent rotation about y: 0, 45, 90 degrees; child weight: 0, 1, 0.5.

Everything is embedded as base64 data URIs, so the .gltf is the whole asset. Run it from any
folder; it writes next to itself. Output is deterministic (same bytes every run).
"""
import base64
import json
import math
import pathlib
import struct


def box(sx, sy, sz):
    """A box centred on the origin: 24 vertices (flat normals per face), 36 indices."""
    faces = [  # normal, two in-plane axes (u, v) with u x v = normal
        ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
    ]
    half = (sx / 2, sy / 2, sz / 2)
    positions, normals, indices = [], [], []
    for n, u, v in faces:
        base = len(positions)
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [(n[i] + a * u[i] + b * v[i]) * half[i] for i in range(3)]
            positions.append(p)
            normals.append(list(n))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, indices


def quat_y(degrees):
    h = math.radians(degrees) / 2
    return [0.0, math.sin(h), 0.0, math.cos(h)]


def quat_z(degrees):
    h = math.radians(degrees) / 2
    return [0.0, 0.0, math.sin(h), math.cos(h)]


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def add(self, values, fmt, component, type_, count, minmax=None, target=None):
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        self.data += struct.pack("<" + fmt * len(values), *values)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset}
        if target:
            view["target"] = target
        self.views.append(view)
        accessor = {"bufferView": len(self.views) - 1, "componentType": component, "count": count, "type": type_}
        if minmax:
            accessor["min"], accessor["max"] = minmax
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def vec3s(self, rows, target=34962):
        flat = [c for r in rows for c in r]
        lo = [min(r[i] for r in rows) for i in range(3)]
        hi = [max(r[i] for r in rows) for i in range(3)]
        # min/max as float32 values, as the spec asks for POSITION
        f32 = lambda x: struct.unpack("<f", struct.pack("<f", x))[0]
        return self.add(flat, "f", 5126, "VEC3", len(rows), ([f32(x) for x in lo], [f32(x) for x in hi]), target)

    def indices(self, values):
        return self.add(values, "H", 5123, "SCALAR", len(values), target=34963)

    def floats(self, values, type_="SCALAR", minmax=False):
        width = {"SCALAR": 1, "VEC4": 4}[type_]
        mm = ([min(values)], [max(values)]) if minmax else None
        return self.add(values, "f", 5126, type_, len(values) // width, mm)


def main():
    buf = Buffer()
    plate_p, plate_n, plate_i = box(2.4, 0.2, 1.6)
    column_p, column_n, column_i = box(0.5, 1.4, 0.5)
    flare = [[p[0] * 1.2, 0.4, p[2] * 1.2] if p[1] > 0 else [0.0, 0.0, 0.0] for p in column_p]

    plate = {"attributes": {"POSITION": buf.vec3s(plate_p), "NORMAL": buf.vec3s(plate_n)},
             "indices": buf.indices(plate_i), "material": 0}
    column = {"attributes": {"POSITION": buf.vec3s(column_p), "NORMAL": buf.vec3s(column_n)},
              "indices": buf.indices(column_i), "material": 1,
              "targets": [{"POSITION": buf.vec3s(flare, target=None)}]}
    times = buf.floats([0.0, 1.0, 2.0], minmax=True)
    rotations = buf.floats(quat_y(0) + quat_y(45) + quat_y(90), "VEC4")
    weights = buf.floats([0.0, 1.0, 0.5])

    gltf = {
        "asset": {"version": "2.0", "generator": "mmm golden/assets/gltf-hierarchy/make.py"},
        "scene": 0,
        "scenes": [{"name": "Scene", "nodes": [0, 2]}],
        "nodes": [
            {"name": "Plate", "mesh": 0, "translation": [0.0, -0.5, 0.0], "rotation": quat_z(20), "children": [1]},
            {"name": "Column", "mesh": 1, "translation": [0.6, 0.8, 0.0], "rotation": quat_y(30)},
            {"name": "Camera", "camera": 0, "translation": [0.0, 1.6, 5.0], "rotation": [-0.1521233, 0.0, 0.0, 0.9883615]},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.5, "zfar": 20.0}}],
        "meshes": [
            {"name": "Plate", "primitives": [plate]},
            {"name": "Column", "primitives": [column], "weights": [0.0], "extras": {"targetNames": ["flare"]}},
        ],
        "materials": [
            {"name": "PlateRed", "pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.3, 0.2, 1.0], "metallicFactor": 0.0}},
            {"name": "ColumnBlue", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.5, 0.9, 1.0], "metallicFactor": 0.0}},
        ],
        "animations": [{
            "name": "Sway",
            "samplers": [{"input": times, "output": rotations, "interpolation": "LINEAR"},
                         {"input": times, "output": weights, "interpolation": "LINEAR"}],
            "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                         {"sampler": 1, "target": {"node": 1, "path": "weights"}}],
        }],
        "accessors": buf.accessors,
        "bufferViews": buf.views,
        "buffers": [{"byteLength": len(buf.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buf.data)).decode()}],
    }
    out = pathlib.Path(__file__).with_name("hierarchy.gltf")
    out.write_text(json.dumps(gltf, indent=1) + "\n")
    print(f"wrote {out} ({len(buf.data)} buffer bytes)")


if __name__ == "__main__":
    main()
