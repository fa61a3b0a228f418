#!/usr/bin/env python3
"""A field of rocks with a hierarchy, for the scale benchmarks (bench/scale_bench.cpp).

Writes, under --out:
  rocks/rock0.gltf .. rockN.gltf  one rock each: a jittered icosphere (smooth normals) and its
                                  own material, buffers embedded as data URIs;
  rocks.json                      a scene: a sun, a camera over the field, and --groups group
                                  entities on a grid, each with --per-group rock children placed
                                  by "gltf" (the glTF is read once, so every rock of one kind
                                  shares its mesh and material: what automatic instancing merges).

Deterministic for given arguments (seeded). Every rock's world matrix is its group's times its
own, so the hierarchy matters. 100 groups x 1000 rocks (the default) is about 16 MB of JSON:
generate it, don't commit it.

  python3 bench/scenes/gen_rocks.py --out build/bench-scenes --groups 100 --per-group 1000
"""
import argparse
import base64
import json
import math
import os
import random
import struct


def icosphere(subdivisions):
    t = (1.0 + 5.0 ** 0.5) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
             (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
             (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        cache = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = [(verts[a][i] + verts[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in m))
                verts.append(tuple(x / n for x in m))
                cache[key] = len(verts) - 1
            return cache[key]

        new_faces = []
        for a, b, c in faces:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    return verts, faces


def rock_mesh(seed):
    rng = random.Random(seed)
    verts, faces = icosphere(2)
    squash = (rng.uniform(0.8, 1.3), rng.uniform(0.45, 0.8), rng.uniform(0.8, 1.2))
    bumps = [(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.08, 0.2)) for _ in range(6)]
    positions = []
    for v in verts:
        r = 1.0 + sum(a * math.sin(3.0 * (v[0] * x + v[1] * y + v[2] * z) + seed) for x, y, z, a in bumps)
        positions.append(tuple(0.5 * r * v[i] * squash[i] for i in range(3)))
    normals = [[0.0, 0.0, 0.0] for _ in positions]
    for a, b, c in faces:
        pa, pb, pc = positions[a], positions[b], positions[c]
        u = [pb[i] - pa[i] for i in range(3)]
        w = [pc[i] - pa[i] for i in range(3)]
        n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        for k in (a, b, c):
            for i in range(3):
                normals[k][i] += n[i]
    normals = [tuple(x / math.sqrt(sum(y * y for y in n)) for x in n) for n in normals]
    return positions, normals, faces


def rock_gltf(seed, color):
    positions, normals, faces = rock_mesh(seed)
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    nrm = b"".join(struct.pack("<3f", *n) for n in normals)
    idx = b"".join(struct.pack("<3H", *f) for f in faces)
    blob = pos + nrm + idx
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    return {
        "asset": {"version": "2.0", "generator": "eclat bench/scenes/gen_rocks.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "rock", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "stone", "pbrMetallicRoughness": {"baseColorFactor": color + [1.0], "metallicFactor": 0.0,
                                                                   "roughnessFactor": 0.9}}],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode("ascii")}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nrm), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos) + len(nrm), "byteLength": len(idx), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3", "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5123, "count": 3 * len(faces), "type": "SCALAR"}],
    }


def r3(v):
    return [round(x, 4) for x in v]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="directory to write rocks.json and rocks/ into")
    ap.add_argument("--groups", type=int, default=100)
    ap.add_argument("--per-group", type=int, default=1000)
    ap.add_argument("--kinds", type=int, default=4, help="rock meshes (each its own glTF and material)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    if args.groups < 1 or args.per_group < 1 or not 1 <= args.kinds <= 16:
        ap.error("--groups and --per-group must be >= 1, --kinds 1..16")

    os.makedirs(os.path.join(args.out, "rocks"), exist_ok=True)
    colors = [[0.45, 0.42, 0.38], [0.55, 0.5, 0.44], [0.38, 0.36, 0.35], [0.5, 0.44, 0.36]]
    for k in range(args.kinds):
        path = os.path.join(args.out, "rocks", f"rock{k}.gltf")
        with open(path, "w") as f:
            json.dump(rock_gltf(100 + k, colors[k % len(colors)]), f)

    rng = random.Random(args.seed)
    side = math.ceil(math.sqrt(args.groups))
    spacing = 12.0
    extent = side * spacing
    # Rocks per group scatter over a square whose area grows with their number (about 10 m² per
    # 100 rocks), so density stays plausible whatever --per-group is.
    half = max(2.0, 0.5 * math.sqrt(args.per_group * 0.1))
    groups = []
    for g in range(args.groups):
        gx, gz = g % side, g // side
        children = []
        for _ in range(args.per_group):
            children.append({
                "gltf": f"rocks/rock{rng.randrange(args.kinds)}.gltf",
                "transform": {"translation": r3([rng.uniform(-half, half), 0.0, rng.uniform(-half, half)]),
                              "rotationEuler": r3([rng.uniform(-10, 10), rng.uniform(0, 360), rng.uniform(-10, 10)]),
                              "scale": round(rng.uniform(0.3, 1.0), 3)}})
        groups.append({"name": f"group-{g}",
                       "transform": {"translation": r3([(gx - side / 2 + 0.5) * spacing, 0.0, (gz - side / 2 + 0.5) * spacing]),
                                     "rotationEuler": [0, round(rng.uniform(0, 360), 2), 0]},
                       "children": children})
    scene = {
        "description": f"gen_rocks.py: {args.groups} groups x {args.per_group} rocks of {args.kinds} kinds",
        # Low over one edge, looking across the field: part of it is behind or beside the camera.
        "camera": {"position": r3([0.0, 0.35 * extent, -0.45 * extent]), "target": r3([0.0, 0.0, 0.1 * extent]), "fovY": 50,
                   "near": 0.5, "far": 2.0 * extent},
        "entities": [{"name": "sun", "light": {"type": "directional", "direction": [-0.4, -0.8, 0.45], "intensity": 1.0}}]
        + groups,
    }
    with open(os.path.join(args.out, "rocks.json"), "w") as f:
        json.dump(scene, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
