#!/usr/bin/env python3
"""Writes the glTF assets of the "every path with animated meshes" render tests (issue 11 item 5).

tests/render/animated_paths_test.cpp restates the constants below that it needs (namespaces `arm`
and `slider`, the copies' placements, the flap's shear in its displacement test) and works out the
poses by hand from them.

  posed_casters.gltf  two animated meshes that move far over the clip "pose" (LINEAR, 0..1 s):
      "arm"   a skinned open tube (radius ARM_RADIUS, SEGMENTS around, rings every 0.5 along +x,
              smooth normals +y/+z around the axis, UV = (along / 2, around)); skeleton "shoulder"
              at SHOULDER (world) with child "elbow" 1 unit along +x; rings 0, 1 on the shoulder,
              ring 2 half-and-half, rings 3, 4 on the elbow (JOINTS_0 unsigned byte). The clip
              turns the shoulder from identity to +90 degrees about +z and the elbow to -90
              degrees, so at 1 s the upper arm points along +y and the forearm along +x again.
              The "arm" node itself has no transform (the skin ignores it, and instancing below
              multiplies in its space).
      "flap"  a morphed plate (FLAP_COLUMNS x FLAP_ROWS vertices over FLAP_LO..FLAP_HI at
              z = FLAP_Z, normal +z, no transform); one target whose POSITION delta at x is
              (x - FLAP_LO.x) * FLAP_SHEAR and NORMAL delta FLAP_NORMAL_DELTA (the sheared plate's
              normal, unnormalised, is exactly +z + w * that); the clip's weights go 0 -> 1.
  instanced_casters.gltf  the same two nodes with EXT_mesh_gpu_instancing (CASTER_INSTANCES:
      translation + rotation about +z per instance): a skinned and a morphed mesh, instanced.
  slider.gltf  one cube (edge SLIDER_EDGE, flat normals) on node "slider", animated by the clip
      "slide" (LINEAR, 0..2 s): translation SLIDE_FROM -> SLIDE_TO, rotation identity -> 90
      degrees about +z. Nothing but its transform moves: automatic instancing may merge copies.
  instanced_slider.gltf  the slider node with EXT_mesh_gpu_instancing (SLIDER_INSTANCES:
      translation, rotation about +z and scale per instance).

And scene files placing them (fixed camera looking down -z, a sun, ambient; no shadows):
  slider_copies.json     SLIDER_COPIES: four placements of slider.gltf, each at its own root
                         translation and its own "animation" time (automatic instancing merges them)
  caster_copies.json     CASTER_COPIES: three placements of posed_casters.gltf, likewise (skinned
                         and morphed: never merged)
  instanced_casters.json           instanced_casters.gltf at CASTERS_TIME
  instanced_casters_expected.json  posed_casters.gltf placed once per CASTER_INSTANCES entry, its
                         root transform the instance's, at CASTERS_TIME: what the instanced file
                         must draw (the instance matrix applies in the skinned entity's space, which
                         here is the file's root space: the "arm" and "flap" nodes have no transform)

Run: python3 tests/data/animation/make_posed_assets.py   (rewrites the .gltf and .json files beside it)
"""
import json
import math
import os

from make_assets import Buffer

HERE = os.path.dirname(os.path.abspath(__file__))

ARM_RADIUS = 0.15
SEGMENTS = 16
RINGS = 5  # at 0, 0.5, 1, 1.5, 2 along the arm
SHOULDER = (-1.2, -0.6, 1.0)
FLAP_LO = (0.6, 0.6)
FLAP_HI = (1.6, 1.0)
FLAP_Z = 0.8
FLAP_COLUMNS, FLAP_ROWS = 5, 3
FLAP_SHEAR = (0.0, -1.0, 0.4)
FLAP_NORMAL_DELTA = (-0.4, 0.0, 0.0)
# (translation, degrees about +z) per instance
CASTER_INSTANCES = [((0.0, 0.0, 0.0), 0.0), ((3.0, 0.5, 0.0), 20.0)]

