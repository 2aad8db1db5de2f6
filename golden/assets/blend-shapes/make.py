#!/usr/bin/env python3
"""Writes the blend-shape test models: an FBX file whose cube carries two blend-shape channels,
and its OBJ twins (the base and each shape fully applied, after the node transforms), so that the
FBX drawn through its own shapes and the OBJ files drawn through a scene's blend_shapes targets
give the same image. (The Collada morph controllers' twins are in ../collada-morph.)

  cube_shapes.fbx   ASCII FBX 7.4: one cube geometry drawn by two models ("left" and the
                    smaller "right"), with the channels "lift" (the top corners up by 1) and
                    "shear" (the top corners along +x by 0.625), and a floor geometry without
                    shapes; node transforms and deltas whose results are exact in float
  base.obj, lift.obj, shear.obj
                    the same triangles, corner for corner and in the same order (each quad as
                    assimp triangulates it): the base, and
                    each channel at weight 1 (the floor unmoved)

Run it in this folder: python3 make.py
"""

CORNERS = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
# Quads counter-clockwise seen from outside, each with its face normal.
QUADS = [((4, 5, 6, 7), (0, 0, 1)), ((1, 0, 3, 2), (0, 0, -1)), ((5, 1, 2, 6), (1, 0, 0)),
         ((0, 4, 7, 3), (-1, 0, 0)), ((7, 6, 2, 3), (0, 1, 0)), ((0, 1, 5, 4), (0, -1, 0))]
FLOOR = [(-3, -1, -2), (3.5, -1, -2), (3.5, -1, 2), (-3, -1, 2)]
FLOOR_QUADS = [((3, 2, 1, 0), (0, 1, 0))]
TOP = [2, 3, 6, 7]
SHAPES = [("lift", (0, 1, 0), 25), ("shear", (0.625, 0, 0), 0)]  # name, delta of the top corners, DeformPercent
# Models in the order the FBX connects them: name, geometry, translation, uniform scale.
MODELS = [("left", "cube", (-1.5, 0, 0), 1), ("right", "cube", (2, -0.5, 0), 0.5), ("floor", "floor", (0, 0, 0), 1)]


def num(v):
    return "%g" % v


def arr(name, values):
    return "%s: *%d {\n\t\t\ta: %s\n\t\t}" % (name, len(values), ",".join(num(v) for v in values))


def geometry_fbx(gid, name, corners, quads):
    vertices = [c for p in corners for c in p]
    index = []
    for q, _ in quads:
        index += list(q[:-1]) + [-q[-1] - 1]  # FBX ends a polygon with the bitwise complement
    normals = [c for _, n in quads for _ in range(4) for c in n]
    return "\n".join([
        '\tGeometry: %d, "Geometry::%s", "Mesh" {' % (gid, name),
        "\t\t" + arr("Vertices", vertices), "\t\t" + arr("PolygonVertexIndex", index), "\t\tGeometryVersion: 124",
        "\t\tLayerElementNormal: 0 {", "\t\t\tVersion: 101", '\t\t\tName: ""',
        '\t\t\tMappingInformationType: "ByPolygonVertex"', '\t\t\tReferenceInformationType: "Direct"',
        "\t\t\t" + arr("Normals", normals), "\t\t}",
        "\t\tLayer: 0 {", "\t\t\tVersion: 100", "\t\t\tLayerElement:  {", '\t\t\t\tType: "LayerElementNormal"',
        "\t\t\t\tTypedIndex: 0", "\t\t\t}", "\t\t}", "\t}"])


