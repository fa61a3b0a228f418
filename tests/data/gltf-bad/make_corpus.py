#!/usr/bin/env python3
"""Writes the broken-glTF corpus (tests/data/gltf-bad) deterministically.

Every case is one small edit of a valid base asset (a textured quad with normals, u16 indices,
a node tree and a KHR_lights_punctual lamp), so the edit alone is what the loader must refuse.
base.gltf and base.glb are written too: the test checks that they load, which proves each case
fails for its own reason. expected.tsv lists, per file, substrings the error must contain (the
JSON pointer first, then a key phrase), tab-separated.

Run: python3 tests/data/gltf-bad/make_corpus.py   (rewrites the folder's generated files)
"""
import base64
import copy
import json
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

# --- the base asset -------------------------------------------------------------------------

POSITIONS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
NORMALS = [(0, 0, 1)] * 4
UVS = [(0, 1), (1, 1), (1, 0), (0, 0)]
INDICES = [0, 1, 2, 0, 2, 3]


def png_rgba(width, height, pixels):
    """A minimal RGBA8 PNG (fixed zlib level, so the bytes never change)."""
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + bytes(pixels[y * width * 4:(y + 1) * width * 4]) for y in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


PNG = png_rgba(2, 2, [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255])


def f32(values):
    return b"".join(struct.pack("<" + "f" * len(v), *v) for v in values)


def pad4(data, fill=b"\x00"):
    return data + fill * (-len(data) % 4)


def base_views():
    """(bytes, target) per bufferView, in order: positions, normals, uvs, indices."""
    return [(f32(POSITIONS), 34962), (f32(NORMALS), 34962), (f32(UVS), 34962),
            (struct.pack("<6H", *INDICES), 34963)]


def pack(views):
    """Packs views into one buffer (4-byte aligned); returns (buffer bytes, bufferViews)."""
    data, out = b"", []
    for payload, target in views:
        data = pad4(data)
        view = {"buffer": 0, "byteOffset": len(data), "byteLength": len(payload)}
        if target:
            view["target"] = target
        out.append(view)
        data += payload
    return data, out


def data_uri(mime, data):
    return "data:" + mime + ";base64," + base64.b64encode(data).decode("ascii")


