"""Skinned glTF poses against an independent evaluation written here from the glTF 2.0
specification ("Skins", "Transformations", "Animations"): numpy reads Khronos RiggedSimple's
accessors, poses its joints at a key time of its animation (where LINEAR sampling returns the key
itself), and skins the vertices by sum_k w_k * world[joint_k] * inverseBind_k. `mmm trace --vertex`
gives the position mmm draws the vertex at."""
import json
import pathlib
import struct
import subprocess

import numpy as np
import pytest

MODEL = pathlib.Path("golden/assets/khronos-skins/RiggedSimple/RiggedSimple.gltf")
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
DTYPES = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}


def accessor(gltf, data, index):
    """Accessor `index` as a (count, components) float64 array (no sparse, no normalization)."""
    a = gltf["accessors"][index]
    view = gltf["bufferViews"][a["bufferView"]]
    dtype = np.dtype(DTYPES[a["componentType"]]).newbyteorder("<")
    n = COMPONENTS[a["type"]]
    stride = view.get("byteStride", dtype.itemsize * n)
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    rows = [np.frombuffer(data, dtype, n, start + i * stride) for i in range(a["count"])]
    return np.array(rows, dtype=np.float64)


def trs_matrix(node, translation=None, rotation=None, scale=None):
    """A node's local matrix: its matrix, or T * R * S with the animated values put in."""
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T  # column-major in the file
    t = np.array(translation if translation is not None else node.get("translation", [0, 0, 0]), dtype=np.float64)
    x, y, z, w = rotation if rotation is not None else node.get("rotation", [0, 0, 0, 1])
    s = np.array(scale if scale is not None else node.get("scale", [1, 1, 1]), dtype=np.float64)
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * s  # R * S: the columns of R scaled
    m[:3, 3] = t
    return m


def skinned_positions(root, key):
    gltf = json.loads((root / MODEL).read_text())
    data = (root / MODEL.parent / gltf["buffers"][0]["uri"]).read_bytes()
    animated = {}
    for channel in gltf["animations"][0]["channels"]:
        sampler = gltf["animations"][0]["samplers"][channel["sampler"]]
        value = accessor(gltf, data, sampler["output"])[key]
        animated.setdefault(channel["target"]["node"], {})[channel["target"]["path"]] = value
    nodes = gltf["nodes"]
    parent = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}

    def world(i):
        local = trs_matrix(nodes[i], **animated.get(i, {}))
        return world(parent[i]) @ local if i in parent else local

    skin = gltf["skins"][0]
    inverse_bind = accessor(gltf, data, skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    joint_matrices = [world(j) @ inverse_bind[k] for k, j in enumerate(skin["joints"])]
    attributes = gltf["meshes"][0]["primitives"][0]["attributes"]
    positions = accessor(gltf, data, attributes["POSITION"])
    joints = accessor(gltf, data, attributes["JOINTS_0"]).astype(int)
    weights = accessor(gltf, data, attributes["WEIGHTS_0"])
    out = []
    for p, j, w in zip(positions, joints, weights):
        m = sum(w[k] * joint_matrices[j[k]] for k in range(4))
        out.append((m @ np.append(p, 1.0))[:3])
    times = accessor(gltf, data, gltf["animations"][0]["samplers"][0]["input"])[:, 0]
    return np.array(out), float(np.float32(times[key]))


@pytest.mark.parametrize("key", [0, 24, 49])
def test_skinned_vertices_match_an_independent_evaluation(repo, mmm_exe, key):
    expected, seconds = skinned_positions(repo, key)
    if key == 24:  # the bend's middle: the upper vertices have moved far from the rest pose
        assert np.abs(expected - skinned_positions(repo, 0)[0]).max() > 2.0
    # repr of the float32 key time as a double reads back as that float: mmm samples at the key.
    time = repr(float(np.float32(seconds)))
    for vertex in range(0, len(expected), 9):
        run = subprocess.run([mmm_exe, "trace", str(repo / MODEL), "--animation", "#0", "--time", time,
                              "--vertex", str(vertex), "--json"], capture_output=True, text=True)
        assert run.returncode == 0, run.stderr
        drawn = np.array(json.loads(run.stdout)["position"])
        # float32 arithmetic in mmm's matrices against float64 here, on a model 8 units tall
        assert np.allclose(drawn, expected[vertex], rtol=0, atol=2e-5), (vertex, drawn, expected[vertex])
