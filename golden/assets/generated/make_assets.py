#!/usr/bin/env python3
"""Writes the generated meshes and textures of the golden scenes (this folder).

Run it from anywhere: `python3 golden/assets/generated/make_assets.py`. The output is checked in;
the script is kept so anyone can see how each asset was made and regenerate it. Only the standard
library is used (PNGs are written by hand: zlib + CRC chunks; the Softimage PIC face by the encoder in
tests/data/textures/make_textures.py). Numbers are printed with %.6f so the
files are the same on every machine.
"""
import math
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, text):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write(text)


def png(name, width, height, pixel):
    """pixel(x, y) -> (r, g, b, a) bytes; row 0 is the top of the image."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)  # filter type: none
        for x in range(width):
            raw.extend(pixel(x, y))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8-bit RGBA
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def obj(name, positions, faces, normals=None, uvs=None, colors=None, mtl=None, comment=""):
    """faces: lists of vertex indices (0-based); v, vt, vn share the index."""
    lines = ["# " + comment] if comment else []
    if mtl:
        lines += ["mtllib " + mtl, "usemtl " + os.path.splitext(mtl)[0]]
    for i, p in enumerate(positions):
        if colors:
            c = colors[i]
            lines.append("v %.6f %.6f %.6f %.6f %.6f %.6f" % (p[0], p[1], p[2], c[0], c[1], c[2]))
        else:
            lines.append("v %.6f %.6f %.6f" % p)
    for t in uvs or []:
        lines.append("vt %.6f %.6f" % t)
    for n in normals or []:
        lines.append("vn %.6f %.6f %.6f" % n)
    for f in faces:
        def corner(i):
            i += 1
            if uvs and normals:
                return "%d/%d/%d" % (i, i, i)
            if uvs:
                return "%d/%d" % (i, i)
            if normals:
                return "%d//%d" % (i, i)
            return "%d" % i
        lines.append("f " + " ".join(corner(i) for i in f))
    write(name, "\n".join(lines) + "\n")


# ---- cube and twisted cube: 24 vertices (4 per face), per-face normals and 0..1 uvs ----------

CUBE_FACES = [  # (normal, u axis, v axis)
    ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
]


def cube_vertices():
    pos, nrm, uv, faces = [], [], [], []
    for n, u, v in CUBE_FACES:
        base = len(pos)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):  # CCW seen from outside
            pos.append(tuple(0.5 * (n[k] + su * u[k] + sv * v[k]) for k in range(3)))
            nrm.append(n)
            uv.append(((su + 1) / 2, (sv + 1) / 2))
        faces.append([base, base + 1, base + 2, base + 3])
    return pos, nrm, uv, faces


def rotate_y(p, angle):
    c, s = math.cos(angle), math.sin(angle)
    return (c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2])


def make_cubes():
    write("cube.mtl", "newmtl cube\nKa 0.2 0.2 0.2\nKd 0.8 0.6 0.3\nKs 0.6 0.6 0.6\nNs 200\nmap_Kd uvgrid.png\n")
    pos, nrm, uv, faces = cube_vertices()
    obj("cube.obj", pos, faces, nrm, uv, mtl="cube.mtl", comment="unit cube, 4 vertices per face (quads)")
    # Twist about y: the top turns +45 degrees, the bottom -45; normals turn with their vertex.
    twisted = [rotate_y(p, math.radians(90.0) * p[1]) for p in pos]
    tn = [rotate_y(n, math.radians(90.0) * p[1]) for p, n in zip(pos, nrm)]
    obj("cube_twisted.obj", twisted, faces, tn, uv, mtl="cube.mtl",
        comment="the cube twisted by 90 degrees from bottom to top; same face list as cube.obj")
    # Vertex-coloured cube for color_material / unlit scenes: colour = position + 0.5.
    colors = [tuple(c + 0.5 for c in p) for p in pos]
    obj("cube_colors.obj", pos, faces, nrm, colors=colors, comment="unit cube with vertex colours (v x y z r g b)")


# ---- UV sphere ---------------------------------------------------------------------------------

def make_sphere(stacks=24, slices=32):
    pos, nrm, uv, faces = [], [], [], []
    for i in range(stacks + 1):
        phi = math.pi * i / stacks
        for j in range(slices + 1):
            theta = 2 * math.pi * j / slices
            n = (math.sin(phi) * math.cos(theta), math.cos(phi), -math.sin(phi) * math.sin(theta))
            pos.append(n)
            nrm.append(n)
            uv.append((j / slices, 1 - i / stacks))
    row = slices + 1
    for i in range(stacks):
        for j in range(slices):
            a, b = i * row + j, (i + 1) * row + j
            if i != 0:
                faces.append([a, b, a + 1])
            if i != stacks - 1:
                faces.append([a + 1, b, b + 1])
    write("sphere.mtl", "newmtl sphere\nKa 0.1 0.1 0.1\nKd 0.7 0.7 0.75\nKs 0.8 0.8 0.8\nNs 300\n")
    obj("sphere.obj", pos, faces, nrm, uv, mtl="sphere.mtl", comment="UV sphere, radius 1, %d x %d" % (stacks, slices))


# ---- planes for the texture and clipping scenes ----------------------------------------------

def make_quad():
    # uv from -1 to 2 so every wrap mode shows three tiles; facing +z.
    pos = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    uv = [(-1, -1), (2, -1), (2, 2), (-1, 2)]
    nrm = [(0, 0, 1)] * 4
    obj("quad_uv3.obj", pos, [[0, 1, 2, 3]], nrm, uv, comment="2x2 quad, uv -1..2 (three tiles each way)")


def make_floor():
    # A long floor in y = 0 from z = +2 to z = -40, uv tiled 8 x 64, for minification (mipmaps)
    # and for a camera whose near plane it crosses.
    pos = [(-4, 0, 2), (4, 0, 2), (4, 0, -40), (-4, 0, -40)]
    uv = [(0, 0), (8, 0), (8, 42), (0, 42)]
    nrm = [(0, 1, 0)] * 4
    obj("floor.obj", pos, [[0, 1, 2, 3]], nrm, uv, comment="floor plane 8 x 42, uv repeats once per unit")


def make_corridor():
    # Floor, two walls and a ceiling around the camera, subdivided along z so triangles of every
    # size cross the near plane at z = 0 where the camera stands.
    pos, nrm, uv, faces = [], [], [], []
    walls = [  # (corner function of (s, z), normal)
        (lambda s, z: (-1 + 2 * s, -1, z), (0, 1, 0)),
        (lambda s, z: (1 - 2 * s, 1, z), (0, -1, 0)),
        (lambda s, z: (-1, 1 - 2 * s, z), (1, 0, 0)),
        (lambda s, z: (1, -1 + 2 * s, z), (-1, 0, 0)),
    ]
    zs = [3.0, 0.5, -1.0, -4.0, -12.0]
    for corner, n in walls:
        for k in range(len(zs) - 1):
            base = len(pos)
            for s, z in ((0, zs[k]), (1, zs[k]), (1, zs[k + 1]), (0, zs[k + 1])):
                pos.append(corner(s, z))
                nrm.append(n)
                uv.append((2 * s, -z))
            faces.append([base, base + 1, base + 2, base + 3])
    obj("corridor.obj", pos, faces, nrm, uv, comment="square corridor along -z from z=3 to z=-12 (camera inside)")


# ---- fill-rule torture: a fan of many thin triangles sharing one vertex ------------------------

def make_fan(n=240, slivers=40):
    # The hub sits at the origin, which the scene's camera (eye on +z looking at the origin)
    # projects exactly onto the pixel corner at the centre of the image, where the most edges
    # meet; the rim (radius 0.8) has n vertices. Colours alternate so a missing or doubled pixel
    # changes the picture. Seen with debug_view overdraw, every covered pixel must be exactly 1.
    pos = [(0.0, 0.0, 0.0)]
    colors = [(1.0, 1.0, 1.0)]
    for i in range(n):
        a = 2 * math.pi * i / n
        pos.append((0.8 * math.cos(a), 0.8 * math.sin(a), 0.0))
        colors.append([(1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.2, 0.4, 1.0)][i % 3])
    faces = [[0, 1 + i, 1 + (i + 1) % n] for i in range(n)]
    # Below the circle, a second fan of slivers thinner than a pixel: all share the hub at the
    # lower left, their far ends step up by 0.003 along the right edge (CCW, no overlap).
    base = len(pos)
    pos.append((-0.95, -0.95, 0.0))
    colors.append((1.0, 1.0, 0.0))
    for i in range(slivers + 1):
        pos.append((0.95, -0.95 + 0.003 * i, 0.0))
        colors.append((1.0, 0.5, 0.0) if i % 2 else (0.0, 1.0, 1.0))
    faces += [[base, base + 1 + i, base + 2 + i] for i in range(slivers)]
    obj("fan.obj", pos, faces, colors=colors,
        comment="fill-rule torture: %d thin triangles sharing the hub, plus %d slivers" % (n, slivers))


# ---- textures ------------------------------------------------------------------------------

def make_textures():
    # 8 x 8 checker with a coloured corner so orientation and wrap are visible.
    def checker(x, y):
        if x == 0 and y == 0:
            return (255, 0, 0, 255)
        if x == 7 and y == 7:
            return (0, 0, 255, 255)
        return (230, 230, 230, 255) if (x + y) % 2 == 0 else (40, 40, 40, 255)
    png("checker.png", 8, 8, checker)

    # 64 x 64 "uv grid": red = u, green = v (bottom row v = 0), white grid lines every 8 texels.
    def grid(x, y):
        if x % 8 == 0 or y % 8 == 0:
            return (255, 255, 255, 255)
        return (x * 4, (63 - y) * 4, 128, 255)
    png("uvgrid.png", 64, 64, grid)

    # 64 x 64 diagonal stripes: the second texture of the dissolve scenes.
    def stripes(x, y):
        return (20, 90, 200, 255) if ((x + y) // 8) % 2 == 0 else (250, 210, 40, 255)
    png("stripes.png", 64, 64, stripes)


# ---- the classic "map_Kd FACE.pic": a Softimage PIC texture on a quad -------------------------

def make_pic_face():
    # The PIC encoder is the one the loader tests use (tests/data/textures/make_textures.py), so
    # there is one description of the format in the repository.
    sys.dont_write_bytecode = True  # no __pycache__ left in tests/data/textures
    sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "tests", "data", "textures"))
    import make_textures

    # 32 x 32, row 0 on top: a yellow face on light blue, its left eye open and its right eye
    # winking (seen from the front: a mirror swaps them), a smile below the centre (a flip puts it
    # above), and a black "F" in the upper left corner, outside the face.
    def face(x, y):
        def within(cx, cy, r):
            return (x - cx) ** 2 + (y - cy) ** 2 <= r * r
        f_glyph = (y == 1 and 1 <= x <= 4) or (x == 1 and 1 <= y <= 6) or (y == 3 and 1 <= x <= 3)
        if f_glyph:
            return (0, 0, 0, 255)
        if not within(15.5, 15.5, 14):
            return (110, 160, 220, 255)
        if within(10.5, 11.5, 2.6):
            return (40, 30, 30, 255)  # open eye
        if y == 12 and 18 <= x <= 23:
            return (40, 30, 30, 255)  # winking eye
        if y >= 19 and 7.5 ** 2 <= (x - 15.5) ** 2 + (y - 13.5) ** 2 <= 9.5 ** 2:
            return (200, 40, 40, 255)  # smile
        return (245, 200, 40, 255)

    with open(os.path.join(HERE, "face.pic"), "wb") as f:
        f.write(make_textures.pic(32, 32, face, make_textures.MIXED_RUN_LENGTH, comment=b"mmm golden face"))
    write("face.mtl", "newmtl face\nKa 0.2 0.2 0.2\nKd 0.8 0.8 0.8\nKs 0 0 0\nNs 10\nmap_Kd face.pic\n")
    pos = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    uv = [(0, 0), (1, 0), (1, 1), (0, 1)]
    nrm = [(0, 0, 1)] * 4
    obj("quad_face.obj", pos, [[0, 1, 2], [0, 2, 3]], nrm, uv, mtl="face.mtl",
        comment="2x2 quad facing +z as two triangles, uv 0..1 (v = 0 at the bottom), map_Kd face.pic")


# ---- lines and points (GL_LINES, GL_POINTS, width and size 1) ------------------------------------

def make_wire_cube():
    """A vertex-coloured cube, its twelve edges as `l` chains just outside it (their own vertices,
    white to yellow), and `p` points on a larger cube's corners and edge midpoints."""
    corners = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    pos, nrm, uv, faces = cube_vertices()
    lines = ["# a cube with its edges as l lines (depth-tested against it) and p points around it",
             "# (GL_LINES and GL_POINTS: width and size 1)"]
    for p in pos:
        lines.append("v %.6f %.6f %.6f %.6f %.6f %.6f" % (p + tuple(c + 0.5 for c in p)))
    for n in nrm:
        lines.append("vn %.6f %.6f %.6f" % n)
    for f in faces:
        lines.append("f " + " ".join("%d//%d" % (i + 1, i + 1) for i in f))
    base = len(pos)
    for p in corners:  # the edges' vertices, 1% outside the faces
        q = tuple(1.01 * c for c in p)
        lines.append("v %.6f %.6f %.6f %.6f %.6f %.6f" % (q + (1.0, 1.0, 0.5 + q[1])))
    # Corner i has x, y, z from its bits 4, 2, 1. The x = -0.5 face as one chain, the other
    # eight edges as single segments.
    chain = [0, 1, 3, 2, 0]
    lines.append("l " + " ".join("%d" % (base + i + 1) for i in chain))
    in_chain = {frozenset(e) for e in zip(chain, chain[1:])}
    for i in range(8):
        for bit in (4, 2, 1):
            if i & bit == 0 and frozenset((i, i | bit)) not in in_chain:
                lines.append("l %d %d" % (base + i + 1, base + (i | bit) + 1))
    dots = base + len(corners)
    points = []
    for x in (-1, 0, 1):
        for y in (-1, 0, 1):
            for z in (-1, 0, 1):
                if (x, y, z) != (0, 0, 0):
                    points.append((0.8 * x, 0.8 * y, 0.8 * z))
    for p in points:
        lines.append("v %.6f %.6f %.6f %.6f %.6f %.6f" % (p + (0.4 + 0.3 * p[0], 1.0, 0.4 + 0.3 * p[2])))
    lines.append("p " + " ".join("%d" % (dots + i + 1) for i in range(len(points))))
    write("wire_cube.obj", "\n".join(lines) + "\n")


