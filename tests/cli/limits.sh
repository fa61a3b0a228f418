#!/usr/bin/env bash
# --limits FILE through the CLI (docs/limits.md): a lowered limit refuses with exit 2 and a
# message naming it, its value and how to raise it; raised, the same command passes; a bad
# limits file is refused with its pointer and a did-you-mean.
set -uo pipefail
eclat=$(realpath "$1") root=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail=0 pass=0
scene=$root/scenes/lab/phong.json
check() {  # NAME WANT_RC WANT_TEXT -- ARGS
  local name=$1 want_rc=$2 want=$3; shift 4
  local err rc
  err=$("$eclat" "$@" 2>&1 >/dev/null)
  rc=$?
  if [[ $rc -ne $want_rc ]]; then echo "FAIL $name: exit $rc (want $want_rc): $err"; fail=$((fail + 1))
  elif [[ -n "$want" && "$err" != *"$want"* ]]; then echo "FAIL $name: message lacks '$want': $err"; fail=$((fail + 1))
  else echo "PASS $name${err:+: $err}"; pass=$((pass + 1)); fi
}
echo '{"render_edge": 32}' >"$work/edge32.json"
echo '{"render_edge": 64}' >"$work/edge64.json"
check render_edge.refused 2 "--size: 64x32 is larger than the limit render_edge = 32 (--limits FILE raises it; docs/limits.md)" -- \
  render "$scene" -o "$work/a.png" --size 64x32 --limits "$work/edge32.json"
check render_edge.raised 0 "" -- render "$scene" -o "$work/a.png" --size 64x32 --limits "$work/edge64.json"
check render_edge.before_verb 2 "render_edge = 32" -- --limits "$work/edge32.json" render "$scene" -o "$work/a.png" --size 64x32
echo '{"image_edge": 16}' >"$work/image16.json"
check image_edge.scene_texture 2 "/materials/rock/baseColorTexture" -- render "$scene" -o "$work/b.png" --size 32x32 --limits "$work/image16.json"
check image_edge.message 2 "the limit image_edge = 16" -- render "$scene" -o "$work/b.png" --size 32x32 --limits "$work/image16.json"
printf '{\n  "render_edge": 64,\n  "image_edges": 5\n}\n' >"$work/typo.json"
check limits_file.unknown 2 "typo.json:3:18: /image_edges: unknown limit 'image_edges' (did you mean 'image_edge'?)" -- \
  render "$scene" -o "$work/c.png" --size 32x32 --limits "$work/typo.json"
echo '{"passes": "many"}' >"$work/bad.json"
check limits_file.bad_value 2 '/passes: expected a whole number >= 1, found "many"' -- graph "$root/scenes/pipelines/forward.json" --limits "$work/bad.json"
check limits_file.missing 2 "file not found" -- graph "$root/scenes/pipelines/forward.json" --limits "$work/nope.json"
echo '{"passes": 2}' >"$work/passes2.json"
check passes.graph 2 "the limit passes = 2" -- graph "$root/scenes/pipelines/forward.json" --limits "$work/passes2.json"
# tessellation_level: the clamp of the tessellation shader. Lowered to 1 the tessellated lab scene
# draws only its stored 16x8 sphere (a different image); 64 written out is the default (same
# bytes); above 64 (GL_MAX_TESS_GEN_LEVEL) the limits file is refused with its pointer.
tess=$root/scenes/lab/tessellated.json
echo '{"tessellation_level": 1}' >"$work/tess1.json"
echo '{"tessellation_level": 64}' >"$work/tess64.json"
printf '{\n  "tessellation_level": 128\n}\n' >"$work/tess128.json"
check tessellation_level.default 0 "" -- render "$tess" -o "$work/tess-default.png" --size 96x96
check tessellation_level.lowered 0 "" -- render "$tess" -o "$work/tess-1.png" --size 96x96 --limits "$work/tess1.json"
check tessellation_level.at_64 0 "" -- render "$tess" -o "$work/tess-64.png" --size 96x96 --limits "$work/tess64.json"
if cmp -s "$work/tess-default.png" "$work/tess-1.png"; then echo "FAIL tessellation_level 1 draws as 64"; fail=$((fail + 1)); else pass=$((pass + 1)); fi
if cmp -s "$work/tess-default.png" "$work/tess-64.png"; then pass=$((pass + 1)); else echo "FAIL tessellation_level 64 differs from the default"; fail=$((fail + 1)); fi
check tessellation_level.above_gl 2 "tess128.json:2:25: /tessellation_level: expected at most 64 for tessellation_level" -- \
  render "$tess" -o "$work/d.png" --size 32x32 --limits "$work/tess128.json"
[[ -e "$work/a.png" && ! -e "$work/b.png" && ! -e "$work/c.png" && ! -e "$work/d.png" ]] && pass=$((pass + 1)) || { echo "FAIL output files"; fail=$((fail + 1)); }
echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
