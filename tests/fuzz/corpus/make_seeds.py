#!/usr/bin/env python3
"""Writes the hand-made glTF fuzz seeds (gltf/seed_*) from tests/data/gltf/CorpusBase.gltf: compact
JSON, a GLB with a BIN chunk, external buffer/image URIs into the harness sandbox (buffer.bin,
image.png), an embedded PNG texture, a sparse accessor and a CUBICSPLINE clip. Deterministic."""
import base64, copy, json, pathlib, struct

here = pathlib.Path(__file__).resolve().parent
base = json.loads((here / "../../data/gltf/CorpusBase.gltf").read_text())
out = here / "gltf"
PNG = bytes.fromhex("89504e470d0a1a0a0000000d49484452000000010000000108060000001f15c4890000000d49444154789c63f8cfc0f01f0005000"
                    "1ff89993d1d0000000049454e44ae426082")
buf = base64.b64decode(base["buffers"][0]["uri"].split(",", 1)[1])

def dump(doc):
    return json.dumps(doc, separators=(",", ":")).encode()

def glb(doc, binary):
    j = dump(doc)
    j += b" " * (-len(j) % 4)
    binary += b"\0" * (-len(binary) % 4)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body

(out / "seed_base.gltf").write_bytes(dump(base))

d = copy.deepcopy(base)
del d["buffers"][0]["uri"]
(out / "seed_base.glb").write_bytes(glb(d, buf))

# Texture through a buffer view inside the GLB, UVs added.
d = copy.deepcopy(base)
del d["buffers"][0]["uri"]
binary = bytearray(buf) + b"\0" * (-len(buf) % 4)
uv_off = len(binary); binary += struct.pack("<6f", 0, 0, 1, 0, 0, 1)
png_off = len(binary); binary += PNG
d["bufferViews"] += [{"buffer": 0, "byteOffset": uv_off, "byteLength": 24},
                     {"buffer": 0, "byteOffset": png_off, "byteLength": len(PNG)}]
d["accessors"].append({"bufferView": 7, "componentType": 5126, "count": 3, "type": "VEC2"})
d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 7
d["meshes"][0]["primitives"][0]["material"] = 0
d["images"] = [{"bufferView": 8, "mimeType": "image/png"}]
d["textures"] = [{"source": 0}]
d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
d["buffers"][0]["byteLength"] = len(binary)
(out / "seed_texture.glb").write_bytes(glb(d, bytes(binary)))

# External image in the sandbox.
d = copy.deepcopy(base)
d["images"] = [{"uri": "image.png"}]
d["textures"] = [{"source": 0}]
d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
d["meshes"][0]["primitives"][0]["material"] = 0
(out / "seed_image_uri.gltf").write_bytes(dump(d))

# External buffer in the sandbox (4096 bytes of pattern; the harness writes it) for a second buffer.
d = copy.deepcopy(base)
d["buffers"].append({"byteLength": 4096, "uri": "buffer.bin"})
d["bufferViews"].append({"buffer": 1, "byteOffset": 0, "byteLength": 64})
d["accessors"].append({"bufferView": 7, "componentType": 5121, "count": 16, "type": "VEC4"})
(out / "seed_external.gltf").write_bytes(dump(d))

# Sparse accessor and a CUBICSPLINE clip.
d = copy.deepcopy(base)
d["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                               "values": {"bufferView": 0}}
(out / "seed_sparse.gltf").write_bytes(dump(d))
d = copy.deepcopy(base)
d["animations"][0]["samplers"][0]["interpolation"] = "STEP"
d["extensionsUsed"] = ["KHR_materials_unlit"]
(out / "seed_step.gltf").write_bytes(dump(d))
