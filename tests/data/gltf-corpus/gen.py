#!/usr/bin/env python3
"""Writes the glTF agreement corpus (tests/data/gltf-corpus) deterministically.

Two kinds of file, each small and built from scratch here (none copied from Khronos' tests):
  ok-*   valid glTF 2.0 covering the spec's variety (every accessor component type and the
         normalised forms, sparse accessors, interleaved views, data: URIs, GLB BIN, an external
         .bin, scenes, cameras, the KHR extensions Éclat reads, unknown optional extensions,
         extras everywhere, primitive modes, skins, morph targets, animations, ...);
  bad-*  the valid base triangle with ONE defect each.
Khronos' glTF-Validator's verdict on every file is in validator-reports.json (written by
tools/gltf-corpus/validate.mjs); tests/gltf/validator_agreement.py compares the loader with it.

Run: python3 tests/data/gltf-corpus/gen.py [OUT_DIR]   (default: this folder)
"""
import base64
import copy
import json
import math
import os
import struct
import sys

# The minimal fixed-bytes PNG writer is the broken-file corpus generator's; one copy of it.
sys.dont_write_bytecode = True  # no __pycache__ inside the repository
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gltf-bad"))
from make_corpus import png_rgba  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))

FMT = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
SIZE = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


PNG = png_rgba(2, 2, [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255])


# Bytes of no image format (no PNG, JPEG, KTX2 or WebP signature; nothing OpenImageIO reads).
UNKNOWN_IMAGE_BYTES = b"\x00ECLAT-UNKNOWN-IMAGE-FORMAT\x00\x00\x00\x00"


def data_uri(mime, data):
    return "data:" + mime + ";base64," + base64.b64encode(data).decode("ascii")


def pack(ctype, values):
    return b"".join(struct.pack("<" + FMT[ctype] * len(v), *v) if isinstance(v, (tuple, list))
                    else struct.pack("<" + FMT[ctype], v) for v in values)


def aligned(ctype, gltf_type, values):
    """Element bytes with the spec's column padding for byte/short matrices (MAT2/MAT3)."""
    if gltf_type not in ("MAT2", "MAT3") or SIZE[ctype] == 4:
        return pack(ctype, values)
    n = 2 if gltf_type == "MAT2" else 3
    out = b""
    for v in values:
        for c in range(n):
            col = pack(ctype, [tuple(v[c * n:(c + 1) * n])])
            out += col + b"\x00" * (-len(col) % 4)
    return out


class Asset:
    """A glTF under construction: JSON plus one binary buffer (buffer 0)."""

    def __init__(self):
        self.g = {"asset": {"version": "2.0", "generator": "tests/data/gltf-corpus/gen.py"}}
        self.bin = bytearray()

    def add(self, key, obj):
        self.g.setdefault(key, []).append(obj)
        return len(self.g[key]) - 1

    def use(self, ext, required=False):
        used = self.g.setdefault("extensionsUsed", [])
        if ext not in used:
            used.append(ext)
        if required and ext not in self.g.setdefault("extensionsRequired", []):
            self.g["extensionsRequired"].append(ext)

    def view(self, data, target=None, stride=None):
        self.bin += b"\x00" * (-len(self.bin) % 4)
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        if target:
            v["target"] = target
        self.bin += data
        return self.add("bufferViews", v)

    def accessor(self, ctype, gltf_type, values, view=None, offset=0, normalized=False, bounds=True, target=None,
                 stride=None):
        """values: a list of tuples (or scalars). Writes a view unless `view` is given."""
        if view is None:
            data = aligned(ctype, gltf_type, values)
            if stride:  # each element padded to the stride
                size = len(data) // len(values)
                data = b"".join(data[i * size:(i + 1) * size] + b"\x00" * (stride - size) for i in range(len(values)))
            view = self.view(data, target, stride)
        a = {"bufferView": view, "componentType": ctype, "count": len(values), "type": gltf_type}
        if offset:
            a["byteOffset"] = offset
        if normalized:
            a["normalized"] = True
        if bounds:
            rows = [v if isinstance(v, (tuple, list)) else (v,) for v in values]
            a["min"] = [min(r[i] for r in rows) for i in range(len(rows[0]))]
            a["max"] = [max(r[i] for r in rows) for i in range(len(rows[0]))]
            if ctype == 5126:  # exact float32 values, as the validator compares them
                a["min"] = [struct.unpack("<f", struct.pack("<f", x))[0] for x in a["min"]]
                a["max"] = [struct.unpack("<f", struct.pack("<f", x))[0] for x in a["max"]]
        return self.add("accessors", a)

    def mesh_node(self, primitive, mesh_extra=None, node_extra=None):
        mesh = {"primitives": [primitive]}
        mesh.update(mesh_extra or {})
        m = self.add("meshes", mesh)
        node = {"mesh": m}
        node.update(node_extra or {})
        n = self.add("nodes", node)
        if "scenes" not in self.g:
            self.g["scenes"] = [{"nodes": []}]
            self.g["scene"] = 0
        self.g["scenes"][0]["nodes"].append(n)
        return n

    def finish(self):
        g = copy.deepcopy(self.g)
        if self.bin:
            g["buffers"] = [{"byteLength": len(self.bin)}]
        if getattr(self, "extra_buffers", None):
            g.setdefault("buffers", []).extend(copy.deepcopy(self.extra_buffers))
        return g, bytes(self.bin)


TRI = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
QUAD = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]
QUAD_UV = [(0.0, 1.0), (1.0, 1.0), (1.0, 0.0), (0.0, 0.0)]
UP = (0.0, 0.0, 1.0)


