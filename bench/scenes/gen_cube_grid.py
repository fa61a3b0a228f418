#!/usr/bin/env python3
"""A grid of `shape` cubes, for the shared-shape benchmarks (bench/scale_bench.cpp, issue 15).

Writes --out/cubes.json: --side x --side entities {"mesh": {"shape": "cube", "size": 0.6}},
one material, a sun and a camera over the grid. Every cube names the same shape with the same
parameters, so the loader gives them one shared mesh (SceneLoadOptions::share_shapes) and
automatic instancing draws them in one call. 200 x 200 (the default) is 40,000 cubes, ~5 MB:
generate it, don't commit it.

  python3 bench/scenes/gen_cube_grid.py --out build/bench-scenes/cubes-40k --side 200
"""
import argparse
import json
import os


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--side", type=int, default=200)
    args = parser.parse_args()
    spacing = 1.0
    half = 0.5 * spacing * (args.side - 1)
    entities = [{"light": {"type": "directional", "direction": [-0.4, -1.0, -0.3]}}]
    for i in range(args.side * args.side):
        x, z = i % args.side, i // args.side
        entities.append({"mesh": {"shape": "cube", "size": 0.6}, "material": "clay",
                         "transform": {"translation": [round(x * spacing - half, 3), 0, round(z * spacing - half, 3)],
                                       "rotationEuler": [0, (i * 37) % 360, 0]}})
    scene = {
        "description": f"{args.side} x {args.side} shape cubes sharing one mesh (bench/scenes/gen_cube_grid.py)",
        "camera": {"position": [0, 0.6 * args.side, 0.9 * args.side], "target": [0, 0, 0], "fovY": 50, "near": 0.5,
                   "far": 3.0 * args.side},
        "ambient": {"color": [1, 1, 1], "intensity": 0.3},
        "materials": {"clay": {"baseColor": [0.7, 0.5, 0.4, 1]}},
        "entities": entities,
    }
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "cubes.json"), "w") as f:
        json.dump(scene, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
