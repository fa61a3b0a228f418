#!/usr/bin/env bash
# OpenImageIO is a module (libeclat_oiio.so) that eclat loads only when it needs it: the eclat
# binary does not link it (readelf NEEDED, ldd); with the module made unfindable, every verb and
# image on the hot path (--help, check, info, a render of a PNG-textured scene to PNG) still
# works, and what needs it (an EXR output) fails with exit 2 and one line naming the output and
# the module path it looked for, leaving no file. With the module, a TIFF texture (written by
# the module) renders exactly as the same texture in PNG (libspng), and an EXR is written.
set -uo pipefail
eclat=$1 root=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }

readelf -d "$eclat" | grep NEEDED >"$out/needed.txt" || fail "readelf -d $eclat"
grep -q 'libc.so' "$out/needed.txt" || fail "readelf lists no libc: the NEEDED check would see nothing"
grep -i 'openimageio' "$out/needed.txt" && fail "eclat links OpenImageIO (NEEDED above)"
ldd "$eclat" | grep -i 'openimageio' && fail "eclat loads OpenImageIO at start (ldd above)"

scene="$root/scenes/lab/phong.json"
missing="$out/no-such-dir/libeclat_oiio.so"
without() { ECLAT_OIIO_MODULE="$missing" "$@"; }
without "$eclat" --help >/dev/null 2>&1 || fail "--help needs the module"
without "$eclat" check "$scene" >"$out/check.log" 2>&1 || { cat "$out/check.log"; fail "check of a PNG-textured scene needs the module"; }
without "$eclat" info "$root/assets/blender/eclat_lab.glb" >"$out/info.log" 2>&1 || { cat "$out/info.log"; fail "info needs the module"; }
without "$eclat" render "$scene" -o "$out/hot.png" --size 64x36 >/dev/null 2>"$out/hot.err" ||
  { cat "$out/hot.err"; fail "a PNG render of a PNG-textured scene needs the module"; }
without "$eclat" render "$scene" -o "$out/nomod.exr" --size 64x36 >/dev/null 2>"$out/nomod.err"
rc=$?
[[ $rc -eq 2 ]] || fail "EXR output without the module: exit $rc (want 2)"
[[ $(wc -l <"$out/nomod.err") -eq 1 ]] || { cat "$out/nomod.err"; fail "the error is not one line"; }
grep -qF "$out/nomod.exr" "$out/nomod.err" || { cat "$out/nomod.err"; fail "the error does not name the output"; }
grep -qF "$missing" "$out/nomod.err" || { cat "$out/nomod.err"; fail "the error does not name the module path"; }
[[ -e "$out/nomod.exr" ]] && fail "a file was left without the module"

# The texture: one render, saved as PNG (libspng) and as TIFF (the module).
"$eclat" render "$scene" -o "$out/tex.png" --size 96x64 >/dev/null || fail "render to PNG"
"$eclat" render "$scene" -o "$out/tex.tif" --size 96x64 >/dev/null || fail "render to TIFF through the module"
[[ $(head -c 4 "$out/tex.tif" | od -An -tx1 | tr -d ' ') =~ ^(49492a00|4d4d002a)$ ]] || fail "tex.tif is no TIFF"
pipeline=$(realpath --relative-to="$out" "$root/scenes/pipelines/forward.json")  # scenes name files relatively
for ext in png tif; do
  sed -e "s|\"../pipelines/forward.json\"|\"$pipeline\"|" \
      -e "s|\"../../assets/textures/rock/basecolor.png\"|\"tex.$ext\"|" "$scene" >"$out/scene-$ext.json"
  "$eclat" render "$out/scene-$ext.json" --allow-path "$root" -o "$out/with-$ext.png" --size 80x60 >/dev/null 2>"$out/with-$ext.err" ||
    { cat "$out/with-$ext.err"; fail "render with the $ext texture"; }
done
cmp -s "$out/with-png.png" "$out/with-tif.png" || fail "the TIFF texture (module) renders differently from the same PNG"
"$eclat" render "$scene" -o "$out/rock.png" --size 80x60 >/dev/null || fail "render with the rock texture"
cmp -s "$out/with-png.png" "$out/rock.png" && fail "the swapped texture changes nothing: the comparison above tests nothing"
"$eclat" render "$scene" -o "$out/linear.exr" --size 64x36 >/dev/null || fail "EXR output through the module"
[[ $(head -c 4 "$out/linear.exr" | od -An -tx1 | tr -d ' ') == 762f3101 ]] || fail "linear.exr is no OpenEXR file"
echo "oiio module: 1 passed, 0 failed"
