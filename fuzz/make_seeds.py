#!/usr/bin/env python3
"""Assembles the seed folders the fuzzers start from (fuzz/README.md), outside the repository.

    python3 fuzz/make_seeds.py OUT_DIR

OUT_DIR/gltf: every .gltf/.glb under 200 KB in ../shared/gltf-samples (when it is there), assets/
and tests/data/animation (STEP, CUBICSPLINE, eight-influence skins), plus, for each .glb, the same file as a .gltf whose buffer is a base64 data: URI — the
fuzzer mutates JSON text far better than a GLB, whose chunk lengths break with any edit, so this
is how its mutations reach Draco, bufferView and accessor indices of binary samples.
OUT_DIR/pipeline: scenes/pipelines/**/*.json and tests/data/pipelines/*.json.
OUT_DIR/scene: the shipped scene files, scenes/**/*.json outside pipelines/ and schema/ (the
scene fuzzer's other seeds, tests/data/bad-scenes, compose and schema-corpus, are passed as they are).

Nothing here is committed: the Khronos samples stay where they are (fuzz/corpus holds only
inputs the fuzzer generated).
"""
import base64
import json
import pathlib
import shutil
import struct
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
LIMIT = 200 * 1024


def glb_as_gltf(data):
    """The JSON of a .glb with its BIN chunk inlined as a data: URI, or None."""
    if len(data) < 20 or data[:4] != b"glTF":
        return None
    json_len, json_type = struct.unpack_from("<II", data, 12)
    if json_type != 0x4E4F534A:
        return None
    doc = json.loads(data[20:20 + json_len])
    at = 20 + json_len
    bin_chunk = b""
    if at + 8 <= len(data):
        bin_len, bin_type = struct.unpack_from("<II", data, at)
        if bin_type == 0x004E4942:
            bin_chunk = data[at + 8:at + 8 + bin_len]
    buffers = doc.get("buffers", [])
    if buffers and "uri" not in buffers[0]:
        buffers[0]["byteLength"] = len(bin_chunk)
        buffers[0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bin_chunk).decode()
    return json.dumps(doc).encode()


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    gltf_out, pipeline_out = out / "gltf", out / "pipeline"
    gltf_out.mkdir(parents=True, exist_ok=True)
    pipeline_out.mkdir(parents=True, exist_ok=True)

    sources = [ROOT.parent / "shared" / "gltf-samples", ROOT / "assets", ROOT / "tests" / "data" / "animation"]
    count = 0
    for source in sources:
        if not source.is_dir():
            continue
        for path in sorted(source.rglob("*")):
            if path.suffix.lower() not in (".gltf", ".glb") or path.stat().st_size >= LIMIT:
                continue
            name = "_".join(path.relative_to(source).parts)
            shutil.copyfile(path, gltf_out / name)
            count += 1
            if path.suffix.lower() == ".glb":
                text = glb_as_gltf(path.read_bytes())
                if text and len(text) < LIMIT:
                    (gltf_out / (name[:-4] + "-embedded.gltf")).write_bytes(text)
                    count += 1
    for path in sorted(list((ROOT / "scenes" / "pipelines").rglob("*.json")) +
                       list((ROOT / "tests" / "data" / "pipelines").glob("*.json"))):
        shutil.copyfile(path, pipeline_out / "_".join(path.relative_to(ROOT).parts))
    scene_out = out / "scene"
    scene_out.mkdir(parents=True, exist_ok=True)
    for path in sorted((ROOT / "scenes").rglob("*.json")):
        if path.relative_to(ROOT / "scenes").parts[0] in ("pipelines", "schema"):
            continue
        shutil.copyfile(path, scene_out / "_".join(path.relative_to(ROOT).parts))
    print(f"{count} glTF seeds in {gltf_out}, {len(list(pipeline_out.iterdir()))} pipeline seeds in {pipeline_out}, "
          f"{len(list(scene_out.iterdir()))} scene seeds in {scene_out}")


if __name__ == "__main__":
    main()
