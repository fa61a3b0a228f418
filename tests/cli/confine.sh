#!/usr/bin/env bash
# Path confinement (docs/security.md): every escape kind (absolute path, `..`, a symbolic link
# out, file://, http://) for glTF buffers and images, the glTF height texture, scene textures,
# glTF instances and pipelines, pass-graph includes, shaders and shader #includes must give exit 2
# with the JSON pointer and the path in the message, and the file outside the project must never
# be opened: each run is traced with strace (open, openat, openat2, creat) and every file that
# lies outside has SECRET in its name (links to it too). Tests run as root, so making the file
# unreadable would prove nothing. --allow-path lets exactly its folder in, not a sibling.
set -uo pipefail
eclat=$(realpath "$1") root=$2 work=$3
if ! command -v strace >/dev/null || ! strace -f -qq -e trace=openat -o /dev/null true 2>/dev/null; then
  echo "skipped: strace is missing or cannot trace here (scripts/install-deps.sh installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
work=$(cd "$work" && pwd)
proj=$work/proj out=$work/outside
mkdir -p "$proj/.git" "$proj/models/sub" "$proj/scenes" "$proj/pipelines/shaders" "$proj/textures" "$out" \
  "$work/allowed" "$work/allowed2"
fail=0 pass=0

# A triangle: 3 float positions and 3 texture coordinates, 60 bytes. The outside copies match
# byteLength, so a reader that opened them would load them.
head -c 60 /dev/zero >"$proj/models/tri.bin"
for f in "$out/SECRET.bin" "$work/allowed/tri.bin" "$work/allowed2/tri.bin"; do cp "$proj/models/tri.bin" "$f"; done
png=$root/assets/textures/rock/ao.png
cp "$png" "$out/SECRET.png" && cp "$png" "$proj/textures/a.png"
ln -s "$out/SECRET.bin" "$proj/models/SECRET-link.bin"
ln -s "$out/SECRET.png" "$proj/models/SECRET-link.png"
ln -s "$out" "$proj/models/SECRET-dir"
printf '#version 450 core\nvoid main() {}\n' >"$out/SECRET.glsl"
cp "$out/SECRET.glsl" "$out/SECRET.frag"
echo '{}' >"$out/SECRET.json"

