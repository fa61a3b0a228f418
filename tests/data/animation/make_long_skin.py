#!/usr/bin/env python3
"""Writes tests/data/animation/long_skin.gltf: one skin of 300 joints (issue 11 item 3: at least 256).

A ribbon along +x, 1 unit a segment and 0.5 wide, in the z = 0 plane, with NORMALs +z. Its
skeleton is a chain: joint 0 at the origin, joint k the child of joint k - 1 translated by
(1, 0, 0). Each inverse bind matrix is the inverse of its joint's rest world matrix, a translation
by (-k, 0, 0), so the rest pose is the ribbon as stored. One clip, "curl", rotates every joint by
the same LINEAR rotation from identity (t = 0 s) to CURL_DEGREES about CURL_AXIS (t = 1 s): the
chain curls into a helix, and joint k's world rotation is R^(k+1). tests/render/deform_test.cpp
(Skinning.LongChain*) uses these constants to build the joint matrices by hand.

Eight influences per vertex, JOINTS_0 and JOINTS_1 both unsigned short (indices past 255): the
vertices at x = i weight joints i-4 .. i+3 (clamped to the chain) by 1, 2, 3, 4, 4, 3, 2, 1 / 20,
so every influence moves the vertex and a shader reading only JOINTS_0 or clamping indices at 255
is caught.

Run: python3 tests/data/animation/make_long_skin.py   (rewrites long_skin.gltf beside it)
"""
import math
import os

from make_assets import Buffer

HERE = os.path.dirname(os.path.abspath(__file__))
JOINTS = 300
HALF_WIDTH = 0.25
CURL_DEGREES = 1.2
CURL_AXIS = (0.2, 0.1, 1.0)  # normalised below
INFLUENCE = (1, 2, 3, 4, 4, 3, 2, 1)


def long_skin():
    b = Buffer()
    positions, normals, joints0, joints1, weights0, weights1 = [], [], [], [], [], []
    for i in range(JOINTS + 1):  # vertex pairs at x = 0 .. JOINTS
        js = [min(max(i - 4 + m, 0), JOINTS - 1) for m in range(8)]
        ws = [w / sum(INFLUENCE) for w in INFLUENCE]
        for y in (-HALF_WIDTH, HALF_WIDTH):
            positions.append((float(i), y, 0.0))
            normals.append((0.0, 0.0, 1.0))
            joints0.append(tuple(js[:4]))
            joints1.append(tuple(js[4:]))
            weights0.append(tuple(ws[:4]))
            weights1.append(tuple(ws[4:]))
    indices = []
    for i in range(JOINTS):
        a, c = 2 * i, 2 * i + 2  # (x = i, -w), (x = i + 1, -w); +1 is the +w vertex
        indices += [a, c, c + 1, a, c + 1, a + 1]
    pos = b.floats(positions, "VEC3")
    nor = b.floats(normals, "VEC3")
    idx = b.add("H", indices, "SCALAR", 5123, len(indices))
    j0 = b.add("HHHH", joints0, "VEC4", 5123, len(joints0))
    j1 = b.add("HHHH", joints1, "VEC4", 5123, len(joints1))
    w0 = b.floats(weights0, "VEC4")
    w1 = b.floats(weights1, "VEC4")
    ibm = b.floats([[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -float(k), 0, 0, 1] for k in range(JOINTS)], "MAT4")
    n = math.sqrt(sum(c * c for c in CURL_AXIS))
    half = math.radians(CURL_DEGREES) / 2
    curl = tuple(c / n * math.sin(half) for c in CURL_AXIS) + (math.cos(half),)
    times = b.floats([0.0, 1.0], "SCALAR")
    rotations = b.floats([(0.0, 0.0, 0.0, 1.0), curl], "VEC4")
    # node 0: the skinned ribbon (its own transform does not move the skin, glTF "Skins");
    # nodes 1 .. JOINTS: the chain
    nodes = [{"name": "ribbon", "mesh": 0, "skin": 0, "translation": [0.0, 0.0, 5.0]}]
    for k in range(JOINTS):
        node = {"name": "joint %d" % k}
        if k > 0:
            node["translation"] = [1.0, 0.0, 0.0]
        if k + 1 < JOINTS:
            node["children"] = [k + 2]
        nodes.append(node)
    gltf = {
        "asset": {"version": "2.0", "generator": "tests/data/animation/make_long_skin.py"},
        "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": nodes,
        "meshes": [{"name": "ribbon", "primitives": [{"attributes": {"POSITION": pos, "NORMAL": nor, "JOINTS_0": j0, "JOINTS_1": j1,
                                                                    "WEIGHTS_0": w0, "WEIGHTS_1": w1}, "indices": idx}]}],
        "skins": [{"name": "chain", "joints": list(range(1, JOINTS + 1)), "skeleton": 1, "inverseBindMatrices": ibm}],
        "animations": [{"name": "curl",
                        "samplers": [{"input": times, "output": rotations} for _ in range(JOINTS)],
                        "channels": [{"sampler": k, "target": {"node": k + 1, "path": "rotation"}} for k in range(JOINTS)]}],
    }
    return b.finish(gltf)


def main():
    path = os.path.join(HERE, "long_skin.gltf")
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(long_skin())
    print("wrote", path)


if __name__ == "__main__":
    main()
