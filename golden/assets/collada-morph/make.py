#!/usr/bin/env python3
"""Writes a Collada scene with two morph controllers and its OBJ twins (the base and each target
fully applied, after the node transforms), so that the Collada file drawn through its own morph
targets and the OBJ files drawn through a scene's blend_shapes targets give the same image.

  cube_morph.dae    COLLADA 1.4.1, written as the schema asks (source="#cube"):
                    - "cube": the cube of ../blend-shapes (corners +-1), its four sides a
                      <polylist> of quads with material "sides", its top and bottom a
                      <triangles> with material "caps" (two primitive elements, so assimp makes
                      two meshes of it), normals per corner;
                    - "floor": one quad as a <tristrips> strip, normals in its <vertices>;
                    - "cube-morph" (NORMALIZED): targets "lift" (the top corners up by 1) and
                      "shear" (along +x by 0.625), weights 0.25 and 0; instanced by the nodes
                      "left" and the smaller "right";
                    - "floor-dip" (RELATIVE): target "dip", offsets that lower the floor's
                      +x edge by 0.5, weight 1; instanced by the node "floor".
  base.obj, lift.obj, shear.obj, dip.obj, twins.mtl
                    the same triangles, corner for corner and in the same order (each quad as
                    assimp triangulates it, each strip as assimp unrolls it), with the same
                    materials: the base, and each target at weight 1.
Every value is exact in float, so the twins are bit for bit what mmm makes of the Collada file.

Run it in this folder: python3 make.py
"""

CORNERS = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
TOP = [2, 3, 6, 7]
# The four sides as quads, counter-clockwise seen from outside, with their normals.
SIDES = [((4, 5, 6, 7), (0, 0, 1)), ((1, 0, 3, 2), (0, 0, -1)), ((5, 1, 2, 6), (1, 0, 0)), ((0, 4, 7, 3), (-1, 0, 0))]
# Top and bottom as triangles.
CAPS = [((7, 6, 2), (0, 1, 0)), ((7, 2, 3), (0, 1, 0)), ((0, 1, 5), (0, -1, 0)), ((0, 5, 4), (0, -1, 0))]
FLOOR = [(-3, -1, -2), (3.5, -1, -2), (3.5, -1, 2), (-3, -1, 2)]
STRIP = [3, 2, 0, 1]  # triangles (3, 2, 0) and, the odd one swapped, (0, 2, 1): both facing +y
DIP = {1: (0, -0.5, 0), 2: (0, -0.5, 0)}  # the RELATIVE target's offsets (others 0)
CUBE_TARGETS = [("lift", (0, 1, 0)), ("shear", (0.625, 0, 0))]
WEIGHTS = {"lift": 0.25, "shear": 0, "dip": 1}
# Materials: name, ambient, diffuse, specular, shininess.
MATERIALS = [("sides", (0.125, 0.0625, 0.0625), (0.75, 0.375, 0.25), (0.5, 0.5, 0.5), 32),
             ("caps", (0.0625, 0.0625, 0.125), (0.25, 0.5, 0.75), (0.25, 0.25, 0.25), 16),
             ("ground", (0.125, 0.125, 0.125), (0.5, 0.625, 0.5), (0, 0, 0), 1)]
# Nodes in file order: name, controller, translation, uniform scale.
NODES = [("left", "cube-morph", (-1.5, 0, 0), 1), ("right", "cube-morph", (2, -0.5, 0), 0.5), ("floor", "floor-dip", (0, 0, 0), 1)]


def num(v):
    return "%g" % v


def floats(values):
    return " ".join(num(v) for v in values)


def moved(corners, delta, which):
    return [tuple(p[k] + (delta[k] if i in which else 0) for k in range(3)) for i, p in enumerate(corners)]


def source(sid, values, params):
    stride = len(params)
    return (f'<source id="{sid}"><float_array id="{sid}-array" count="{len(values)}">{floats(values)}</float_array>'
            f'<technique_common><accessor source="#{sid}-array" count="{len(values) // stride}" stride="{stride}">'
            + "".join(f'<param name="{p}" type="float"/>' for p in params) + "</accessor></technique_common></source>")


