#!/usr/bin/env bash
# The display and size options of issue 10 through the CLI: `--size WIDTH` alone takes the glTF
# camera's aspect (sun.glb: 4:3, point.glb: 16:9), a scene-file camera gets 16:9; --tonemap and
# --exposure refuse bad values with exit 2 and leave no image; --no-shadows and every curve render
# (filmic where Blender's OCIO config is installed); filmic without a config is exit 2 naming it.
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
curves="none neutral aces agx"
[[ -f /usr/share/blender/datafiles/colormanagement/config.ocio ]] && curves+=" filmic"
for curve in $curves; do
  "$eclat" render "$refs/spot.glb" -o "$out/spot-$curve.png" --size 160 --tonemap $curve --exposure 0.5 --no-shadows >/dev/null ||
    fail "--tonemap $curve"
done
cmp -s "$out/spot-none.png" "$out/spot-agx.png" && fail "--tonemap agx rendered the same image as none"
if [[ $curves == *filmic* ]]; then
  cmp -s "$out/spot-agx.png" "$out/spot-filmic.png" && fail "--tonemap filmic rendered the same image as agx"
fi
# $OCIO names the config when set (that path only): a missing one is exit 2 naming it, no image.
rm -f "$out/bad.png"
OCIO="$out/no-such/config.ocio" "$eclat" render "$refs/sun.glb" -o "$out/bad.png" --tonemap filmic >/dev/null 2>"$out/bad.err"
rc=$?
[[ $rc -eq 2 ]] || fail "filmic without a config: exit $rc (want 2)"
[[ ! -e "$out/bad.png" ]] || fail "filmic without a config left an image"
grep -q "no-such/config.ocio" "$out/bad.err" || fail "filmic without a config: the error does not name the path: $(cat "$out/bad.err")"
# A physical camera is its stops: f/4, 1/8 s, ISO 200 is EV100 6, log2(683/1.2) − 6 stops; -3 stops
# and another camera of the same EV100 (f/8, 1 s, ISO 100) gives the same image.
stops=$(python3 -c 'import math; print("%.9g" % (math.log2(683 / 1.2) - 6))')
"$eclat" render "$refs/spot.glb" -o "$out/cam.png" --size 160 --exposure-camera f/4,1/8,200 >/dev/null || fail "--exposure-camera"
"$eclat" render "$refs/spot.glb" -o "$out/cam-stops.png" --size 160 --exposure "$stops" >/dev/null || fail "--exposure $stops"
cmp -s "$out/cam.png" "$out/cam-stops.png" || fail "--exposure-camera f/4,1/8,200 differs from --exposure $stops"
"$eclat" render "$refs/spot.glb" -o "$out/cam-dark.png" --size 160 --exposure-camera f/8,1/1,100 >/dev/null || fail "--exposure-camera f/8,1/1,100"
"$eclat" render "$refs/spot.glb" -o "$out/cam-dark-stops.png" --size 160 \
  --exposure "$(python3 -c 'import math; print("%.9g" % (math.log2(683 / 1.2) - 6))')" >/dev/null || fail "--exposure"
cmp -s "$out/cam-dark.png" "$out/cam-dark-stops.png" || fail "f/8, 1 s, ISO 100 (EV100 6) differs from its stops"
cmp -s "$out/cam.png" "$out/spot-none.png" && fail "--exposure-camera rendered what exposure 0.5 did"
for bad in "--tonemap filmick" "--exposure 99" "--size 0" "--exposure-camera f/8,1/125" "--exposure-camera f/0,1/125,100" \
           "--exposure-camera f/1000,1/100000,1" "--exposure 1 --exposure-camera f/8,1/125,100"; do
  rm -f "$out/bad.png"
  # shellcheck disable=SC2086
  "$eclat" render "$refs/sun.glb" -o "$out/bad.png" $bad >/dev/null 2>"$out/bad.err"
  rc=$?
  [[ $rc -eq 2 ]] || fail "$bad: exit $rc (want 2)"
  [[ ! -e "$out/bad.png" ]] || fail "$bad left an image"
  [[ -s "$out/bad.err" ]] || fail "$bad: no error message"
done
echo "display options: 1 passed, 0 failed"