def write_fbx(path):
    out = ["; FBX 7.4.0 project file", "; written by make.py (mmm test data)",
           "FBXHeaderExtension:  {", "\tFBXHeaderVersion: 1003", "\tFBXVersion: 7400", '\tCreator: "mmm make.py"', "}",
           "GlobalSettings:  {", "\tVersion: 1000", "\tProperties70:  {",
           '\t\tP: "UpAxis", "int", "Integer", "",1', '\t\tP: "UpAxisSign", "int", "Integer", "",1',
           '\t\tP: "FrontAxis", "int", "Integer", "",2', '\t\tP: "FrontAxisSign", "int", "Integer", "",1',
           '\t\tP: "CoordAxis", "int", "Integer", "",0', '\t\tP: "CoordAxisSign", "int", "Integer", "",1',
           '\t\tP: "UnitScaleFactor", "double", "Number", "",1', "\t}", "}",
           "Objects:  {",
           geometry_fbx(2001, "cube", CORNERS, QUADS), geometry_fbx(2002, "floor", FLOOR, FLOOR_QUADS)]
    geometry_ids = {"cube": 2001, "floor": 2002}
    connections = []
    for i, (name, geometry, t, s) in enumerate(MODELS):
        out += ['\tModel: %d, "Model::%s", "Mesh" {' % (1001 + i, name), "\t\tVersion: 232", "\t\tProperties70:  {",
                '\t\t\tP: "Lcl Translation", "Lcl Translation", "", "A",%s' % ",".join(num(c) for c in t),
                '\t\t\tP: "Lcl Scaling", "Lcl Scaling", "", "A",%s,%s,%s' % (num(s), num(s), num(s)), "\t\t}", "\t}"]
        connections += ['\tC: "OO",%d,0' % (1001 + i), '\tC: "OO",%d,%d' % (geometry_ids[geometry], 1001 + i)]
    out += ['\tDeformer: 4001, "Deformer::cube", "BlendShape" {', "\t\tVersion: 100", "\t}"]
    connections.append('\tC: "OO",4001,2001')
    for i, (name, delta, percent) in enumerate(SHAPES):
        out += ['\tGeometry: %d, "Geometry::%s", "Shape" {' % (3001 + i, name), "\t\tVersion: 100",
                "\t\t" + arr("Indexes", TOP), "\t\t" + arr("Vertices", list(delta) * len(TOP)),
                "\t\t" + arr("Normals", [0] * 3 * len(TOP)), "\t}",
                '\tDeformer: %d, "SubDeformer::%s", "BlendShapeChannel" {' % (5001 + i, name), "\t\tVersion: 100",
                "\t\tDeformPercent: %d" % percent, "\t\t" + arr("FullWeights", [100]), "\t}"]
        connections += ['\tC: "OO",%d,4001' % (5001 + i), '\tC: "OO",%d,%d' % (3001 + i, 5001 + i)]
    out += ["}", "Connections:  {"] + connections + ["}"]
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(out) + "\n")


def shaped(corners, delta):
    return [tuple(p[k] + (delta[k] if i in TOP else 0) for k in range(3)) for i, p in enumerate(corners)]


def write_obj(path, delta):
    """Every model's quads in the FBX's order, its corners placed by the model's transform."""
    lines = ["# written by make.py: the twin of cube_shapes.fbx" + ("" if delta is None else " with a shape at weight 1")]
    faces, normals = [], []
    count = 0
    for name, geometry, t, s in MODELS:
        corners, quads = (CORNERS, QUADS) if geometry == "cube" else (FLOOR, FLOOR_QUADS)
        if geometry == "cube" and delta is not None:
            corners = shaped(corners, delta)
        for p in corners:
            lines.append("v " + " ".join(num(p[k] * s + t[k]) for k in range(3)))
        for q, n in quads:
            normals.append(n)
            # As triangles, the fan assimp's triangulation makes of a quad: (0, 1, 2), (0, 2, 3).
            for tri in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
                faces.append("f " + " ".join("%d//%d" % (count + v + 1, len(normals)) for v in tri))
        count += len(corners)
    lines += ["vn " + " ".join(num(c) for c in n) for n in normals] + faces
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write_fbx("cube_shapes.fbx")
    write_obj("base.obj", None)
    for name, delta, _ in SHAPES:
        write_obj(name + ".obj", delta)