def triangle(indices=None):
    """The base: one triangle with POSITION and NORMAL, optionally indexed (u16)."""
    a = Asset()
    prim = {"attributes": {"POSITION": a.accessor(5126, "VEC3", TRI, target=34962),
                           "NORMAL": a.accessor(5126, "VEC3", [UP] * 3, target=34962, bounds=False)}}
    if indices:
        prim["indices"] = a.accessor(5123, "SCALAR", indices, target=34963, bounds=False)
    a.mesh_node(prim)
    return a


def textured_quad(a=None, uv=None):
    """A quad with NORMAL, TEXCOORD_0 (given accessor or float), u16 indices and one texture."""
    a = a or Asset()
    attrs = {"POSITION": a.accessor(5126, "VEC3", QUAD, target=34962),
             "NORMAL": a.accessor(5126, "VEC3", [UP] * 4, target=34962, bounds=False)}
    attrs["TEXCOORD_0"] = uv(a) if uv else a.accessor(5126, "VEC2", QUAD_UV, target=34962, bounds=False)
    image = a.add("images", {"uri": data_uri("image/png", PNG)})
    a.add("samplers", {"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497})
    texture = a.add("textures", {"source": image, "sampler": 0})
    material = a.add("materials", {"pbrMetallicRoughness": {"baseColorTexture": {"index": texture}}})
    prim = {"attributes": attrs, "material": material,
            "indices": a.accessor(5123, "SCALAR", [0, 1, 2, 0, 2, 3], target=34963, bounds=False)}
    a.mesh_node(prim)
    return a


def skinned_triangle(weights=(0.5, 0.5, 0.0, 0.0)):
    """The base triangle skinned to a two-joint chain (joint 1 the child of joint 0)."""
    a = Asset()
    prim = {"attributes": {"POSITION": a.accessor(5126, "VEC3", TRI, target=34962),
                           "JOINTS_0": a.accessor(5121, "VEC4", [(0, 1, 0, 0)] * 3, target=34962, bounds=False),
                           "WEIGHTS_0": a.accessor(5126, "VEC4", [weights] * 3, target=34962, bounds=False)}}
    a.g["meshes"] = [{"primitives": [prim]}]
    ibm = a.accessor(5126, "MAT4", [(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1),
                                    (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1)], bounds=False)
    a.g["skins"] = [{"joints": [1, 2], "inverseBindMatrices": ibm, "skeleton": 1}]
    a.g["nodes"] = [{"mesh": 0, "skin": 0}, {"children": [2]}, {"translation": [0.0, 1.0, 0.0]}]
    a.g["scenes"] = [{"nodes": [0, 1]}]
    a.g["scene"] = 0
    return a


# --- writers --------------------------------------------------------------------------------

def write_gltf(out, name, asset, external_bin=False):
    g, data = asset.finish()
    if data:
        if external_bin:
            bin_name = name.rsplit(".", 1)[0] + ".bin"
            with open(os.path.join(out, bin_name), "wb") as f:
                f.write(data)
            g["buffers"][0]["uri"] = bin_name
        else:
            g["buffers"][0]["uri"] = data_uri("application/octet-stream", data)
    with open(os.path.join(out, name), "w", encoding="utf-8") as f:
        json.dump(g, f, indent=1, sort_keys=False)
        f.write("\n")


def glb_bytes(g, data):
    js = json.dumps(g, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js
    if data:
        data += b"\x00" * (-len(data) % 4)
        body += struct.pack("<II", len(data), 0x004E4942) + data
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def write_glb(out, name, asset):
    g, data = asset.finish()
    with open(os.path.join(out, name), "wb") as f:
        f.write(glb_bytes(g, data))


# --- valid files ----------------------------------------------------------------------------

def valid_cases():
    c = {}
    c["ok-triangle-nonindexed.gltf"] = triangle()
    c["ok-indices-u16.gltf"] = triangle([0, 1, 2])
    for ctype, name in ((5121, "u8"), (5125, "u32")):
        a = triangle()
        a.g["meshes"][0]["primitives"][0]["indices"] = a.accessor(ctype, "SCALAR", [0, 1, 2], target=34963,
                                                                  bounds=False)
        c["ok-indices-" + name + ".gltf"] = a

    # TEXCOORD_0 in each core form: float, normalised unsigned byte, normalised unsigned short.
    c["ok-texcoord-float.gltf"] = textured_quad()
    c["ok-texcoord-u8-normalized.gltf"] = textured_quad(
        uv=lambda a: a.accessor(5121, "VEC2", [(0, 255), (255, 255), (255, 0), (0, 0)], normalized=True,
                                target=34962, stride=4, bounds=False))
    c["ok-texcoord-u16-normalized.gltf"] = textured_quad(
        uv=lambda a: a.accessor(5123, "VEC2", [(0, 65535), (65535, 65535), (65535, 0), (0, 0)], normalized=True,
                                target=34962, bounds=False))

    # COLOR_0: float VEC3, normalised u8 VEC4, normalised u16 VEC4.
    for ctype, kind, one, name in ((5126, "VEC3", 1.0, "float-vec3"), (5121, "VEC4", 255, "u8-vec4"),
                                   (5123, "VEC4", 65535, "u16-vec4")):
        a = triangle()
        n = COMPONENTS[kind]
        colours = [tuple([one] + [0] * (n - 1)), tuple([0, one] + [0] * (n - 2)), tuple([0, 0, one] + [one] * (n - 3))]
        stride = 4 if ctype == 5121 else (8 if ctype == 5123 else None)
        a.g["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = a.accessor(
            ctype, kind, colours, normalized=ctype != 5126, target=34962, stride=stride, bounds=False)
        c["ok-color-" + name + ".gltf"] = a

    # KHR_mesh_quantization: positions as byte, short, unsigned byte (integer), normals as
    # normalised byte, texcoords as unnormalised unsigned short.
    for ctype, name in ((5120, "i8"), (5122, "i16"), (5121, "u8"), (5123, "u16")):
        a = Asset()
        a.use("KHR_mesh_quantization", required=True)
        pos = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
        stride = 4 if SIZE[ctype] == 1 else 8
        prim = {"attributes": {"POSITION": a.accessor(ctype, "VEC3", pos, target=34962, stride=stride),
                               "NORMAL": a.accessor(5120, "VEC3", [(0, 0, 127)] * 3, normalized=True,
                                                    target=34962, stride=4, bounds=False),
                               "TEXCOORD_0": a.accessor(5123, "VEC2", [(0, 0), (1, 0), (0, 1)], target=34962,
                                                        bounds=False)}}
        a.mesh_node(prim, node_extra={"scale": [0.5, 0.5, 0.5]})
        c["ok-quantized-position-" + name + ".gltf"] = a

    # Accessors no mesh uses, of every component type and matrix type (the spec allows them).
    a = triangle()
    a.accessor(5120, "MAT2", [(1, 0, 0, 1)])
    a.accessor(5122, "MAT3", [(1, 0, 0, 0, 1, 0, 0, 0, 1)])
    a.accessor(5125, "SCALAR", [1, 2, 3])
    a.accessor(5126, "MAT4", [(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)])
    c["ok-unused-accessors-all-types.gltf"] = a

    # A custom attribute (leading underscore) in an integer type (not unsigned int: core forbids it).
    a = triangle()
    a.g["meshes"][0]["primitives"][0]["attributes"]["_TEMPERATURE"] = a.accessor(5123, "SCALAR", [1, 2, 3], stride=4,
                                                                                 target=34962, bounds=False)
    c["ok-custom-attribute.gltf"] = a

    # Sparse: over a bufferView, and without one (zeros then the sparse values).
    for with_view in (True, False):
        a = Asset()
        base = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.0)]
        if with_view:  # the third vertex replaced: (0,0,0) -> (0,1,0)
            acc = a.accessor(5126, "VEC3", base, target=34962, bounds=False)
            indices, values = [2], [(0.0, 1.0, 0.0)]
        else:  # zeros, then the second and third vertex given
            acc = a.add("accessors", {"componentType": 5126, "count": 3, "type": "VEC3"})
            indices, values = [1, 2], [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
        a.g["accessors"][acc].update({"min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 0.0]})
        idx = a.view(pack(5121, indices))
        val = a.view(pack(5126, values))
        a.g["accessors"][acc]["sparse"] = {"count": len(indices),
                                           "indices": {"bufferView": idx, "componentType": 5121},
                                           "values": {"bufferView": val}}
        a.mesh_node({"attributes": {"POSITION": acc}})
        c["ok-sparse-" + ("over-view" if with_view else "no-view") + ".gltf"] = a

    # Interleaved POSITION+NORMAL (stride 24) and POSITION+NORMAL+TEXCOORD_0 (stride 32).
    for with_uv in (False, True):
        a = Asset()
        uvs = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]
        stride = 32 if with_uv else 24
        data = b"".join(pack(5126, [p, UP] + ([uvs[i]] if with_uv else [])) for i, p in enumerate(TRI))
        v = a.view(data, 34962, stride)
        pos = a.accessor(5126, "VEC3", TRI, view=v)
        attrs = {"POSITION": pos, "NORMAL": a.accessor(5126, "VEC3", [UP] * 3, view=v, offset=12, bounds=False)}
        if with_uv:
            attrs["TEXCOORD_0"] = a.accessor(5126, "VEC2", uvs, view=v, offset=24, bounds=False)
        a.mesh_node({"attributes": attrs})
        c["ok-interleaved-stride%d.gltf" % stride] = a

    # Two vertex accessors in one view need its byteStride even when tightly packed (here 12).
    a = Asset()
    v = a.view(pack(5126, TRI + [UP] * 3), 34962, 12)
    a.mesh_node({"attributes": {"POSITION": a.accessor(5126, "VEC3", TRI, view=v),
                                "NORMAL": a.accessor(5126, "VEC3", [UP] * 3, view=v, offset=36, bounds=False)}})
    c["ok-shared-view-offsets.gltf"] = a

    # Containers: GLB with BIN, GLB without BIN (no buffers), external .bin, image in GLB BIN.
    c["ok-binary.glb"] = triangle([0, 1, 2])
    a = Asset()
    a.g["scenes"] = [{"nodes": [0]}]
    a.g["nodes"] = [{"name": "empty"}]
    c["ok-binary-no-bin.glb"] = a
    c["ok-external-bin.gltf"] = triangle([0, 1, 2])
    a = textured_quad()
    img = a.view(PNG)
    a.g["images"][0] = {"bufferView": img, "mimeType": "image/png"}
    c["ok-image-in-bin.glb"] = a

    # Scenes: two with scene 1 default; scenes without `scene`; no scenes at all (a library).
    a = triangle()
    n = a.add("nodes", {"translation": [2.0, 0.0, 0.0], "mesh": 0})
    a.g["scenes"].append({"nodes": [n], "name": "second"})
    a.g["scene"] = 1
    c["ok-two-scenes.gltf"] = a
    a = triangle()
    del a.g["scene"]
    c["ok-scene-not-set.gltf"] = a
    a = triangle()
    del a.g["scene"], a.g["scenes"]
    c["ok-no-scenes.gltf"] = a
    a = Asset()
    c["ok-asset-only.gltf"] = a
    a = triangle()
    a.g["scenes"].append({})
    c["ok-empty-scene.gltf"] = a

    # Cameras: perspective with aspectRatio, without, without zfar (infinite); orthographic.
    a = triangle()
    cams = [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100.0, "aspectRatio": 1.5}},
            {"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.01}},
            {"type": "orthographic", "orthographic": {"xmag": 2.0, "ymag": 1.5, "znear": 0.0, "zfar": 10.0}}]
    for i, cam in enumerate(cams):
        a.add("cameras", cam)
        a.g["scenes"][0]["nodes"].append(a.add("nodes", {"camera": i, "translation": [0.0, 0.0, 3.0 + i]}))
    c["ok-cameras.gltf"] = a

    # KHR_lights_punctual: directional, point with range, spot with cones.
    a = triangle()
    a.use("KHR_lights_punctual")
    a.g["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "directional", "intensity": 3.0, "color": [1.0, 0.9, 0.8]},
        {"type": "point", "intensity": 100.0, "range": 20.0},
        {"type": "spot", "intensity": 500.0, "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}}]}}
    for i in range(3):
        a.g["scenes"][0]["nodes"].append(a.add("nodes", {"extensions": {"KHR_lights_punctual": {"light": i}},
                                                         "translation": [0.0, 1.0, 2.0]}))
    c["ok-lights-punctual.gltf"] = a

    # Material extensions Éclat reads.
    a = textured_quad()
    a.use("KHR_texture_transform")
    a.g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        "KHR_texture_transform": {"offset": [0.5, 0.0], "rotation": 0.3, "scale": [2.0, 2.0]}}
    c["ok-texture-transform.gltf"] = a
    a = triangle()
    a.use("KHR_materials_emissive_strength")
    a.add("materials", {"emissiveFactor": [1.0, 0.5, 0.0],
                        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4.0}}})
    a.g["meshes"][0]["primitives"][0]["material"] = 0
    c["ok-emissive-strength.gltf"] = a
    a = triangle()
    a.use("KHR_materials_ior")
    a.use("KHR_materials_specular")
    a.add("materials", {"extensions": {"KHR_materials_ior": {"ior": 1.33},
                                       "KHR_materials_specular": {"specularFactor": 0.5,
                                                                  "specularColorFactor": [1.0, 0.8, 0.8]}}})
    a.g["meshes"][0]["primitives"][0]["material"] = 0
    c["ok-ior-specular.gltf"] = a

    # Every texture slot, occlusion on TEXCOORD_1, alpha modes, double-sided, sampler enums.
    a = textured_quad()
    a.g["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = a.accessor(5126, "VEC2", QUAD_UV, target=34962,
                                                                               bounds=False)
    a.g["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = a.accessor(5126, "VEC4", [(1.0, 0.0, 0.0, 1.0)] * 4,
                                                                            target=34962, bounds=False)
    a.add("samplers", {"magFilter": 9728, "minFilter": 9984, "wrapS": 33071, "wrapT": 33648})
    a.add("samplers", {"minFilter": 9985})
    a.add("samplers", {"minFilter": 9986})
    a.add("samplers", {"minFilter": 9728})
    a.add("samplers", {"minFilter": 9729})
    for s in range(1, 6):
        a.add("textures", {"source": 0, "sampler": s})
    a.g["materials"][0] = {
        "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "baseColorFactor": [1.0, 1.0, 1.0, 0.5],
                                 "metallicRoughnessTexture": {"index": 1}, "metallicFactor": 0.2,
                                 "roughnessFactor": 0.7},
        "normalTexture": {"index": 2, "scale": 0.8}, "occlusionTexture": {"index": 3, "texCoord": 1, "strength": 0.5},
        "emissiveTexture": {"index": 4}, "emissiveFactor": [1.0, 1.0, 1.0], "alphaMode": "BLEND", "doubleSided": True}
    a.add("materials", {"alphaMode": "MASK", "alphaCutoff": 0.3})
    a.add("materials", {"alphaMode": "OPAQUE"})
    c["ok-all-texture-slots.gltf"] = a

    # A texture without `source` (an extension could supply one; nothing here does).
    a = textured_quad()
    a.add("textures", {"sampler": 0})
    c["ok-texture-without-source.gltf"] = a

    # Unknown optional extensions (not required) on the root, a node and a material, and extras.
    a = textured_quad()
    a.use("EXT_eclat_unknown_thing")
    a.g["extensions"] = {"EXT_eclat_unknown_thing": {"answer": 42}}
    a.g["nodes"][0]["extensions"] = {"EXT_eclat_unknown_thing": {}}
    a.g["materials"][0]["extensions"] = {"EXT_eclat_unknown_thing": {"x": [1, 2]}}
    c["ok-unknown-extension-optional.gltf"] = a
    a = textured_quad()
    extras = {"note": "extras are application data", "n": [1, {"deep": True}]}
    for key in ("asset", "scenes", "nodes", "meshes", "materials", "textures", "images", "samplers", "accessors",
                "bufferViews"):
        for obj in (a.g[key] if isinstance(a.g[key], list) else [a.g[key]]):
            obj["extras"] = extras
    a.g["meshes"][0]["primitives"][0]["extras"] = extras
    a.g["extras"] = extras
    a.g["asset"]["copyright"] = "public domain (generated)"
    a.g["asset"]["minVersion"] = "2.0"
    c["ok-extras-everywhere.gltf"] = a

    # Node variety: empty nodes, a deep chain, matrix transforms, TRS with unit quaternion.
    a = triangle()
    parent = 0
    for i in range(6):
        child = a.add("nodes", {"name": "chain%d" % i} if i % 2 else {})
        a.g["nodes"][parent].setdefault("children", []).append(child)
        parent = child
    a.g["nodes"][parent]["mesh"] = 0
    c["ok-empty-nodes-chain.gltf"] = a
    a = triangle()
    a.g["nodes"][0]["matrix"] = [2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, -2.0, 0.0, 0.0, 1.0, 2.0, 3.0, 1.0]
    c["ok-node-matrix.gltf"] = a
    a = triangle()
    s = math.sqrt(0.5)
    a.g["nodes"][0].update({"translation": [1.0, 2.0, 3.0], "rotation": [0.0, s, 0.0, s], "scale": [1.0, 2.0, 0.5]})
    c["ok-node-trs.gltf"] = a
    a = triangle()
    a.g["nodes"][0]["scale"] = [-1.0, 1.0, 1.0]
    c["ok-node-negative-scale.gltf"] = a

    # Primitive modes: points, lines, line loop, line strip, triangle strip, fan.
    for mode, name in ((0, "points"), (1, "lines"), (2, "line-loop"), (3, "line-strip"), (5, "triangle-strip"),
                       (6, "triangle-fan")):
        a = Asset()
        pts = QUAD if mode != 1 else QUAD
        a.mesh_node({"attributes": {"POSITION": a.accessor(5126, "VEC3", pts, target=34962)}, "mode": mode})
        c["ok-mode-" + name + ".gltf"] = a

    # A primitive without POSITION (legal: an extension could provide it) next to a normal one.
    a = triangle()
    a.g["meshes"][0]["primitives"].append({"attributes": {"NORMAL": 1}})
    c["ok-primitive-without-position.gltf"] = a
    # Two meshes sharing accessors, two primitives with different materials.
    a = triangle()
    a.add("materials", {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.0, 0.0, 1.0]}})
    a.add("materials", {"name": "rough", "pbrMetallicRoughness": {"roughnessFactor": 1.0, "metallicFactor": 0.0}})
    a.g["meshes"][0]["primitives"][0]["material"] = 0
    a.g["meshes"][0]["primitives"].append({"attributes": {"POSITION": 0, "NORMAL": 1}, "material": 1})
    c["ok-two-primitives-materials.gltf"] = a

    # Morph targets with mesh weights and an animation of them; skin with two joints.
    a = triangle()
    d = a.accessor(5126, "VEC3", [(0.0, 0.0, 0.5)] * 3)
    dn = a.accessor(5126, "VEC3", [(0.0, 0.0, 0.0)] * 3, bounds=False)
    a.g["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": d, "NORMAL": dn}]
    a.g["meshes"][0]["weights"] = [0.5]
    t = a.accessor(5126, "SCALAR", [0.0, 1.0])
    w = a.accessor(5126, "SCALAR", [0.0, 1.0], bounds=False)
    a.add("animations", {"channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}],
                         "samplers": [{"input": t, "output": w}]})
    c["ok-morph-animated.gltf"] = a

    a = skinned_triangle()
    t = a.accessor(5126, "SCALAR", [0.0, 0.5, 1.0])
    rot = a.accessor(5126, "VEC4", [(0.0, 0.0, 0.0, 1.0), (0.0, 0.0, s, s), (0.0, 0.0, 1.0, 0.0)], bounds=False)
    tr = a.accessor(5126, "VEC3", [(0.0, 1.0, 0.0)] * 3, bounds=False)
    sc = a.accessor(5126, "VEC3", [(1.0, 1.0, 1.0)] * 9, bounds=False)
    a.g["animations"] = [{"name": "bend", "channels": [
        {"sampler": 0, "target": {"node": 2, "path": "rotation"}},
        {"sampler": 1, "target": {"node": 2, "path": "translation"}},
        {"sampler": 2, "target": {"node": 1, "path": "scale"}}],
        "samplers": [{"input": t, "output": rot, "interpolation": "LINEAR"},
                     {"input": t, "output": tr, "interpolation": "STEP"},
                     {"input": t, "output": sc, "interpolation": "CUBICSPLINE"}]}]
    c["ok-skin-animation.gltf"] = a

    # Rotations as normalised shorts in an animation (KHR_mesh_quantization not needed for that).
    a = triangle()
    t = a.accessor(5126, "SCALAR", [0.0, 1.0])
    rot = a.accessor(5122, "VEC4", [(0, 0, 0, 32767), (0, 32767, 0, 0)], normalized=True, bounds=False)
    a.add("animations", {"channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}],
                         "samplers": [{"input": t, "output": rot}]})
    c["ok-animation-normalized-rotation.gltf"] = a

    # EXT_mesh_gpu_instancing (optional): three instances by translation.
    a = triangle()
    a.use("EXT_mesh_gpu_instancing")
    tr = a.accessor(5126, "VEC3", [(0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (4.0, 0.0, 0.0)], bounds=False)
    a.g["nodes"][0]["extensions"] = {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": tr}}}
    c["ok-gpu-instancing.gltf"] = a

    # A .gltf buffer without uri that nothing uses (EXT_meshopt_compression fallbacks look so).
    a = triangle()
    a.extra_buffers = [{"byteLength": 1024}]
    c["ok-buffer-without-uri-unused.gltf"] = a
    # An image whose bytes are in no format the validator knows (it warns): drawn without it.
    a = textured_quad()
    a.g["images"][0] = {"bufferView": a.view(UNKNOWN_IMAGE_BYTES),
                        "mimeType": "image/png"}
    c["ok-image-unknown-format.gltf"] = a
    # The same bytes in an external file, named with an extension no one knows and with ".png":
    # the format is the bytes', not the name's.
    for name, uri in (("image-external-unknown-format", "image-external-unknown-format.xyz"),
                      ("image-external-png-name-unknown-bytes", "image-external-png-name-unknown-bytes.png")):
        a = textured_quad()
        a.g["images"][0] = {"uri": uri}
        a.external_files = {uri: UNKNOWN_IMAGE_BYTES}
        c["ok-%s.gltf" % name] = a

    # A node used as a camera and a mesh holder at once, and a named everything.
    a = triangle()
    a.add("cameras", {"type": "perspective", "perspective": {"yfov": 1.0, "znear": 0.5, "zfar": 50.0}, "name": "c"})
    a.g["nodes"][0].update({"camera": 0, "name": "both"})
    a.g["meshes"][0]["name"] = "tri"
    a.g["scenes"][0]["name"] = "main"
    c["ok-node-camera-and-mesh.gltf"] = a
    return c


# --- broken files: the base triangle with one defect each -----------------------------------

def broken_cases():
    c = {}

    def bad(name, edit, base=None, glb=False):
        a = base() if base else triangle([0, 1, 2])
        edit(a)
        c[name + (".glb" if glb else ".gltf")] = a

    def prim(a):
        return a.g["meshes"][0]["primitives"][0]

    def acc(a, i):
        return a.g["accessors"][i]

    def set_index(a, values, ctype=5123):
        view = a.g["bufferViews"][acc(a, 2)["bufferView"]]
        data = pack(ctype, values)
        a.bin[view["byteOffset"]:view["byteOffset"] + len(data)] = data

    bad("bad-index-out-of-range", lambda a: set_index(a, [0, 1, 7]))
    bad("bad-index-primitive-restart", lambda a: set_index(a, [0, 1, 65535]))
    bad("bad-accessor-past-view", lambda a: acc(a, 0).update(count=4))
    bad("bad-accessor-offset-unaligned", lambda a: acc(a, 1).update(byteOffset=2, count=2))
    bad("bad-bytestride-small", lambda a: a.g["bufferViews"][0].update(byteStride=8))
    bad("bad-bytestride-not-multiple-of-4", lambda a: a.g["bufferViews"][0].update(byteStride=14))
    bad("bad-bytestride-too-big", lambda a: a.g["bufferViews"][0].update(byteStride=256))
    bad("bad-shared-view-without-stride", lambda a: (
        a.g["bufferViews"][0].update(byteLength=72),
        prim(a)["attributes"].update(NORMAL=a.add("accessors", dict(acc(a, 1), bufferView=0, byteOffset=36)))))
    bad("bad-bufferview-past-buffer", lambda a: a.g["bufferViews"][1].update(byteLength=400))
    bad("bad-index-view-with-stride", lambda a: a.g["bufferViews"][2].update(byteStride=4))
    bad("bad-position-max-wrong", lambda a: acc(a, 0).update(max=[2.0, 1.0, 0.0]))
    bad("bad-position-min-wrong", lambda a: acc(a, 0).update(min=[-1.0, 0.0, 0.0]))
    bad("bad-position-no-bounds", lambda a: (acc(a, 0).pop("min"), acc(a, 0).pop("max")))
    bad("bad-unknown-required-extension", lambda a: (a.use("EXT_eclat_nonexistent", required=True)))
    bad("bad-required-not-used", lambda a: a.g.update(extensionsRequired=["KHR_materials_ior"]))
    bad("bad-extension-undeclared", lambda a: a.g["nodes"][0].update(
        extensions={"KHR_lights_punctual": {"light": 0}}))
    bad("bad-component-type-invalid", lambda a: acc(a, 1).update(componentType=5124))
    bad("bad-accessor-type-invalid", lambda a: acc(a, 1).update(type="VEC5"))
    bad("bad-primitive-mode-invalid", lambda a: prim(a).update(mode=9))
    bad("bad-sampler-filter-invalid", lambda a: (a.add("samplers", {"magFilter": 1234}),))
    bad("bad-alpha-mode-invalid", lambda a: (a.add("materials", {"alphaMode": "CUTOUT"}),
                                             prim(a).update(material=0)))
    bad("bad-accessor-no-component-type", lambda a: acc(a, 1).pop("componentType"))
    bad("bad-accessor-no-count", lambda a: acc(a, 1).pop("count"))
    bad("bad-bufferview-no-bytelength", lambda a: a.g["bufferViews"][1].pop("byteLength"))
    bad("bad-asset-no-version", lambda a: a.g["asset"].pop("version"))
    bad("bad-asset-version-1", lambda a: a.g["asset"].update(version="1.0"))
    bad("bad-no-asset", lambda a: a.g.pop("asset"))
    bad("bad-rotation-non-unit", lambda a: a.g["nodes"][0].update(rotation=[0.0, 0.0, 0.0, 2.0]))
    bad("bad-matrix-singular", lambda a: a.g["nodes"][0].update(matrix=[0.0] * 15 + [1.0]))
    bad("bad-matrix-and-trs", lambda a: a.g["nodes"][0].update(
        matrix=[1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0], translation=[1.0, 0.0, 0.0]))
    bad("bad-mesh-no-primitives", lambda a: a.g["meshes"][0].update(primitives=[]))
    bad("bad-attribute-count-mismatch", lambda a: acc(a, 1).update(count=2))
    bad("bad-position-vec2", lambda a: acc(a, 0).update(type="VEC2", min=[0.0, 0.0], max=[1.0, 1.0]))
    bad("bad-normal-not-unit", lambda a: a.bin.__setitem__(slice(36 + 8, 36 + 12), struct.pack("<f", 3.0)))
    bad("bad-position-nan", lambda a: (a.bin.__setitem__(slice(0, 4), struct.pack("<f", float("nan")))))
    bad("bad-position-inf", lambda a: (a.bin.__setitem__(slice(12, 16), struct.pack("<f", float("inf")))))
    bad("bad-normalized-float", lambda a: acc(a, 1).update(normalized=True))
    bad("bad-texcoord-u8-unnormalized", lambda a: prim(a)["attributes"].update(
        TEXCOORD_0=a.accessor(5121, "VEC2", [(0, 1), (1, 1), (1, 0)], target=34962, stride=4, bounds=False)))
    bad("bad-scene-out-of-range", lambda a: a.g.update(scene=3))
    bad("bad-scene-node-out-of-range", lambda a: a.g["scenes"][0]["nodes"].append(9))
    bad("bad-scene-node-duplicate", lambda a: a.g["scenes"][0]["nodes"].append(0))
    bad("bad-node-mesh-out-of-range", lambda a: a.g["nodes"][0].update(mesh=4))
    bad("bad-node-loop", lambda a: (a.add("nodes", {"children": [2]}), a.add("nodes", {"children": [1]}),
                                    a.g["nodes"][0].update(children=[1])))
    bad("bad-node-two-parents", lambda a: (a.add("nodes", {}), a.add("nodes", {"children": [1]}),
                                           a.g["nodes"][0].update(children=[1]), a.g["scenes"][0]["nodes"].append(2)))
    bad("bad-material-out-of-range", lambda a: prim(a).update(material=2))
    bad("bad-texture-source-out-of-range", lambda a: a.g["textures"].__setitem__(0, {"source": 5}), textured_quad)
    bad("bad-texture-index-out-of-range", lambda a: a.g["materials"][0]["pbrMetallicRoughness"].update(
        baseColorTexture={"index": 7}), textured_quad)
    bad("bad-texcoord1-missing", lambda a: a.g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(
        texCoord=1), textured_quad)
    bad("bad-image-not-an-image", lambda a: a.g["images"][0].update(
        uri=data_uri("image/png", b"this is not a png at all")), textured_quad)

    # External image files: one that is not there, one with a PNG signature and garbage after it.
    bad("bad-image-external-missing", lambda a: a.g["images"][0].update(uri="bad-image-external-missing.png"),
        textured_quad)
    png_garbage = b"\x89PNG\r\n\x1a\n" + bytes((i * 37 + 11) % 256 for i in range(56))

    def png_signature_garbage(a):
        a.g["images"][0] = {"uri": "bad-image-external-png-garbage.png"}
        a.external_files = {"bad-image-external-png-garbage.png": png_garbage}
    bad("bad-image-external-png-garbage", png_signature_garbage, textured_quad)
    bad("bad-base-color-factor-range", lambda a: (a.add("materials", {
        "pbrMetallicRoughness": {"baseColorFactor": [2.0, 1.0, 1.0, 1.0]}}), prim(a).update(material=0)))
    bad("bad-alpha-cutoff-negative", lambda a: (a.add("materials", {"alphaMode": "MASK", "alphaCutoff": -0.5}),
                                                prim(a).update(material=0)))
    bad("bad-camera-zfar-le-znear", lambda a: (a.add("cameras", {"type": "perspective", "perspective": {
        "yfov": 0.8, "znear": 1.0, "zfar": 0.5}}), a.g["nodes"][0].update(camera=0)))
    bad("bad-camera-yfov-zero", lambda a: (a.add("cameras", {"type": "perspective", "perspective": {
        "yfov": 0.0, "znear": 0.1}}), a.g["nodes"][0].update(camera=0)))
    bad("bad-camera-type-missing", lambda a: (a.add("cameras", {"perspective": {"yfov": 0.8, "znear": 0.1}}),
                                              a.g["nodes"][0].update(camera=0)))

    def spot(a):
        a.use("KHR_lights_punctual")
        a.g["extensions"] = {"KHR_lights_punctual": {"lights": [
            {"type": "spot", "intensity": 5.0, "spot": {"innerConeAngle": 0.8, "outerConeAngle": 0.4}}]}}
        a.g["nodes"][0]["extensions"] = {"KHR_lights_punctual": {"light": 0}}
    bad("bad-spot-inner-over-outer", spot)

    def light_oob(a):
        a.use("KHR_lights_punctual")
        a.g["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point"}]}}
        a.g["nodes"][0]["extensions"] = {"KHR_lights_punctual": {"light": 3}}
    bad("bad-light-out-of-range", light_oob)

    def light(props):
        def edit(a):
            a.use("KHR_lights_punctual")
            a.g["extensions"] = {"KHR_lights_punctual": {"lights": [props]}}
            a.g["nodes"][0]["extensions"] = {"KHR_lights_punctual": {"light": 0}}
        return edit
    bad("bad-light-intensity-negative", light({"type": "point", "intensity": -5.0}))
    bad("bad-light-range-zero", light({"type": "point", "range": 0.0}))
    bad("bad-light-type-invalid", light({"type": "area"}))
    bad("bad-light-color-range", light({"type": "directional", "color": [2.0, 1.0, 1.0]}))

    def emissive_strength(a):
        a.use("KHR_materials_emissive_strength")
        a.add("materials", {"emissiveFactor": [1.0, 1.0, 1.0],
                            "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": -2.0}}})
        prim(a).update(material=0)
    bad("bad-emissive-strength-negative", emissive_strength)

    def texture_transform(a):
        a.use("KHR_texture_transform")
        a.g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
            "KHR_texture_transform": {"scale": [1.0]}}
    bad("bad-texture-transform-scale-length", texture_transform, textured_quad)
    bad("bad-glb-length-wrong", lambda a: setattr(a, "glb_length_delta", 8), glb=True)
    bad("bad-texture-sampler-out-of-range", lambda a: a.g["textures"][0].update(sampler=4), textured_quad)
    bad("bad-accessor-sparse-index-out-of-range", lambda a: a.g["accessors"].__setitem__(0, dict(
        acc(a, 0), sparse={"count": 1, "indices": {"bufferView": a.view(pack(5121, [7])), "componentType": 5121},
                           "values": {"bufferView": a.view(pack(5126, [(0.0, 0.5, 0.0)]))}})))
    bad("bad-buffer-bytelength-too-big", lambda a: setattr(a, "extra_length", 64))
    bad("bad-mesh-weights-count", lambda a: a.g["meshes"][0].update(weights=[0.5, 0.5]))
    bad("bad-morph-target-count", lambda a: prim(a).update(
        targets=[{"POSITION": a.accessor(5126, "VEC3", [(0.0, 0.0, 1.0)] * 2)}]))
    bad("bad-morph-target-accessor-out-of-range", lambda a: prim(a).update(targets=[{"POSITION": 9}]))
    bad("bad-skin-inverse-bind-out-of-range", lambda a: (a.add("skins", {"joints": [0], "inverseBindMatrices": 9}),))
    bad("bad-skin-skeleton-out-of-range", lambda a: (a.add("skins", {"joints": [0], "skeleton": 9}),))
    bad("bad-skin-weights-not-normalized", lambda a: None, lambda: skinned_triangle((0.5, 0.3, 0.0, 0.0)))
    bad("bad-skin-joint-out-of-range", lambda a: (a.add("skins", {"joints": [5]}), a.g["nodes"][0].update(skin=0)))

    def anim(a, **edits):
        t = a.accessor(5126, "SCALAR", edits.get("times", [0.0, 1.0]))
        out = a.accessor(5126, "VEC3", [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)], bounds=False)
        channel = {"sampler": edits.get("sampler", 0), "target": {"node": edits.get("node", 0), "path": "translation"}}
        a.add("animations", {"channels": [channel], "samplers": [{"input": t, "output": out}]})
    bad("bad-animation-input-decreasing", lambda a: anim(a, times=[1.0, 0.5]))
    bad("bad-animation-node-out-of-range", lambda a: anim(a, node=6))
    bad("bad-animation-sampler-out-of-range", lambda a: anim(a, sampler=2))
    bad("bad-unexpected-property-type", lambda a: a.g["nodes"][0].update(name=7))
    bad("bad-json-syntax", lambda a: setattr(a, "raw_json", b'{"asset": {"version": "2.0"},,}'))
    bad("bad-glb-bin-short", lambda a: setattr(a, "truncate_bin", 8), glb=True)
    bad("bad-glb-external-uri-missing", lambda a: setattr(a, "external_missing", True))
    return c