# gltf BUFFER_URI IMAGE_URI [MATERIAL_EXTRAS] > file
gltf() {
  local image="" texture=""
  [[ -n "$2" ]] && image=', "textures": [{"source": 0}], "images": [{"uri": "'"$2"'"}]' texture='"baseColorTexture": {"index": 0}'
  cat <<JSON
{"asset": {"version": "2.0"},
 "buffers": [{"uri": "$1", "byteLength": 60}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0, 0, 0]},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
 "materials": [{"pbrMetallicRoughness": {$texture}${3:-}}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": 0}]}],
 "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0$image}
JSON
}

# expect_refused NAME WANT... -- eclat ARGS: exit 2, the message holds every WANT, no SECRET opened.
expect_refused() {
  local name=$1 wants=() want
  shift
  while [[ $1 != -- ]]; do wants+=("$1"); shift; done
  shift
  local log="$work/$name.strace"
  local err
  err=$(strace -f -qq -e trace=open,openat,openat2,creat -o "$log" "$eclat" "$@" 2>&1 >/dev/null)
  local rc=$?
  local missing=""
  for want in "${wants[@]}"; do [[ "$err" == *"$want"* ]] || missing=$want; done
  if grep -qF SECRET "$log"; then echo "FAIL $name: opened a file outside: $(grep -F SECRET "$log" | head -n1)"; fail=$((fail + 1))
  elif [[ $rc -ne 2 ]]; then echo "FAIL $name: exit $rc (want 2): $err"; fail=$((fail + 1))
  elif [[ -n "$missing" ]]; then echo "FAIL $name: message lacks '$missing': $err"; fail=$((fail + 1))
  else echo "PASS $name: $err"; pass=$((pass + 1)); fi
}
expect_ok() {
  local name=$1; shift 2
  local err
  err=$("$eclat" "$@" 2>&1 >/dev/null)
  local rc=$?
  if [[ $rc -eq 0 ]]; then echo "PASS $name"; pass=$((pass + 1)); else echo "FAIL $name: exit $rc: $err"; fail=$((fail + 1)); fi
}

# Each escape kind, as written in a file under $proj/models (or $proj/scenes).
declare -A escapes=(
  [absolute]="$out/SECRET.EXT"
  [dotdot]="../../outside/SECRET.EXT"
  [symlink]="SECRET-link.EXT"
  [symlink_dir]="SECRET-dir/SECRET.EXT"
  [file_uri]="file://$out/SECRET.EXT"
  [http_uri]="http://example.com/SECRET.EXT"
)
declare -A wants=([absolute]="is an absolute path" [dotdot]="resolves to $out/SECRET" [symlink]="through a symbolic link to $out/SECRET"
  [symlink_dir]="through a symbolic link to $out/SECRET" [file_uri]="URI scheme 'file:'" [http_uri]="URI scheme 'http:'")

# glTF: a valid file loads (a buffer and image inside the project, ../ included).
gltf "tri.bin" "../textures/a.png" >"$proj/models/ok.gltf"
expect_ok gltf.valid -- info "$proj/models/ok.gltf"
for kind in "${!escapes[@]}"; do
  bin=${escapes[$kind]//EXT/bin} img=${escapes[$kind]//EXT/png}
  gltf "$bin" "../textures/a.png" >"$proj/models/buffer-$kind.gltf"
  expect_refused "gltf.buffer.$kind" "buffer-$kind.gltf:" "/buffers/0/uri: '$bin'" "${wants[$kind]}" -- info "$proj/models/buffer-$kind.gltf"
  gltf "tri.bin" "$img" >"$proj/models/image-$kind.gltf"
  expect_refused "gltf.image.$kind" "/images/0/uri: '$img'" "${wants[$kind]}" -- info "$proj/models/image-$kind.gltf"
  # Both .glb and .gltf reach the same check; an escape in a scene's glTF is refused inside the scene.
  echo '{"entities": [{"gltf": "../models/image-'"$kind"'.gltf"}]}' >"$proj/scenes/gltf-image-$kind.json"
  expect_refused "scene.gltf_image.$kind" "/images/0/uri" -- render "$proj/scenes/gltf-image-$kind.json" -o "$work/x.png" --size 16x16
  gltf "tri.bin" "" ', "extras": {"height_texture": "'"$img"'", "height_scale": 0.1}' >"$proj/models/height-$kind.gltf"
  expect_refused "gltf.height_texture.$kind" "/materials/0/extras/height_texture: '$img'" -- info "$proj/models/height-$kind.gltf"
done

# Scene files: textures, glTF instances and the pipeline.
echo '{"materials": {"m": {"baseColorTexture": "../textures/a.png"}}, "entities": [{"mesh": {"shape": "cube"}, "material": "m"}, {"gltf": "../models/ok.gltf"}]}' >"$proj/scenes/ok.json"
expect_ok scene.valid -- render "$proj/scenes/ok.json" -o "$work/ok.png" --size 16x16
ln -s "$out/SECRET.png" "$proj/scenes/SECRET-link.png"
ln -s "$out/SECRET.json" "$proj/scenes/SECRET-link.json"
ln -s "$out/SECRET.gltf" "$proj/scenes/SECRET-link.gltf"
ln -s "$out" "$proj/scenes/SECRET-dir"
gltf "tri.bin" "" >"$out/SECRET.gltf"
for kind in "${!escapes[@]}"; do
  tex=${escapes[$kind]//EXT/png} model=${escapes[$kind]//EXT/gltf} pipe=${escapes[$kind]//EXT/json}
  echo '{"materials": {"m": {"baseColorTexture": "'"$tex"'"}}}' >"$proj/scenes/texture-$kind.json"
  expect_refused "scene.texture.$kind" "texture-$kind.json:" "/materials/m/baseColorTexture: '$tex'" "${wants[$kind]}" -- render "$proj/scenes/texture-$kind.json" -o "$work/x.png" --size 16x16
  echo '{"materials": {"m": {"normalTexture": {"file": "'"$tex"'"}}}}' >"$proj/scenes/texture-object-$kind.json"
  expect_refused "scene.texture_object.$kind" "/materials/m/normalTexture/file: '$tex'" -- render "$proj/scenes/texture-object-$kind.json" -o "$work/x.png" --size 16x16
  echo '{"entities": [{"gltf": "'"$model"'"}]}' >"$proj/scenes/gltf-$kind.json"
  expect_refused "scene.gltf.$kind" "/entities/0/gltf: '$model'" "${wants[$kind]}" -- render "$proj/scenes/gltf-$kind.json" -o "$work/x.png" --size 16x16
  echo '{"pipeline": "'"$pipe"'"}' >"$proj/scenes/pipeline-$kind.json"
  expect_refused "scene.pipeline.$kind" "/pipeline: '$pipe'" -- render "$proj/scenes/pipeline-$kind.json" -o "$work/x.png" --size 16x16
done

# Pass graphs: includes, shaders and shader #includes.
ln -s "$out/SECRET.json" "$proj/pipelines/SECRET-link.json"
ln -s "$out/SECRET.frag" "$proj/pipelines/SECRET-link.frag"
ln -s "$out/SECRET.glsl" "$proj/pipelines/shaders/SECRET-link.glsl"
ln -s "$out" "$proj/pipelines/SECRET-dir"
ln -s "$out" "$proj/pipelines/shaders/SECRET-dir"
pipeline() {  # FRAGMENT [INCLUDE]
  local inc=""
  [[ -n "${2:-}" ]] && inc='"include": ["'"$2"'"], '
  echo '{'"$inc"'"programs": {"p": {"vertex": "fullscreen.vert", "fragment": "'"$1"'"}},
 "passes": [{"name": "main", "type": "fullscreen", "program": "p", "color": ["$output"]}]}'
}
printf '#version 450 core\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1.0); }\n' >"$proj/pipelines/shaders/ok.frag"
pipeline "./shaders/ok.frag" >"$proj/pipelines/ok.json"
echo '{}' >"$proj/scenes/empty.json"
expect_ok pipeline.valid -- render "$proj/scenes/empty.json" --pipeline "$proj/pipelines/ok.json" -o "$work/ok2.png" --size 16x16
for kind in "${!escapes[@]}"; do
  inc=${escapes[$kind]//EXT/json} frag=${escapes[$kind]//EXT/frag} glsl=${escapes[$kind]//EXT/glsl}
  pipeline "./shaders/ok.frag" "$inc" >"$proj/pipelines/include-$kind.json"
  expect_refused "pipeline.include.$kind" "include-$kind.json:" "/include/0: '$inc'" "${wants[$kind]}" -- graph "$proj/pipelines/include-$kind.json"
  # A name without ./ or ../ is a shipped shader's: links next to the pipeline need ./.
  [[ $kind == symlink || $kind == symlink_dir ]] && frag=./$frag
  pipeline "$frag" >"$proj/pipelines/shader-$kind.json"
  expect_refused "pipeline.shader.$kind" "shader-$kind.json:" "/programs/p: fragment shader '$frag'" "${wants[$kind]}" -- render "$proj/scenes/empty.json" --pipeline "$proj/pipelines/shader-$kind.json" -o "$work/x.png" --size 16x16
  [[ $kind == dotdot ]] && glsl=../../../outside/SECRET.glsl
  printf '#version 450 core\n#include "%s"\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1.0); }\n' "$glsl" >"$proj/pipelines/shaders/inc-$kind.frag"
  pipeline "./shaders/inc-$kind.frag" >"$proj/pipelines/shader-include-$kind.json"
  expect_refused "pipeline.shader_include.$kind" "inc-$kind.frag:2:" "#include '$glsl'" "${wants[$kind]}" -- render "$proj/scenes/empty.json" --pipeline "$proj/pipelines/shader-include-$kind.json" -o "$work/x.png" --size 16x16
done
# A shipped-style name (no ./ or ../) must not climb out of Éclat's shader folder either.
pipeline "sub/../../../../../../../../../etc/SECRET.frag" >"$proj/pipelines/shader-shipped-escape.json"
expect_refused "pipeline.shader.shipped_name_escape" "resolves to /etc/SECRET.frag" -- render "$proj/scenes/empty.json" --pipeline "$proj/pipelines/shader-shipped-escape.json" -o "$work/x.png" --size 16x16

# --allow-path DIR lets exactly DIR in: allowed2 (a sibling sharing the prefix) stays refused,
# before or after the verb.
gltf "../../allowed/tri.bin" "../textures/a.png" >"$proj/models/allowed.gltf"
gltf "../../allowed2/tri.bin" "../textures/a.png" >"$proj/models/allowed2.gltf"
expect_refused allow_path.needed "resolves to $work/allowed/tri.bin" -- info "$proj/models/allowed.gltf"
expect_ok allow_path.after_verb -- info "$proj/models/allowed.gltf" --allow-path "$work/allowed"
expect_ok allow_path.before_verb -- --allow-path "$work/allowed" info "$proj/models/allowed.gltf"
(cd "$work" && "$eclat" info "$proj/models/allowed.gltf" --allow-path allowed >/dev/null 2>&1) && { echo "PASS allow_path.relative_to_cwd"; pass=$((pass + 1)); } ||
  { echo "FAIL allow_path.relative_to_cwd"; fail=$((fail + 1)); }
mv "$work/allowed2/tri.bin" "$work/allowed2/SECRET.bin"
gltf "../../allowed2/SECRET.bin" "../textures/a.png" >"$proj/models/allowed2.gltf"
expect_refused allow_path.sibling "resolves to $work/allowed2/SECRET.bin" -- info "$proj/models/allowed2.gltf" --allow-path "$work/allowed"
expect_refused allow_path.not_a_folder "--allow-path: not a folder" -- info "$proj/models/ok.gltf" --allow-path "$work/nope"

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