def cube_geometry(gid, corners):
    normals = [c for _, n in SIDES + CAPS for c in n]
    sides = " ".join("%d %d" % (v, f) for f, (q, _) in enumerate(SIDES) for v in q)
    caps = " ".join("%d %d" % (v, len(SIDES) + f) for f, (t, _) in enumerate(CAPS) for v in t)
    return f'''    <geometry id="{gid}" name="{gid}">
      <mesh>
        {source(gid + "-positions", [c for p in corners for c in p], "XYZ")}
        {source(gid + "-normals", normals, "XYZ")}
        <vertices id="{gid}-vertices"><input semantic="POSITION" source="#{gid}-positions"/></vertices>
        <polylist count="{len(SIDES)}" material="sides">
          <input semantic="VERTEX" source="#{gid}-vertices" offset="0"/>
          <input semantic="NORMAL" source="#{gid}-normals" offset="1"/>
          <vcount>{" ".join("4" for _ in SIDES)}</vcount>
          <p>{sides}</p>
        </polylist>
        <triangles count="{len(CAPS)}" material="caps">
          <input semantic="VERTEX" source="#{gid}-vertices" offset="0"/>
          <input semantic="NORMAL" source="#{gid}-normals" offset="1"/>
          <p>{caps}</p>
        </triangles>
      </mesh>
    </geometry>
'''


def floor_geometry(gid, corners, normals):
    return f'''    <geometry id="{gid}" name="{gid}">
      <mesh>
        {source(gid + "-positions", [c for p in corners for c in p], "XYZ")}
        {source(gid + "-normals", [c for n in normals for c in n], "XYZ")}
        <vertices id="{gid}-vertices"><input semantic="POSITION" source="#{gid}-positions"/><input semantic="NORMAL" source="#{gid}-normals"/></vertices>
        <tristrips count="1" material="ground">
          <input semantic="VERTEX" source="#{gid}-vertices" offset="0"/>
          <p>{" ".join(str(i) for i in STRIP)}</p>
        </tristrips>
      </mesh>
    </geometry>
'''


def controller(cid, base, method, targets):
    weights = floats(WEIGHTS[t] for t in targets)
    return f'''    <controller id="{cid}" name="{cid}">
      <morph source="#{base}" method="{method}">
        <source id="{cid}-targets">
          <IDREF_array id="{cid}-targets-array" count="{len(targets)}">{" ".join(targets)}</IDREF_array>
          <technique_common><accessor source="#{cid}-targets-array" count="{len(targets)}" stride="1"><param name="IDREF" type="IDREF"/></accessor></technique_common>
        </source>
        <source id="{cid}-weights">
          <float_array id="{cid}-weights-array" count="{len(targets)}">{weights}</float_array>
          <technique_common><accessor source="#{cid}-weights-array" count="{len(targets)}" stride="1"><param name="MORPH_WEIGHT" type="float"/></accessor></technique_common>
        </source>
        <targets>
          <input semantic="MORPH_TARGET" source="#{cid}-targets"/>
          <input semantic="MORPH_WEIGHT" source="#{cid}-weights"/>
        </targets>
      </morph>
    </controller>
'''


def effect(name, ambient, diffuse, specular, shininess):
    def color(tag, c):
        return f"<{tag}><color>{floats(c)} 1</color></{tag}>"
    return (f'    <effect id="{name}-fx"><profile_COMMON><technique sid="common"><phong>{color("emission", (0, 0, 0))}'
            f'{color("ambient", ambient)}{color("diffuse", diffuse)}{color("specular", specular)}'
            f"<shininess><float>{num(shininess)}</float></shininess></phong></technique></profile_COMMON></effect>\n")


def node(name, ctrl, t, s):
    bound = ["sides", "caps"] if ctrl == "cube-morph" else ["ground"]
    binding = "".join(f'<instance_material symbol="{m}" target="#{m}"/>' for m in bound)
    scale = f"<scale>{num(s)} {num(s)} {num(s)}</scale>" if s != 1 else ""
    return (f'      <node id="{name}" name="{name}"><translate>{floats(t)}</translate>{scale}'
            f'<instance_controller url="#{ctrl}"><bind_material><technique_common>{binding}</technique_common></bind_material>'
            "</instance_controller></node>\n")


