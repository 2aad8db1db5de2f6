#!/usr/bin/env python3
"""Writes the starting inputs of tests/fuzz/corpus/gltf (run from the repository root): the
Khronos samples of tests/data/gltf made self-contained (buffers as data URIs) as .gltf text and
as .glb, since the fuzz target gives the reader no folder to read external files from. Images are
left out (their URIs name files the fuzz target cannot read either). Also the hostile-* inputs
of corpus/gltf and corpus/scene (not all accepted, so not seed-*): JSON nested at the depth limit
(64), just past it and thousands deep, in `extras`, in a GLB's JSON chunk and in a scene file,
many values in little text, and names with control bytes."""
import base64, json, os, struct

DATA, OUT = "tests/data/gltf", "tests/fuzz/corpus/gltf"


def embedded(model, folder=None):
    folder = folder or os.path.join(DATA, model, "glTF")
    doc = json.load(open(os.path.join(folder, model + ".gltf"), encoding="utf-8"))
    blobs = [open(os.path.join(folder, b["uri"]), "rb").read() for b in doc["buffers"]]
    for key in ("images", "textures"):
        doc.pop(key, None)
    for m in doc.get("materials", []):
        for k in list(m.get("pbrMetallicRoughness", {})):
            if k.endswith("Texture"):
                del m["pbrMetallicRoughness"][k]
        for k in ("normalTexture", "occlusionTexture", "emissiveTexture"):
            m.pop(k, None)
    return doc, blobs


def glb(doc, blob):
    doc = json.loads(json.dumps(doc))
    doc["buffers"] = [{"byteLength": len(blob)}]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + blob
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


SKINS = "golden/assets/khronos-skins"


def main():
    os.makedirs(OUT, exist_ok=True)
    for model, folder in (("SimpleMorph", None), ("AnimatedMorphCube", None), ("MorphPrimitivesTest", None),
                          ("RiggedSimple", os.path.join(SKINS, "RiggedSimple"))):
        doc, blobs = embedded(model, folder)
        text = json.loads(json.dumps(doc))
        for b, blob in zip(text["buffers"], blobs):
            b["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        with open(os.path.join(OUT, "seed-%s.gltf" % model), "w", encoding="utf-8") as f:
            json.dump(text, f, separators=(",", ":"), ensure_ascii=False)
        if len(blobs) == 1:
            with open(os.path.join(OUT, "seed-%s.glb" % model), "wb") as f:
                f.write(glb(doc, blobs[0]))


def nested(depth):
    return "[" * depth + "]" * depth


def deep_seeds():
    doc, blobs = embedded("SimpleMorph")
    for b, blob in zip(doc["buffers"], blobs):
        b["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    text = json.dumps(doc, separators=(",", ":"), ensure_ascii=False)
    for depth in (63, 64, 5000):
        with open(os.path.join(OUT, "hostile-deep-extras-%d.gltf" % depth), "w", encoding="utf-8") as f:
            f.write(text[:-1] + ',"extras":' + nested(depth) + "}")
    named = json.loads(text)
    named["meshes"][0]["name"] = "\x1b]0;title\x07\r\x00"
    named["nodes"][0]["name"] = "other.gltf: error: \x1b[2K"
    with open(os.path.join(OUT, "hostile-control-names.gltf"), "w", encoding="utf-8") as f:
        json.dump(named, f, separators=(",", ":"))
    doc, blobs = embedded("SimpleMorph")
    doc["extras"] = json.loads(nested(60))
    with open(os.path.join(OUT, "hostile-deep-extras-60.glb"), "wb") as f:
        f.write(glb(doc, blobs[0]))
    scenes = "tests/fuzz/corpus/scene"
    for depth in (63, 3000):
        with open(os.path.join(scenes, "hostile-deep-%d.json" % depth), "w", encoding="utf-8") as f:
            f.write('{"mesh_a": "cube.obj", "lights": [' + nested(depth) + "]}")
    with open(os.path.join(scenes, "hostile-many-values.json"), "w", encoding="utf-8") as f:
        f.write('{"mesh_a": "cube.obj", "size": [' + ",".join(["0"] * 3000) + "]}")


def skin_seeds():
    """A skinned file whose joint indices or inverse bind matrices do not fit its skin: refused."""
    doc, blobs = embedded("RiggedSimple", os.path.join(SKINS, "RiggedSimple"))
    for b, blob in zip(doc["buffers"], blobs):
        b["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    one_joint = json.loads(json.dumps(doc))
    one_joint["skins"][0]["joints"] = one_joint["skins"][0]["joints"][:1]
    with open(os.path.join(OUT, "hostile-skin-one-joint.gltf"), "w", encoding="utf-8") as f:
        json.dump(one_joint, f, separators=(",", ":"))
    many = json.loads(json.dumps(doc))
    many["skins"][0]["joints"] = many["skins"][0]["joints"] * 3
    with open(os.path.join(OUT, "hostile-skin-short-matrices.gltf"), "w", encoding="utf-8") as f:
        json.dump(many, f, separators=(",", ":"))


main()
deep_seeds()
skin_seeds()
