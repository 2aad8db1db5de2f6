#!/usr/bin/env python3
"""Writes the starting inputs of tests/fuzz/corpus/mdl (run from the repository root): small valid
Quake I MDL files laid out as loaders/src/mdl/mdl_reader.cpp describes: the flag of
tests/loaders/mdl_builder.hpp (a quad with a seam vertex shared by a front and a back triangle),
with single frames, with a frame group, and with a skin group."""
import os, struct

MDL = "tests/fuzz/corpus/mdl"


def pose(name, verts):
    """verts: (x, y, z, normal) bytes; the box is the vertices' bytes' minimum and maximum."""
    lo = bytes(min(v[k] for v in verts) for k in range(3)) + b"\0"
    hi = bytes(max(v[k] for v in verts) for k in range(3)) + b"\0"
    return lo + hi + name.encode().ljust(16, b"\0") + b"".join(bytes(v) for v in verts)


def mdl(skins, st, tris, frames, skin=(8, 4), scale=(1.0, 1.0, 1.0)):
    """skins: (intervals or None, [pictures]); st: (onseam, s, t); tris: (facesfront, a, b, c);
    frames: (intervals or None, [(name, verts)])."""
    out = b"IDPO" + struct.pack("<i3f3ff3f", 6, *scale, 0.0, 0.0, 0.0, 2.5, 0.0, 0.0, 0.75)
    out += struct.pack("<6i2if", len(skins), skin[0], skin[1], len(st), len(tris), len(frames), 0, 8, 1.5)
    for intervals, pictures in skins:
        if intervals is None:
            out += struct.pack("<i", 0) + pictures[0]
        else:
            out += struct.pack("<ii", 1, len(pictures)) + struct.pack(f"<{len(intervals)}f", *intervals) + b"".join(pictures)
    out += b"".join(struct.pack("<3i", *t) for t in st)
    out += b"".join(struct.pack("<4i", *t) for t in tris)
    for intervals, poses in frames:
        if intervals is None:
            out += struct.pack("<i", 0) + pose(*poses[0])
        else:
            out += struct.pack("<ii", 1, len(poses)) + b"\0\0\0\0\xff\xff\xff\0"
            out += struct.pack(f"<{len(intervals)}f", *intervals) + b"".join(pose(*p) for p in poses)
    return out


CORNERS = [(0, 0, 0), (2, 0, 0), (2, 0, 2), (0, 0, 2)]
ST = [(0, 0, 3), (0, 3, 3), (32, 3, 0), (0, 0, 0)]
TRIS = [(1, 0, 3, 2), (0, 0, 2, 1)]
SKIN = bytes(range(32))


def flag_pose(name, rise):
    return (name, [(x, y, z + (rise if c >= 2 else 0), 104) for c, (x, y, z) in enumerate(CORNERS)])


def main():
    os.makedirs(MDL, exist_ok=True)
    seeds = {
        "flag.mdl": mdl([(None, [SKIN])], ST, TRIS, [(None, [flag_pose("wave1", 0)])]),
        "flag_frames.mdl": mdl([(None, [SKIN])], ST, TRIS,
                               [(None, [flag_pose(f"wave{i + 1}", 4 * i)]) for i in range(3)], scale=(0.25, 0.25, 0.25)),
        "flag_groups.mdl": mdl([(None, [SKIN]), ([0.5, 1.0], [SKIN, bytes([255] * 32)])], ST, TRIS,
                               [(None, [flag_pose("wave1", 0)]),
                                ([0.1, 0.2], [flag_pose("mid1", 2), flag_pose("mid2", 6)])]),
    }
    for name, data in seeds.items():
        with open(os.path.join(MDL, "seed-" + name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