SLIDER_EDGE = 0.6
SLIDE_FROM = (-1.0, 0.0, 0.0)
SLIDE_TO = (1.0, 0.5, 0.0)
# (translation, degrees about +z, scale) per instance
SLIDER_INSTANCES = [((0.0, 0.0, 0.0), 0.0, (1.0, 1.0, 1.0)),
                    ((0.0, 1.0, 0.0), 30.0, (0.5, 0.5, 0.5)),
                    ((0.5, -1.0, 0.2), -45.0, (1.0, 2.0, 1.0))]


# (root translation, clip time) per placement; times stay below the clip's end, which a looping
# clip wraps to 0 (docs/gltf.md)
SLIDER_COPIES = [((-1.0, -2.4, 0.0), 0.2), ((0.0, -0.8, 0.0), 0.8), ((-0.5, 0.8, 0.0), 1.4), ((0.5, 2.4, 0.0), 1.9)]
CASTER_COPIES = [((-2.2, 1.6, 0.0), 0.2), ((2.0, 1.6, 0.0), 0.6), ((0.0, -1.6, 0.0), 0.95)]
CASTERS_TIME = 0.6


def z_rotation(degrees):
    h = math.radians(degrees) / 2
    return (0.0, 0.0, math.sin(h), math.cos(h))


def asset(generator_note):
    return {"version": "2.0", "generator": "tests/data/animation/make_posed_assets.py (" + generator_note + ")"}


def instancing(b, instances):
    translations = b.floats([i[0] for i in instances], "VEC3")
    rotations = b.floats([z_rotation(i[1]) for i in instances], "VEC4")
    attributes = {"TRANSLATION": translations, "ROTATION": rotations}
    if len(instances[0]) > 2:
        attributes["SCALE"] = b.floats([i[2] for i in instances], "VEC3")
    return {"EXT_mesh_gpu_instancing": {"attributes": attributes}}