def base_asset(views=None):
    buffer, buffer_views = pack(views or base_views())
    return {
        "asset": {"version": "2.0", "generator": "tests/data/gltf-bad/make_corpus.py"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 10.0}]}},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [
            {"name": "root", "mesh": 0, "children": [1]},
            {"name": "lamp", "translation": [0, 2, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        ],
        "meshes": [{"name": "quad", "primitives": [
            {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],
        "materials": [{"name": "base", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987}],
        "images": [{"uri": data_uri("image/png", PNG)}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
        "bufferViews": buffer_views,
        "buffers": [{"byteLength": len(buffer), "uri": data_uri("application/octet-stream", buffer)}],
    }


def text(gltf):
    return json.dumps(gltf, indent=2) + "\n"


def glb(gltf, bin_data, magic=b"glTF"):
    """A .glb whose only buffer is the BIN chunk (buffers[0] loses its uri)."""
    gltf = copy.deepcopy(gltf)
    gltf["buffers"] = [{"byteLength": len(bin_data)}]
    js = pad4(json.dumps(gltf, separators=(",", ":")).encode("utf-8"), b" ")
    bn = pad4(bin_data)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bn), 0x004E4942) + bn
    return magic + struct.pack("<II", 2, 12 + len(body)) + body


def base_buffer():
    return pack(base_views())[0]


# --- the cases ------------------------------------------------------------------------------

CASES = []  # (file name, bytes, [expected substrings])


def case(name, expected):
    def register(build):
        data = build()
        CASES.append((name, data.encode("utf-8") if isinstance(data, str) else data, expected))
        return build
    return register


def edit(fn):
    g = base_asset()
    fn(g)
    return text(g)


@case("accessor-past-bufferview.gltf", ["/accessors/0: ", "runs past bufferView 0 (48 bytes)"])
def _():
    return edit(lambda g: g["accessors"][0].update(count=5))


@case("accessor-offset-past-bufferview.gltf", ["/accessors/1: ", "from byteOffset 4 runs past bufferView 1"])
def _():
    return edit(lambda g: g["accessors"][1].update(byteOffset=4))


@case("bufferview-past-buffer.gltf", ["/bufferViews/3: ", "runs past buffer 0 (140 bytes)"])
def _():
    return edit(lambda g: g["bufferViews"][3].update(byteLength=40))


@case("bufferview-buffer-out-of-range.gltf", ["/bufferViews/2/buffer: ", "buffer 4 does not exist"])
def _():
    return edit(lambda g: g["bufferViews"][2].update(buffer=4))


@case("bufferview-index-out-of-range.gltf", ["/accessors/1/bufferView: ", "bufferView 9 does not exist"])
def _():
    return edit(lambda g: g["accessors"][1].update(bufferView=9))


@case("index-bufferview-out-of-range.gltf", ["/accessors/3/bufferView: ", "bufferView 9 does not exist"])
def _():
    return edit(lambda g: g["accessors"][3].update(bufferView=9))


@case("indices-accessor-out-of-range.gltf", ["/meshes/0/primitives/0/indices: ", "accessor 8 does not exist"])
def _():
    return edit(lambda g: g["meshes"][0]["primitives"][0].update(indices=8))


@case("attribute-accessor-out-of-range.gltf", ["/meshes/0/primitives/0/attributes/NORMAL: ", "accessor 8 does not exist"])
def _():
    return edit(lambda g: g["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=8))


def external_buffer(g, uri):
    g["buffers"][0]["uri"] = uri


@case("buffer-missing-bin.gltf", ["/buffers/0/uri: ", "buffer file 'buffer-missing-bin.bin' not found"])
def _():
    return edit(lambda g: external_buffer(g, "buffer-missing-bin.bin"))


@case("buffer-short-bin.gltf", ["/buffers/0/byteLength: ", "buffer-short-bin.bin has 100 bytes but byteLength is 140"])
def _():
    return edit(lambda g: external_buffer(g, "buffer-short-bin.bin"))


# Shares the name stem with its .gltf so the test's "every file has an entry" check can skip it.
EXTRA_FILES = {"buffer-short-bin.bin": base_buffer()[:100]}


@case("buffer-short-datauri.gltf", ["/buffers/0/byteLength: ", "its data: URI holds 140 bytes but byteLength is 200"])
def _():
    return edit(lambda g: g["buffers"][0].update(byteLength=200))


@case("index-out-of-range.gltf", ["/meshes/0/primitives/0/indices: ", "index 7 is out of range for 4 vertices"])
def _():
    views = base_views()
    views[3] = (struct.pack("<6H", 0, 1, 7, 0, 2, 3), 34963)
    return text(base_asset(views))


@case("index-float.gltf", ["/meshes/0/primitives/0/indices: ", "indices must be SCALAR unsigned byte, short or int"])
def _():
    return edit(lambda g: g["accessors"][3].update(componentType=5126, count=3))


@case("position-nan.gltf", ["/meshes/0/primitives/0/attributes/POSITION: ", "non-finite"])
def _():
    views = base_views()
    views[0] = (f32([(0, 0, 0), (float("nan"), 0, 0), (1, 1, 0), (0, 1, 0)]), 34962)
    return text(base_asset(views))


@case("accessor-count-zero.gltf", ["/accessors/2/count: ", "count must be at least 1"])
def _():
    return edit(lambda g: g["accessors"][2].update(count=0))


@case("accessor-count-huge.gltf", ["/accessors/0/count: ", "count: 2147483648 elements, more than the limit accessor_elements"])
def _():
    return edit(lambda g: g["accessors"][0].update(count=2 ** 31))


@case("sparse-index-out-of-range.gltf", ["/accessors/0/sparse/indices: ", "sparse index 9 is outside the accessor's 4 elements"])
def _():
    views = base_views() + [(struct.pack("<H", 9), 0), (f32([(5, 5, 5)]), 0)]
    g = base_asset(views)
    g["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 4, "componentType": 5123},
                                   "values": {"bufferView": 5}}
    return text(g)


@case("material-out-of-range.gltf", ["/meshes/0/primitives/0/material: ", "material 5 does not exist"])
def _():
    return edit(lambda g: g["meshes"][0]["primitives"][0].update(material=5))


@case("texture-image-out-of-range.gltf", ["/textures/0/source: ", "image 3 does not exist"])
def _():
    return edit(lambda g: g["textures"][0].update(source=3))


@case("texture-sampler-out-of-range.gltf", ["/textures/0/sampler: ", "sampler 2 does not exist"])
def _():
    return edit(lambda g: g["textures"][0].update(sampler=2))


@case("node-child-out-of-range.gltf", ["/nodes/0/children/0: ", "node 7 does not exist"])
def _():
    return edit(lambda g: g["nodes"][0].update(children=[7]))


@case("node-two-parents.gltf", ["/nodes/2/children/0: ", "node 1 already has parent 0"])
def _():
    def fn(g):
        g["nodes"].append({"name": "second parent", "children": [1]})
        g["scenes"][0]["nodes"] = [0, 2]
    return edit(fn)


@case("node-cycle.gltf", ["/nodes/0: ", "node hierarchy has a cycle"])
def _():
    return edit(lambda g: g["nodes"][1].update(children=[0]))


@case("node-own-child.gltf", ["/nodes/1/children/0: ", "a node cannot be its own child"])
def _():
    return edit(lambda g: g["nodes"][1].update(children=[1]))


@case("scene-root-out-of-range.gltf", ["/scenes/0/nodes/1: ", "node 4 does not exist"])
def _():
    return edit(lambda g: g["scenes"][0].update(nodes=[0, 4]))


@case("scene-default-out-of-range.gltf", ["/scene: ", "scene 3 does not exist"])
def _():
    return edit(lambda g: g.update(scene=3))


@case("required-extension.gltf", ["/extensionsRequired/0: ", "required extension 'EXT_meshopt_compression' is not supported"])
def _():
    def fn(g):
        g["extensionsUsed"].append("EXT_meshopt_compression")
        g["extensionsRequired"] = ["EXT_meshopt_compression"]
    return edit(fn)


@case("image-missing-file.gltf", ["/images/0: ", "no-such-image.png", "not found"])
def _():
    return edit(lambda g: g["images"][0].update(uri="no-such-image.png"))


@case("image-bufferview-past-buffer.gltf", ["/bufferViews/4: ", "runs past buffer 0 (140 bytes)"])
def _():
    def fn(g):
        g["bufferViews"].append({"buffer": 0, "byteOffset": 0, "byteLength": 100000000})
        g["images"][0] = {"bufferView": 4, "mimeType": "image/png"}
    return edit(fn)


@case("image-bufferview-out-of-range.gltf", ["/images/0/bufferView: ", "bufferView 6 does not exist"])
def _():
    return edit(lambda g: g["images"].__setitem__(0, {"bufferView": 6, "mimeType": "image/png"}))


@case("material-texture-out-of-range.gltf", ["/materials/0/pbrMetallicRoughness/baseColorTexture/index: ", "texture 2 does not exist"])
def _():
    return edit(lambda g: g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(index=2))


@case("node-mesh-out-of-range.gltf", ["/nodes/0/mesh: ", "mesh 3 does not exist"])
def _():
    return edit(lambda g: g["nodes"][0].update(mesh=3))


@case("image-garbage.gltf", ["/images/0: ", "cannot read image"])
def _():
    # A PNG signature before the garbage: a recognised format that does not decode is refused,
    # while bytes of no known format are a warning (tests/data/gltf-corpus, ok-image-unknown-format).
    garbage = b"\x89PNG\r\n\x1a\n" + bytes((i * 37 + 11) % 256 for i in range(56))
    return edit(lambda g: g["images"][0].update(uri=data_uri("image/png", garbage)))


@case("wrong-extension.json", ["not a glTF file (expected .gltf or .glb)"])
def _():
    return text(base_asset())


@case("texcoord-count-mismatch.gltf", ["/meshes/0/primitives/0/attributes/TEXCOORD_0: ", "TEXCOORD_0 has 3 elements but POSITION has 4"])
def _():
    return edit(lambda g: g["accessors"][2].update(count=3))


@case("occlusion-texcoord1-missing.gltf", ["/meshes/0/primitives/0/material: ", "with TEXCOORD_1, which this primitive lacks"])
def _():
    return edit(lambda g: g["materials"][0].update(occlusionTexture={"index": 0, "texCoord": 1}))


@case("bytestride-not-multiple-of-4.gltf", ["/bufferViews/0/byteStride: ", "byteStride 14 must be a multiple of 4"])
def _():
    return edit(lambda g: g["bufferViews"][0].update(byteStride=14))


@case("light-out-of-range.gltf", ["/nodes/1/extensions/KHR_lights_punctual/light: ", "light 3 does not exist"])
def _():
    return edit(lambda g: g["nodes"][1]["extensions"]["KHR_lights_punctual"].update(light=3))


def syntax_error():
    """The base text with the comma after "version" removed; returns (text, line, column)."""
    good = text(base_asset())
    marker = '"version": "2.0",'
    at = good.index(marker) + len(marker) - 1
    bad = good[:at] + good[at + 1:]
    nxt = bad.index('"generator"')  # the unexpected token
    line = bad.count("\n", 0, nxt) + 1
    column = nxt - (bad.rfind("\n", 0, nxt) + 1) + 1
    return bad, line, column


_SYNTAX = syntax_error()


@case("json-syntax-error.gltf", ["json-syntax-error.gltf:%d:%d: JSON syntax error" % _SYNTAX[1:]])
def _():
    return _SYNTAX[0]


def with_height_extension(g, **params):
    g["materials"][0]["extensions"] = {"ECLAT_materials_height": dict(heightTexture={"index": 0}, **params)}
    g.setdefault("extensionsUsed", []).append("ECLAT_materials_height")


# Our extension's parameters are checked as a scene file's heightScale is (material_params).
@case("height-extension-scale-string.gltf",
      ["/materials/0/extensions/ECLAT_materials_height/scale: ", "expected a number, found string"])
def _():
    return edit(lambda g: with_height_extension(g, scale="x"))


@case("height-extras-scale-out-of-range.gltf", ["/materials/0/extras/height_scale: ", "out of range"])
def _():
    # Checked before the height texture is read: the file need not exist for the error.
    return edit(lambda g: g["materials"][0].update(extras={"height_texture": "not-read.png", "height_scale": 5000}))


@case("extras-deeply-nested.gltf", ["nested too deeply"])
def _():
    # A megabyte of '[' is valid JSON to a streaming parser but overflows recursive converters.
    depth = 100000
    good = text(base_asset())
    marker = '"name": "root",'
    return good.replace(marker, marker + ' "extras": ' + "[" * depth + "]" * depth + ",", 1)


BASE_GLB = glb(base_asset(), base_buffer())


@case("glb-truncated.glb", ["glb-truncated.glb: ", "truncated: the header says %d bytes but the file has %d" % (len(BASE_GLB), len(BASE_GLB) - 40)])
def _():
    return BASE_GLB[:-40]


@case("glb-bad-magic.glb", ["glb-bad-magic.glb: ", "not a binary glTF (the file does not start with 'glTF')"])
def _():
    return b"GLTF" + BASE_GLB[4:]


@case("glb-version-1.glb", ["glb-version-1.glb: ", "GLB version 1 is not supported (only 2)"])
def _():
    return BASE_GLB[:4] + struct.pack("<I", 1) + BASE_GLB[8:]


@case("glb-json-garbage.glb", ["glb-json-garbage.glb:1:1: ", "JSON syntax error"])
def _():
    js_len = struct.unpack_from("<I", BASE_GLB, 12)[0]
    garbage = bytes(0x80 + (i * 13) % 0x40 for i in range(js_len))
    return BASE_GLB[:20] + garbage + BASE_GLB[20 + js_len:]


@case("glb-bin-short.glb", ["/buffers/0/byteLength: ", "byteLength 400 is larger than the BIN chunk (140 bytes)"])
def _():
    g = base_asset()
    data = glb(g, base_buffer())
    js_len = struct.unpack_from("<I", data, 12)[0]
    js = data[20:20 + js_len].decode("utf-8")
    js = pad4(js.rstrip(" ").replace('"buffers":[{"byteLength":140}]', '"buffers":[{"byteLength":400}]').encode(), b" ")
    assert len(js) == js_len
    return data[:20] + js + data[20 + js_len:]


@case("glb-accessor-past-bufferview.glb", ["/accessors/0: ", "runs past bufferView 0 (48 bytes)"])
def _():
    g = base_asset()
    g["accessors"][0]["count"] = 5
    return glb(g, base_buffer())


# --- animation data ---------------------------------------------------------------------------

def animated(times=(0.0, 1.0), values=((0, 0, 0), (1, 0, 0)), interpolation=None, path="translation", node=0,
             tweak=None):
    """The base asset with one clip: a sampler (accessors 4 = times, 5 = values) on one channel."""
    views = base_views() + [(f32([(t,) for t in times]), 0), (f32(values), 0)]
    g = base_asset(views)
    g["accessors"] += [
        {"bufferView": 4, "componentType": 5126, "count": len(times), "type": "SCALAR"},
        {"bufferView": 5, "componentType": 5126, "count": len(values),
         "type": {1: "SCALAR", 3: "VEC3", 4: "VEC4"}[len(values[0])]},
    ]
    sampler = {"input": 4, "output": 5}
    if interpolation:
        sampler["interpolation"] = interpolation
    g["animations"] = [{"name": "clip", "samplers": [sampler], "channels": [{"sampler": 0, "target": {"node": node, "path": path}}]}]
    if tweak:
        tweak(g)
    return text(g)


@case("animation-input-not-increasing.gltf", ["/animations/0/samplers/0/input: ", "key times must increase strictly: key 2"])
def _():
    return animated(times=(0.0, 1.0, 1.0), values=((0, 0, 0), (1, 0, 0), (2, 0, 0)))


@case("animation-input-negative.gltf", ["/animations/0/samplers/0/input: ", "key time 0 is -1", "must be finite and >= 0"])
def _():
    return animated(times=(-1.0, 1.0))


@case("animation-linear-count-mismatch.gltf", ["/animations/0/samplers/0/output: ", "has 2 elements but 3 keys", "need 3"])
def _():
    return animated(times=(0.0, 1.0, 2.0))


@case("animation-cubicspline-count-mismatch.gltf",
      ["/animations/0/samplers/0/output: ", "CUBICSPLINE (in-tangent, value, out-tangent)", "need 6"])
def _():
    return animated(interpolation="CUBICSPLINE")


@case("animation-interpolation-unknown.gltf", ["/animations/0/samplers/0/interpolation: ", "unknown interpolation 'SMOOTH'"])
def _():
    return animated(interpolation="SMOOTH")


@case("animation-node-out-of-range.gltf", ["/animations/0/channels/0/target/node: ", "node 7 does not exist"])
def _():
    return animated(node=7)


@case("animation-sampler-out-of-range.gltf", ["/animations/0/channels/0/sampler: ", "sampler 3 does not exist"])
def _():
    return animated(tweak=lambda g: g["animations"][0]["channels"][0].update(sampler=3))


@case("animation-rotation-not-vec4.gltf", ["/animations/0/samplers/0/output: ", "values must be VEC4"])
def _():
    return animated(path="rotation")


@case("animation-weights-without-targets.gltf", ["/animations/0/channels/0/target/node: ", "has no morph targets"])
def _():
    return animated(values=((0,), (1,)), path="weights")


@case("animation-target-twice.gltf", ["/animations/0/channels/1/target: ", "animated by two channels"])
def _():
    return animated(tweak=lambda g: g["animations"][0]["channels"].append(
        {"sampler": 0, "target": {"node": 0, "path": "translation"}}))


@case("skin-joint-node-out-of-range.gltf", ["/skins/0/joints/0: ", "node 9 does not exist"])
def _():
    return edit(lambda g: (g.update(skins=[{"joints": [9]}]), g["nodes"][0].update(skin=0)))


@case("skin-joint-index-past-skin.gltf", ["/nodes/0/skin: ", "names joint 3 but skin 0 has 1 joints"])
def _():
    views = base_views() + [(struct.pack("<16B", *([3, 0, 0, 0] * 4)), 0), (f32([(1, 0, 0, 0)] * 4), 0)]
    g = base_asset(views)
    g["accessors"] += [{"bufferView": 4, "componentType": 5121, "count": 4, "type": "VEC4"},
                       {"bufferView": 5, "componentType": 5126, "count": 4, "type": "VEC4"}]
    g["meshes"][0]["primitives"][0]["attributes"].update(JOINTS_0=4, WEIGHTS_0=5)
    g["nodes"][0]["skin"] = 0
    g["skins"] = [{"joints": [1]}]
    return text(g)


@case("morph-target-count-mismatch.gltf", ["/meshes/0/primitives/0/targets/0/POSITION: ", "has 1 elements but POSITION has 4"])
def _():
    views = base_views() + [(f32([(0, 0, 1)]), 0)]
    g = base_asset(views)
    g["accessors"].append({"bufferView": 4, "componentType": 5126, "count": 1, "type": "VEC3"})
    g["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 4}]
    return text(g)


# --- writing --------------------------------------------------------------------------------

GENERATED = {"base.gltf": text(base_asset()).encode("utf-8"), "base.glb": BASE_GLB, **EXTRA_FILES}


def main():
    keep = {"make_corpus.py"}
    for name in sorted(os.listdir(HERE)):
        if name not in keep and os.path.isfile(os.path.join(HERE, name)):
            os.remove(os.path.join(HERE, name))
    files = dict(GENERATED)
    for name, data, _ in CASES:
        assert name not in files, name
        files[name] = data
    for name, data in files.items():
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    with open(os.path.join(HERE, "expected.tsv"), "w", encoding="utf-8", newline="\n") as f:
        f.write("# file\tsubstrings the error must contain (the JSON pointer first, then a key phrase)\n")
        f.write("# generated by make_corpus.py; edit that, not this\n")
        for name, _, expected in CASES:
            assert all("\t" not in e and "\n" not in e for e in expected)
            f.write(name + "\t" + "\t".join(expected) + "\n")
    print("wrote %d cases and %d support files to %s" % (len(CASES), len(GENERATED), HERE))


if __name__ == "__main__":
    main()
