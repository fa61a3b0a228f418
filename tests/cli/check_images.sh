#!/usr/bin/env bash
# `eclat check` reads a glTF file's images from their headers and never decodes them (issue 12:
# quick enough for a save hook), while still reporting what a header shows. The proof it does
# not decode: a PNG whose header is valid but whose pixel data is cut short passes `check` (exit
# 0, silent) and fails `render` (exit 2, the image named) — for an external image, an embedded
# (data:) one and a metallic-roughness texture (whose mean a render takes from the pixels),
# placed by a scene and checked as a glTF file. A missing image and a header over the image_edge
# limit are still errors of `check`, each naming the image; a file of no image format (neither
# PNG nor JPEG, and undecodable) is the validator's IMAGE_UNRECOGNIZED_FORMAT, a warning naming
# /images/0 and the file (`eclat info` lists it; check and render load it), docs/gltf.md.
set -uo pipefail
eclat=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail=0 pass=0
ok() { echo "PASS $1"; pass=$((pass+1)); }
bad() { echo "FAIL $1"; fail=$((fail+1)); }

python3 - "$work" <<'PY'
import base64, json, pathlib, struct, sys, zlib
work = pathlib.Path(sys.argv[1])

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

def png(width, height):
    rows = b"".join(b"\0" + b"".join(bytes([(x * 37) % 256, (y * 53) % 256, 128]) for x in range(width)) for y in range(height))
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8-bit RGB
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")

good = png(64, 64)
(work / "good.png").write_bytes(good)
# Cut inside IDAT: the signature, IHDR and the start of IDAT are intact, the pixels are not.
idat = good.index(b"IDAT")
truncated = good[: idat + 4 + 20]
(work / "truncated.png").write_bytes(truncated)
(work / "not-an-image.png").write_bytes(b"this is text, not a PNG\n")
# A valid header over the image_edge limit (16384): check refuses it from the header alone.
(work / "too-wide.png").write_bytes(
    b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 20000, 1, 8, 2, 0, 0, 0)) + chunk(b"IEND", b""))

# One textured triangle; `uri` names the image, the material uses it as base colour and as its
# metallic-roughness texture.
positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
uvs = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
buffer = positions + uvs
def gltf(uri):
    return {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(buffer), "uri": "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
        "images": [{"uri": uri}],
        "textures": [{"source": 0}],
        "materials": [{"name": "tex", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                               "metallicRoughnessTexture": {"index": 0}}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
def data_uri(b):
    return "data:image/png;base64," + base64.b64encode(b).decode()
cases = {
    "good": "good.png", "truncated": "truncated.png", "embedded-truncated": data_uri(truncated),
    "missing": "missing.png", "not-an-image": "not-an-image.png", "too-wide": "too-wide.png",
}
for name, uri in cases.items():
    (work / f"{name}.gltf").write_text(json.dumps(gltf(uri)))
    (work / f"{name}.json").write_text(json.dumps({
        "camera": {"position": [0.3, 0.3, 2], "target": [0.3, 0.3, 0], "fovY": 40},
        "entities": [{"name": "triangle", "gltf": f"{name}.gltf"}]}))
PY

check() {  # check FILE: sets rc and err
  err=$("$eclat" check "$1" 2>&1); rc=$?
}
render() {
  err=$("$eclat" render "$1" --size 32x32 -o "$work/out.png" 2>&1 >/dev/null); rc=$?
}

for f in good.json good.gltf; do
  check "$work/$f"
  if [[ $rc -eq 0 && -z "$err" ]]; then ok "check $f: clean"; else bad "check $f: exit $rc: $err"; fi
done
render "$work/good.json"
if [[ $rc -eq 0 ]]; then ok "render good.json"; else bad "render good.json: exit $rc: $err"; fi

for name in truncated embedded-truncated; do
  for f in "$name.json" "$name.gltf"; do
    check "$work/$f"
    if [[ $rc -eq 0 && -z "$err" ]]; then ok "check $f: the header is valid, nothing decoded"; else bad "check $f decoded the image? exit $rc: $err"; fi
  done
  # The same file fails a render, which decodes: so check passing above is not a missing image
  # going unnoticed.
  render "$work/$name.json"
  if [[ $rc -eq 2 && "$err" == *"/images/0"* && "$err" == *"cannot decode image"* ]]; then
    ok "render $name.json: the cut pixel data is an error"
  else
    bad "render $name.json: exit $rc: $err"
  fi
done

# Text bytes under a .png name: a warning, the texture drawn as absent. check and render pass
# (exit 0; they print no warnings), `eclat info` lists the warning with its pointer and the file.
for f in not-an-image.json not-an-image.gltf; do
  check "$work/$f"
  if [[ $rc -eq 0 ]]; then ok "check $f: loads"; else bad "check $f: exit $rc, want 0: $err"; fi
done
render "$work/not-an-image.json"
if [[ $rc -eq 0 ]]; then ok "render not-an-image.json: drawn"; else bad "render not-an-image.json: exit $rc: $err"; fi
err=$("$eclat" info "$work/not-an-image.gltf" 2>&1); rc=$?
if [[ $rc -eq 0 && "$err" == *"/images/0: unrecognised image format"*"not-an-image.png"* ]]; then
  ok "info not-an-image.gltf: warned at /images/0, naming the file"
else
  bad "info not-an-image.gltf: exit $rc, want the warning: $err"
fi

want_missing="missing.png: image file not found"
want_wide="limit image_edge"
for name in missing too-wide; do
  case $name in
    missing) want=$want_missing ;;
    too-wide) want=$want_wide ;;
  esac
  for f in "$name.json" "$name.gltf"; do
    check "$work/$f"
    if [[ $rc -eq 2 && "$err" == *"/images/0"* && "$err" == *"$want"* ]]; then ok "check $f: reported"; else bad "check $f: exit $rc, want '$want': $err"; fi
  done
done

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
