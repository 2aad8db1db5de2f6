#!/usr/bin/env python3
"""Writes the inputs of tools/bench/edges.sh into a folder:

  pair_<N>k_{a,b}.obj   a UV sphere and a twisted, bumpy sphere with the same layout (v/vt/vn,
                        about N thousand triangles), A textured with the demo's checker, B with its bricks
  scene_<N>k.json       the pair morphed at t = 0.4, 1024x1024, two bilinear textures dissolving,
                        two directional lights, 2 threads, written as PNG
  grid_1m.obj           a 708 x 708 vertex grid (999,698 triangles, v/vt/vn, numbers as %.6f), the
                        loader benchmark's generated file
  small.obj             one textured quad (2 triangles)

The textures are the demo's (mmm demo --assets), so this script needs the mmm binary:
  make_edge_scenes.py MMM_BINARY OUT_DIR
"""
import json
import math
import os
import subprocess
import sys

SIZES_K = (10, 100, 1000)


def grid_cells(rows, cols):
    """The 1-based OBJ indices (a, b, c, d) of each cell of a (rows+1) x (cols+1) vertex grid
    stored row by row: a and b on one row, c and d below them."""
    for i in range(rows):
        for j in range(cols):
            a = i * (cols + 1) + j + 1
            yield a, a + 1, a + cols + 1, a + cols + 2


def sphere_obj(path, mtl, material, stacks, slices, twisted):
    """A (stacks+1) x (slices+1) vertex UV sphere; `twisted` turns each ring by its height and
    adds bumps, keeping the vertex arrangement (the morph needs the same layout)."""
    lines = [f"mtllib {mtl}\n", f"usemtl {material}\n"]
    for i in range(stacks + 1):
        theta = math.pi * i / stacks
        for j in range(slices + 1):
            phi = 2 * math.pi * j / slices
            x, y, z = math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi)
            nx, ny, nz = x, y, z
            if twisted:
                turn = 0.8 * y
                c, s = math.cos(turn), math.sin(turn)
                bump = 1.0 + 0.08 * math.sin(7 * phi) * math.sin(5 * theta)
                x, z = (c * x - s * z) * bump, (s * x + c * z) * bump
                y *= 1.0 + 0.25 * y
                nx, nz = c * nx - s * nz, s * nx + c * nz
            lines.append(f"v {x:.6f} {y:.6f} {z:.6f}\nvt {j / slices:.6f} {1 - i / stacks:.6f}\n"
                         f"vn {nx:.6f} {ny:.6f} {nz:.6f}\n")
    for a, b, c, d in grid_cells(stacks, slices):
        lines.append(f"f {a}/{a}/{a} {c}/{c}/{c} {b}/{b}/{b}\nf {b}/{b}/{b} {c}/{c}/{c} {d}/{d}/{d}\n")
    with open(path, "w") as f:
        f.writelines(lines)


def grid_obj(path, n=707):
    out = []
    for y in range(n + 1):
        for x in range(n + 1):
            u, v = x / n, y / n
            height = 0.05 * ((x * 7919 + y * 104729) % 1000) / 1000.0
            out.append(f"v {u * 2 - 1:.6f} {height:.6f} {v * 2 - 1:.6f}\nvt {u:.6f} {v:.6f}\n"
                       f"vn {height - 0.025:.6f} {0.998:.6f} {0.031:.6f}\n")
    for a, b, c, d in grid_cells(n, n):
        out.append(f"f {a}/{a}/{a} {b}/{b}/{b} {d}/{d}/{d}\nf {a}/{a}/{a} {d}/{d}/{d} {c}/{c}/{c}\n")
    with open(path, "w") as f:
        f.writelines(out)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    mmm, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    assets = os.path.join(out, "demo-assets")
    if not os.path.exists(os.path.join(assets, "bricks.png")):
        subprocess.run([mmm, "demo", "--assets", assets, "-q", "-o", os.path.join(out, "demo.png")], check=True)
    # One MTL per side: texture unit 1 takes the map_Kd of B's material with A's material index.
    for material in ("checker", "bricks"):
        with open(os.path.join(out, f"{material}.mtl"), "w") as f:
            f.write(f"newmtl {material}\nKd 1 1 1\nmap_Kd demo-assets/{material}.png\n")
    for k in SIZES_K:
        slices = round(math.sqrt(k * 1000))  # 2 * stacks * slices triangles, stacks = slices / 2
        stacks = slices // 2
        base = f"pair_{k}k"
        for side, material, twisted in (("a", "checker", False), ("b", "bricks", True)):
            path = os.path.join(out, f"{base}_{side}.obj")
            if not os.path.exists(path):
                sphere_obj(path, f"{material}.mtl", material, stacks, slices, twisted)
        scene = {
            "description": f"edges benchmark: {2 * stacks * slices} triangle sphere pair at t = 0.4",
            "mesh_a": f"{base}_a.obj", "mesh_b": f"{base}_b.obj", "t": 0.4,
            "camera": {"eye": [1.8, 1.2, 2.6], "target": [0, 0, 0], "fovy": 45},
            "lights": [{"direction": [0.4, 1.0, 0.7]}, {"direction": [-0.6, 0.2, 0.5]}],
            "texture0": {"filter": "bilinear"}, "texture1": {"filter": "bilinear"},
            "size": [1024, 1024], "threads": 2, "output": f"out_{k}k.png",
        }
        with open(os.path.join(out, f"scene_{k}k.json"), "w") as f:
            json.dump(scene, f, indent=1)
    if not os.path.exists(os.path.join(out, "grid_1m.obj")):
        grid_obj(os.path.join(out, "grid_1m.obj"))
    with open(os.path.join(out, "small.obj"), "w") as f:
        f.write("mtllib checker.mtl\nusemtl checker\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n")


if __name__ == "__main__":
    main()
