#!/usr/bin/env bash
# The display and size options of issue 10 through the CLI: `--size WIDTH` alone takes the glTF
# camera's aspect (sun.glb: 4:3, point.glb: 16:9), a scene-file camera gets 16:9; --tonemap and
# --exposure refuse bad values with exit 2 and leave no image; --no-shadows and every curve render.
set -uo pipefail
eclat=$1 root=$2 out=$3
mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# Width and height of a PNG from its IHDR chunk (bytes 16-23, big-endian).
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d\n", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'; }
refs="$root/assets/blender"
"$eclat" render "$refs/sun.glb" -o "$out/sun.png" --size 320 >/dev/null || fail "render sun --size 320"
[[ $(png_size "$out/sun.png") == 320x240 ]] || fail "sun.glb --size 320 gave $(png_size "$out/sun.png"), want 320x240"
"$eclat" render "$refs/point.glb" -o "$out/point.png" --size 320 >/dev/null || fail "render point --size 320"
[[ $(png_size "$out/point.png") == 320x180 ]] || fail "point.glb --size 320 gave $(png_size "$out/point.png"), want 320x180"
"$eclat" render "$root/scenes/lab/phong.json" -o "$out/phong.png" --size 320 >/dev/null || fail "render phong --size 320"
[[ $(png_size "$out/phong.png") == 320x180 ]] || fail "phong.json --size 320 gave $(png_size "$out/phong.png"), want 320x180 (16:9)"
for curve in none neutral aces agx; do
  "$eclat" render "$refs/spot.glb" -o "$out/spot-$curve.png" --size 160 --tonemap $curve --exposure 0.5 --no-shadows >/dev/null ||
    fail "--tonemap $curve"
done
cmp -s "$out/spot-none.png" "$out/spot-agx.png" && fail "--tonemap agx rendered the same image as none"
for bad in "--tonemap filmick" "--exposure 99" "--size 0"; do
  rm -f "$out/bad.png"
  # shellcheck disable=SC2086
  "$eclat" render "$refs/sun.glb" -o "$out/bad.png" $bad >/dev/null 2>"$out/bad.err"
  rc=$?
  [[ $rc -eq 2 ]] || fail "$bad: exit $rc (want 2)"
  [[ ! -e "$out/bad.png" ]] || fail "$bad left an image"
  [[ -s "$out/bad.err" ]] || fail "$bad: no error message"
done
echo "display options: 1 passed, 0 failed"