def write_dae(path):
    dip_offsets = [DIP.get(i, (0, 0, 0)) for i in range(len(FLOOR))]
    geometries = cube_geometry("cube", CORNERS)
    for name, delta in CUBE_TARGETS:
        geometries += cube_geometry(name, moved(CORNERS, delta, TOP))
    geometries += floor_geometry("floor", FLOOR, [(0, 1, 0)] * len(FLOOR))
    geometries += floor_geometry("dip", dip_offsets, [(0, 0, 0)] * len(FLOOR))  # RELATIVE: offsets, normals unchanged
    text = f'''<?xml version="1.0" encoding="utf-8"?>
<!-- written by make.py (mmm test data): morph controllers over a cube and a floor -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_effects>
{"".join(effect(*m) for m in MATERIALS)}  </library_effects>
  <library_materials>
{"".join(f'    <material id="{m[0]}" name="{m[0]}"><instance_effect url="#{m[0]}-fx"/></material>' + chr(10) for m in MATERIALS)}  </library_materials>
  <library_geometries>
{geometries}  </library_geometries>
  <library_controllers>
{controller("cube-morph", "cube", "NORMALIZED", [n for n, _ in CUBE_TARGETS])}{controller("floor-dip", "floor", "RELATIVE", ["dip"])}  </library_controllers>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
{"".join(node(*n) for n in NODES)}    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
'''
    with open(path, "w", newline="\n") as f:
        f.write(text)


def write_mtl(path):
    lines = ["# written by make.py: the materials of cube_morph.dae"]
    for name, ka, kd, ks, ns in MATERIALS:
        lines += ["newmtl " + name, "Ka " + floats(ka), "Kd " + floats(kd), "Ks " + floats(ks), "Ke 0 0 0", "Ns " + num(ns), "d 1"]
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def write_obj(path, shape):
    """Every node's meshes in the order assimp draws them, its corners placed by the node's transform."""
    lines = ["# written by make.py: the twin of cube_morph.dae" + ("" if shape is None else " with '%s' at weight 1" % shape),
             "mtllib twins.mtl"]
    positions, normals, faces = [], [], []

    def add(p, t, s):
        positions.append(tuple(p[k] * s + t[k] for k in range(3)))
        return len(positions)

    def normal(n):
        normals.append(n)
        return len(normals)

    for name, ctrl, t, s in NODES:
        if ctrl == "cube-morph":
            delta = dict(CUBE_TARGETS).get(shape)
            corners = moved(CORNERS, delta, TOP) if delta else CORNERS
            faces.append("usemtl sides")
            for q, n in SIDES:
                vn = normal(n)
                for tri in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):  # assimp's fan of a convex quad
                    faces.append("f " + " ".join("%d//%d" % (add(corners[v], t, s), vn) for v in tri))
            faces.append("usemtl caps")
            for tri, n in CAPS:
                vn = normal(n)
                faces.append("f " + " ".join("%d//%d" % (add(corners[v], t, s), vn) for v in tri))
        else:
            corners = [tuple(p[k] + (DIP.get(i, (0, 0, 0))[k] if shape == "dip" else 0) for k in range(3)) for i, p in enumerate(FLOOR)]
            faces.append("usemtl ground")
            vn = normal((0, 1, 0))
            for tri in ((STRIP[0], STRIP[1], STRIP[2]), (STRIP[2], STRIP[1], STRIP[3])):  # assimp's strip: odd ones swapped
                faces.append("f " + " ".join("%d//%d" % (add(corners[v], t, s), vn) for v in tri))
    lines += ["v " + floats(p) for p in positions] + ["vn " + floats(n) for n in normals] + faces
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write_dae("cube_morph.dae")
    write_mtl("twins.mtl")
    write_obj("base.obj", None)
    for shape in ("lift", "shear", "dip"):
        write_obj(shape + ".obj", shape)
