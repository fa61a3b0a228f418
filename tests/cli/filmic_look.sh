#!/usr/bin/env bash
# --look NAME and the scene key "look" through the CLI (Filmic's looks, docs/gltf.md): a look
# changes the filmic image, its spellings agree, look None is plain filmic, a scene's look is the
# CLI's, a CLI --tonemap of another curve replaces a scene's filmic + look, and a look without
# filmic (or an unknown one) is exit 2 naming --look or the scene's /look, leaving no image.
# Skipped (77) without Blender's OCIO config.
set -uo pipefail
eclat=$1 root=$2 out=$3
[[ -n ${OCIO:-} || -f /usr/share/blender/datafiles/colormanagement/config.ocio ||
   -f /usr/share/blender/3.4/datafiles/colormanagement/config.ocio ]] || { echo "no Blender OCIO config: skipped"; exit 77; }
mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
spot="$root/assets/blender/spot.glb"
render() { local name=$1; shift; "$eclat" render "$@" -o "$out/$name.png" --size 160 >/dev/null || fail "render $name ($*)"; }
render filmic "$spot" --tonemap filmic
render high "$spot" --tonemap filmic --look "High Contrast"
render high-kebab "$spot" --tonemap filmic --look high-contrast
render high-old "$spot" --tonemap filmic --look "Filmic - High Contrast"
render vlow "$spot" --tonemap filmic --look "Very Low Contrast"
render none "$spot" --tonemap filmic --look None
render aces "$spot" --tonemap aces
cmp -s "$out/filmic.png" "$out/high.png" && fail "--look 'High Contrast' rendered plain filmic"
cmp -s "$out/high.png" "$out/vlow.png" && fail "High Contrast and Very Low Contrast rendered alike"
cmp -s "$out/high.png" "$out/high-kebab.png" || fail "--look high-contrast differs from 'High Contrast'"
cmp -s "$out/high.png" "$out/high-old.png" || fail "--look 'Filmic - High Contrast' differs from 'High Contrast'"
cmp -s "$out/filmic.png" "$out/none.png" || fail "--look None differs from plain filmic"

# A scene file: its look is the CLI's; the CLI's --tonemap aces replaces the scene's pair.
cat >"$out/look.json" <<'JSON'
{
  "camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
  "ambient": {"color": [1, 1, 1], "intensity": 3.0},
  "tonemap": "filmic",
  "look": "High Contrast",
  "entities": [{"name": "s", "mesh": {"shape": "uvsphere"}}]
}
JSON
sed -e '/"look"/d' "$out/look.json" >"$out/plain.json"
render scene-look "$out/look.json"
render cli-look "$out/plain.json" --look "High Contrast"
render scene-plain "$out/plain.json"
render scene-aces "$out/look.json" --tonemap aces
render cli-aces "$out/plain.json" --tonemap aces
cmp -s "$out/scene-look.png" "$out/cli-look.png" || fail "the scene's look differs from --look"
cmp -s "$out/scene-look.png" "$out/scene-plain.png" && fail "the scene's look changed nothing"
cmp -s "$out/scene-aces.png" "$out/cli-aces.png" || fail "--tonemap aces over a scene's filmic + look is not plain aces"

refuse() {  # expected text, then the arguments
  local want=$1; shift
  rm -f "$out/bad.png"
  "$eclat" render "$@" -o "$out/bad.png" --size 32 >/dev/null 2>"$out/bad.err"
  local rc=$?
  [[ $rc -eq 2 ]] || fail "$*: exit $rc (want 2)"
  [[ ! -e "$out/bad.png" ]] || fail "$* left an image"
  grep -qF -- "$want" "$out/bad.err" || fail "$*: the error does not say '$want': $(cat "$out/bad.err")"
}
refuse "--look" "$spot" --look "High Contrast"
refuse "--look" "$spot" --look "High Contrast" --tonemap agx
refuse "unknown Filmic look 'Punchy'" "$spot" --tonemap filmic --look Punchy
sed -e 's/"filmic"/"aces"/' "$out/look.json" >"$out/aces-look.json"
refuse "/look: " "$out/aces-look.json"
echo "filmic look: 1 passed, 0 failed"
