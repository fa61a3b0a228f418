#!/usr/bin/env python3
"""Writes the small animated glTF assets of tests/data/animation deterministically.

The Khronos samples' samplers are all LINEAR; these cover what they do not, each with values
chosen so the test can work out the spec's formulas by hand (tests/unit/animation_test.cpp):

  interpolation.gltf  one node "mover" (a triangle with one morph target, POSITION and NORMAL
                      deltas) and three clips:
                      "step"   translation STEP      keys 0, 1, 2 s
                      "cubic"  translation and morph weights CUBICSPLINE (in-tangent, value,
                               out-tangent per key), keys 0, 2 s / 0, 1 s
                      "turn"   rotation LINEAR (slerp) from identity to 90 degrees about +Y,
                               and scale STEP
  eight_influences.gltf  a skin of eight joints and one vertex per quad corner weighted on all
                      eight (JOINTS_0 unsigned byte, JOINTS_1 unsigned short; weights summing
                      to 0.8, so the loader must normalise them)

Run: python3 tests/data/animation/make_assets.py   (rewrites the .gltf files beside it)
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


class Buffer:
    def __init__(self):
        self.data = b""
        self.views = []
        self.accessors = []

    def add(self, fmt, values, type_, component, count, **extra):
        while len(self.data) % 4:
            self.data += b"\x00"
        payload = b"".join(struct.pack("<" + fmt, *v) if isinstance(v, (list, tuple)) else struct.pack("<" + fmt, v)
                           for v in values)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)})
        self.data += payload
        acc = {"bufferView": len(self.views) - 1, "componentType": component, "count": count, "type": type_}
        acc.update(extra)
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def floats(self, values, type_):
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[type_]
        flat = [v if isinstance(v, (list, tuple)) else [v] for v in values]
        assert all(len(v) == width for v in flat)
        extra = {}
        if type_ in ("SCALAR", "VEC3") and width <= 3:
            extra = {"min": [min(v[i] for v in flat) for i in range(width)],
                     "max": [max(v[i] for v in flat) for i in range(width)]}
        return self.add("f" * width, flat, type_, 5126, len(flat), **extra)

    def finish(self, gltf):
        gltf["accessors"] = self.accessors
        gltf["bufferViews"] = self.views
        gltf["buffers"] = [{"byteLength": len(self.data),
                            "uri": "data:application/octet-stream;base64," + base64.b64encode(self.data).decode()}]
        return json.dumps(gltf, indent=1) + "\n"


def interpolation():
    b = Buffer()
    pos = b.floats([(0, 0, 0), (1, 0, 0), (0, 1, 0)], "VEC3")
    nor = b.floats([(0, 0, 1)] * 3, "VEC3")
    delta = b.floats([(0, 0, 1), (0, 0, 2), (0, 0, 3)], "VEC3")
    normal_delta = b.floats([(1, 0, 0), (0, 1, 0), (1, 1, 0)], "VEC3")
    step_t = b.floats([0.0, 1.0, 2.0], "SCALAR")
    step_v = b.floats([(0, 0, 0), (1, 2, 3), (4, 5, 6)], "VEC3")
    cubic_t = b.floats([0.0, 2.0], "SCALAR")
    # per key: in-tangent, value, out-tangent
    cubic_v = b.floats([(9, 9, 9), (0, 0, 0), (1, 0, -1),
                        (0.5, 2, 0), (2, 1, 0), (7, 7, 7)], "VEC3")
    weight_t = b.floats([0.0, 1.0], "SCALAR")
    weight_v = b.floats([0.0, 0.0, 2.0, 0.5, 1.0, 0.0], "SCALAR")  # (a0, v0, b0), (a1, v1, b1)
    turn_t = b.floats([0.0, 1.0], "SCALAR")
    s = math.sqrt(0.5)
    turn_v = b.floats([(0, 0, 0, 1), (0, s, 0, s)], "VEC4")
    scale_v = b.floats([(1, 1, 1), (2, 3, 4)], "VEC3")
    gltf = {
        "asset": {"version": "2.0", "generator": "tests/data/animation/make_assets.py"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "mover", "mesh": 0, "translation": [0.5, 0.25, 0.125]}],
        "meshes": [{"name": "triangle", "weights": [0.25],
                    "primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor}, "targets": [{"POSITION": delta, "NORMAL": normal_delta}]}]}],
        "animations": [
            {"name": "step", "samplers": [{"input": step_t, "output": step_v, "interpolation": "STEP"}],
             "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]},
            {"name": "cubic", "samplers": [{"input": cubic_t, "output": cubic_v, "interpolation": "CUBICSPLINE"},
                                           {"input": weight_t, "output": weight_v, "interpolation": "CUBICSPLINE"}],
             "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                          {"sampler": 1, "target": {"node": 0, "path": "weights"}}]},
            {"name": "turn", "samplers": [{"input": turn_t, "output": turn_v},
                                          {"input": turn_t, "output": scale_v, "interpolation": "STEP"}],
             "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                          {"sampler": 1, "target": {"node": 0, "path": "scale"}}]},
        ],
    }
    return b.finish(gltf)


def eight_influences():
    b = Buffer()
    pos = b.floats([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], "VEC3")
    nor = b.floats([(0, 0, 1)] * 4, "VEC3")
    idx = b.add("H", [0, 1, 2, 0, 2, 3], "SCALAR", 5123, 6)
    j0 = b.add("BBBB", [(0, 1, 2, 3)] * 4, "VEC4", 5121, 4)
    j1 = b.add("HHHH", [(4, 5, 6, 7)] * 4, "VEC4", 5123, 4)
    # every vertex: 0.1 on each of the eight joints (sum 0.8: normalised to 0.125 each)
    w0 = b.floats([(0.1, 0.1, 0.1, 0.1)] * 4, "VEC4")
    w1 = b.floats([(0.1, 0.1, 0.1, 0.1)] * 4, "VEC4")
    identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    ibm = b.floats([identity] * 8, "MAT4")
    # joint k sits at (k, 0, 0) with identity bind: it moves its vertices by +k along x
    joints = [{"name": "joint %d" % k, "translation": [float(k), 0.0, 0.0]} for k in range(8)]
    gltf = {
        "asset": {"version": "2.0", "generator": "tests/data/animation/make_assets.py"},
        "scene": 0, "scenes": [{"nodes": [0] + list(range(1, 9))}],
        "nodes": [{"name": "skinned", "mesh": 0, "skin": 0, "translation": [100, 100, 100]}] + joints,
        "meshes": [{"primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor, "JOINTS_0": j0, "JOINTS_1": j1,
                                                   "WEIGHTS_0": w0, "WEIGHTS_1": w1}, "indices": idx}]}],
        "skins": [{"joints": list(range(1, 9)), "inverseBindMatrices": ibm}],
    }
    return b.finish(gltf)


def main():
    for name, text in (("interpolation.gltf", interpolation()), ("eight_influences.gltf", eight_influences())):
        with open(os.path.join(HERE, name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    print("wrote interpolation.gltf and eight_influences.gltf to", HERE)


if __name__ == "__main__":
    main()