def make_lines_gltf():
    """glTF modes 0, 2 and 3 beside a triangle: a LINE_LOOP (a hexagon), a LINE_STRIP (a spiral)
    and POINTS (a ring), each with its own material, in one mesh; indices for the loop only."""
    import base64
    import json

    def floats(values):
        return struct.pack("<%df" % len(values), *values)

    hexagon = [(0.9 * math.cos(math.pi / 3 * i), 0.9 * math.sin(math.pi / 3 * i), 0.0) for i in range(6)]
    spiral = [(0.05 * i * math.cos(0.5 * i), 0.05 * i * math.sin(0.5 * i), 0.02 * i) for i in range(16)]
    ring = [(1.2 * math.cos(math.pi / 8 * i), 1.2 * math.sin(math.pi / 8 * i), -0.2) for i in range(16)]
    triangle = [(-0.4, -0.3, -0.1), (0.4, -0.3, -0.1), (0.0, 0.45, -0.1)]
    loop_order = [0, 1, 2, 3, 4, 5]
    parts, views, accessors = [], [], []

    def add(data, count, kind, target=None, bounds=None, component=5126):
        offset = sum(len(p) for p in parts)
        parts.append(data)
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(data)}
        if target:
            view["target"] = target
        views.append(view)
        accessor = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        accessors.append(accessor)
        return len(accessors) - 1

    def positions(points):
        flat = [c for p in points for c in p]
        lo = [round(min(p[k] for p in points), 6) for k in range(3)]
        hi = [round(max(p[k] for p in points), 6) for k in range(3)]
        # Bounds rounded outward a little so the float32 values lie inside them.
        lo = [v - 1e-6 for v in lo]
        hi = [v + 1e-6 for v in hi]
        return add(floats(flat), len(points), "VEC3", 34962, (lo, hi))

    hexagon_at = positions(hexagon)
    loop_indices = add(struct.pack("<6H", *loop_order), 6, "SCALAR", 34963, None, 5123)  # 12 bytes: aligned
    spiral_at = positions(spiral)
    ring_at = positions(ring)
    triangle_at = positions(triangle)
    buffer = b"".join(parts)
    gltf = {
        "asset": {"version": "2.0", "generator": "mmm golden/assets/generated/make_assets.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "lines_and_points"}],
        "materials": [
            {"name": "loop", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.8, 0.2, 1.0]}},
            {"name": "strip", "pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.9, 1.0, 1.0]}},
            {"name": "ring", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.4, 0.7, 1.0]}},
            {"name": "triangle", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.6, 1.0]}},
        ],
        "meshes": [{"name": "lines_and_points", "primitives": [
            {"attributes": {"POSITION": triangle_at}, "material": 3, "mode": 4},
            {"attributes": {"POSITION": hexagon_at}, "indices": loop_indices, "material": 0, "mode": 2},
            {"attributes": {"POSITION": spiral_at}, "material": 1, "mode": 3},
            {"attributes": {"POSITION": ring_at}, "material": 2, "mode": 0},
        ]}],
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(buffer).decode("ascii")}],
        "bufferViews": views,
        "accessors": accessors,
    }
    write("lines_points.gltf", json.dumps(gltf, indent=1) + "\n")


if __name__ == "__main__":
    make_cubes()
    make_sphere()
    make_quad()
    make_floor()
    make_corridor()
    make_fan()
    make_textures()
    make_pic_face()
    make_wire_cube()
    make_lines_gltf()