def casters(instanced):
    b = Buffer()
    # the arm: rings along +x from the shoulder, SEGMENTS vertices around each
    pos, nor, uv, joints, weights = [], [], [], [], []
    # (joints, weights) per ring; an unused influence names joint 0 (the validator wants zero there)
    ring_skin = [((0, 0), (1.0, 0.0)), ((0, 0), (1.0, 0.0)), ((0, 1), (0.5, 0.5)), ((1, 0), (1.0, 0.0)), ((1, 0), (1.0, 0.0))]
    for r in range(RINGS):
        for s in range(SEGMENTS):
            a = 2 * math.pi * s / SEGMENTS
            pos.append((SHOULDER[0] + 0.5 * r, SHOULDER[1] + ARM_RADIUS * math.cos(a), SHOULDER[2] + ARM_RADIUS * math.sin(a)))
            nor.append((0.0, math.cos(a), math.sin(a)))
            uv.append((0.5 * r / 2, s / SEGMENTS))
            joints.append(ring_skin[r][0] + (0, 0))
            weights.append(ring_skin[r][1] + (0.0, 0.0))
    idx = []
    for r in range(RINGS - 1):
        for s in range(SEGMENTS):
            p = lambda rr, ss: rr * SEGMENTS + ss % SEGMENTS
            # counter-clockwise seen from outside the tube
            idx += [p(r, s), p(r, s + 1), p(r + 1, s + 1), p(r, s), p(r + 1, s + 1), p(r + 1, s)]
    arm_pos, arm_nor, arm_uv = b.floats(pos, "VEC3"), b.floats(nor, "VEC3"), b.floats(uv, "VEC2")
    arm_j = b.add("BBBB", joints, "VEC4", 5121, len(joints))
    arm_w = b.floats(weights, "VEC4")
    arm_idx = b.add("H", idx, "SCALAR", 5123, len(idx))
    ibm = b.floats([[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -SHOULDER[0], -SHOULDER[1], -SHOULDER[2], 1],
                    [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -SHOULDER[0] - 1, -SHOULDER[1], -SHOULDER[2], 1]], "MAT4")

    # the flap: a grid on z = FLAP_Z
    fpos, fnor, fuv, fdelta, fndelta = [], [], [], [], []
    for j in range(FLAP_ROWS):
        for i in range(FLAP_COLUMNS):
            u, v = i / (FLAP_COLUMNS - 1), j / (FLAP_ROWS - 1)
            x = FLAP_LO[0] + u * (FLAP_HI[0] - FLAP_LO[0])
            fpos.append((x, FLAP_LO[1] + v * (FLAP_HI[1] - FLAP_LO[1]), FLAP_Z))
            fnor.append((0.0, 0.0, 1.0))
            fuv.append((u, v))
            d = x - FLAP_LO[0]
            fdelta.append(tuple(d * c for c in FLAP_SHEAR))
            fndelta.append(FLAP_NORMAL_DELTA)
    fidx = []
    for j in range(FLAP_ROWS - 1):
        for i in range(FLAP_COLUMNS - 1):
            k = j * FLAP_COLUMNS + i
            fidx += [k, k + 1, k + 1 + FLAP_COLUMNS, k, k + 1 + FLAP_COLUMNS, k + FLAP_COLUMNS]
    flap_pos, flap_nor, flap_uv = b.floats(fpos, "VEC3"), b.floats(fnor, "VEC3"), b.floats(fuv, "VEC2")
    flap_delta, flap_ndelta = b.floats(fdelta, "VEC3"), b.floats(fndelta, "VEC3")
    flap_idx = b.add("H", fidx, "SCALAR", 5123, len(fidx))

    times = b.floats([0.0, 1.0], "SCALAR")
    shoulder_turn = b.floats([(0, 0, 0, 1), z_rotation(90.0)], "VEC4")
    elbow_turn = b.floats([(0, 0, 0, 1), z_rotation(-90.0)], "VEC4")
    flap_weights = b.floats([0.0, 1.0], "SCALAR")

    arm = {"name": "arm", "mesh": 0, "skin": 0}
    flap = {"name": "flap", "mesh": 1}
    gltf = {
        "asset": asset("instanced casters" if instanced else "casters"),
        "scene": 0, "scenes": [{"nodes": [0, 1, 3]}],
        "nodes": [arm,
                  {"name": "shoulder", "translation": list(SHOULDER), "children": [2]},
                  {"name": "elbow", "translation": [1.0, 0.0, 0.0]},
                  flap],
        "materials": [{"name": "arm", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1.0], "metallicFactor": 0.0}},
                      {"name": "flap", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.8, 1.0], "metallicFactor": 0.0}}],
        "meshes": [{"name": "arm", "primitives": [{"attributes": {"POSITION": arm_pos, "NORMAL": arm_nor, "TEXCOORD_0": arm_uv,
                                                                  "JOINTS_0": arm_j, "WEIGHTS_0": arm_w},
                                                   "indices": arm_idx, "material": 0}]},
                   {"name": "flap", "weights": [0.0],
                    "primitives": [{"attributes": {"POSITION": flap_pos, "NORMAL": flap_nor, "TEXCOORD_0": flap_uv},
                                    "targets": [{"POSITION": flap_delta, "NORMAL": flap_ndelta}],
                                    "indices": flap_idx, "material": 1}]}],
        "skins": [{"name": "arm", "joints": [1, 2], "skeleton": 1, "inverseBindMatrices": ibm}],
        "animations": [{"name": "pose",
                        "samplers": [{"input": times, "output": shoulder_turn}, {"input": times, "output": elbow_turn},
                                     {"input": times, "output": flap_weights}],
                        "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                                     {"sampler": 1, "target": {"node": 2, "path": "rotation"}},
                                     {"sampler": 2, "target": {"node": 3, "path": "weights"}}]}],
    }
    if instanced:
        arm["extensions"] = instancing(b, CASTER_INSTANCES)
        flap["extensions"] = instancing(b, CASTER_INSTANCES)
        gltf["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
    return b.finish(gltf)


def slider(instanced):
    b = Buffer()
    h = SLIDER_EDGE / 2
    pos, nor, idx = [], [], []
    # one quad per face, flat normals, counter-clockwise from outside
    for axis in range(3):
        for sign in (1.0, -1.0):
            n = [0.0, 0.0, 0.0]
            n[axis] = sign
            u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
            if sign < 0:
                u_axis, v_axis = v_axis, u_axis
            base = len(pos)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = sign * h
                p[u_axis] = du * h
                p[v_axis] = dv * h
                pos.append(tuple(p))
                nor.append(tuple(n))
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    cube_pos, cube_nor = b.floats(pos, "VEC3"), b.floats(nor, "VEC3")
    cube_idx = b.add("H", idx, "SCALAR", 5123, len(idx))
    times = b.floats([0.0, 2.0], "SCALAR")
    slide = b.floats([SLIDE_FROM, SLIDE_TO], "VEC3")
    turn = b.floats([(0, 0, 0, 1), z_rotation(90.0)], "VEC4")
    node = {"name": "slider", "mesh": 0}
    gltf = {
        "asset": asset("instanced slider" if instanced else "slider"),
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [node],
        "materials": [{"name": "slider", "pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.8, 0.3, 1.0], "metallicFactor": 0.0}}],
        "meshes": [{"name": "cube", "primitives": [{"attributes": {"POSITION": cube_pos, "NORMAL": cube_nor},
                                                    "indices": cube_idx, "material": 0}]}],
        "animations": [{"name": "slide",
                        "samplers": [{"input": times, "output": slide}, {"input": times, "output": turn}],
                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                                     {"sampler": 1, "target": {"node": 0, "path": "rotation"}}]}],
    }
    if instanced:
        node["extensions"] = instancing(b, SLIDER_INSTANCES)
        gltf["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
    return b.finish(gltf)


def scene_file(description, camera, placements):
    """placements: (name, gltf, clip, time, translation, degrees about +z)"""
    entities = [{"name": "sun", "light": {"type": "directional", "direction": [-0.3, -0.5, -1.0], "intensity": 1.0}}]
    for name, gltf, clip, time, translation, degrees in placements:
        transform = {"translation": list(translation)}
        if degrees:
            transform["rotationEuler"] = [0.0, 0.0, degrees]
        entities.append({"name": name, "gltf": gltf, "transform": transform, "animation": {"clip": clip, "time": time}})
    top = [("description", description + " (written by make_posed_assets.py)"),
           ("camera", {"position": [camera[0], camera[1], camera[2]], "target": [camera[0], camera[1], 0.0]}),
           ("ambient", {"color": [0.4, 0.4, 0.45], "intensity": 1.0})]
    lines = ['  "%s": %s,' % (key, json.dumps(value)) for key, value in top]
    lines.append('  "entities": [\n' + ",\n".join("    " + json.dumps(e) for e in entities) + "\n  ]")
    return "{\n" + "\n".join(lines) + "\n}\n"


def main():
    files = {"posed_casters.gltf": casters(False), "instanced_casters.gltf": casters(True),
             "slider.gltf": slider(False), "instanced_slider.gltf": slider(True)}
    files["slider_copies.json"] = scene_file(
        "four copies of a node-animated cube, each at its own time: automatic instancing merges them", (0.0, 0.0, 9.0),
        [("copy %d" % k, "slider.gltf", "slide", t, p, 0.0) for k, (p, t) in enumerate(SLIDER_COPIES)])
    files["caster_copies.json"] = scene_file(
        "three copies of a skinned arm and a morphed flap, each at its own time: never merged", (0.0, 0.2, 10.0),
        [("copy %d" % k, "posed_casters.gltf", "pose", t, p, 0.0) for k, (p, t) in enumerate(CASTER_COPIES)])
    files["instanced_casters.json"] = scene_file(
        "a skinned and a morphed mesh with EXT_mesh_gpu_instancing", (1.6, 0.3, 9.0),
        [("instanced", "instanced_casters.gltf", "pose", CASTERS_TIME, (0.0, 0.0, 0.0), 0.0)])
    files["instanced_casters_expected.json"] = scene_file(
        "instanced_casters.json's instances as separate placements", (1.6, 0.3, 9.0),
        [("instance %d" % k, "posed_casters.gltf", "pose", CASTERS_TIME, p, d) for k, (p, d) in enumerate(CASTER_INSTANCES)])
    for name, text in files.items():
        with open(os.path.join(HERE, name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    print("wrote", ", ".join(files), "to", HERE)


if __name__ == "__main__":
    main()