def write_case(out, name, asset):
    for file_name, data in sorted(getattr(asset, "external_files", {}).items()):
        with open(os.path.join(out, file_name), "wb") as f:
            f.write(data)
    if getattr(asset, "raw_json", None):
        with open(os.path.join(out, name), "wb") as f:
            f.write(asset.raw_json + b"\n")
        return
    if getattr(asset, "extra_length", 0):
        g, data = asset.finish()
        g["buffers"][0]["uri"] = data_uri("application/octet-stream", data)
        g["buffers"][0]["byteLength"] += asset.extra_length
        with open(os.path.join(out, name), "w", encoding="utf-8") as f:
            json.dump(g, f, indent=1)
            f.write("\n")
        return
    if getattr(asset, "external_missing", False):
        g, data = asset.finish()
        g["buffers"][0]["uri"] = "missing-file.bin"
        with open(os.path.join(out, name), "w", encoding="utf-8") as f:
            json.dump(g, f, indent=1)
            f.write("\n")
        return
    if name.endswith(".glb"):
        if getattr(asset, "glb_length_delta", 0):
            g, data = asset.finish()
            glb = bytearray(glb_bytes(g, data))
            glb[8:12] = struct.pack("<I", len(glb) + asset.glb_length_delta)
            with open(os.path.join(out, name), "wb") as f:
                f.write(bytes(glb))
            return
        if getattr(asset, "truncate_bin", 0):
            g, data = asset.finish()
            data = data[:-asset.truncate_bin]
            with open(os.path.join(out, name), "wb") as f:
                f.write(glb_bytes(g, data))
            return
        write_glb(out, name, asset)
    else:
        write_gltf(out, name, asset, external_bin=name == "ok-external-bin.gltf")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else HERE
    os.makedirs(out, exist_ok=True)
    cases = {}
    cases.update(valid_cases())
    cases.update(broken_cases())
    for name in sorted(cases):
        write_case(out, name, cases[name])
    print("%d files written to %s" % (len(cases), out))


if __name__ == "__main__":
    main()
