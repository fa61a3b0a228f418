#!/usr/bin/env bash
# Scene composition through the CLI: a scene built from an include, two prefab instances and
# overrides renders exactly as the same scene written out by hand; an override or --camera
# changes the image; `eclat check` prints every error of a broken scene, one line each, exit 2;
# an include/prefab cycle names its chain; an unknown --camera lists the scene's cameras.
set -uo pipefail
eclat=$1 data=$2 root=$3 work=$4
mkdir -p "$work"
fail=0 pass=0
ok() { echo "PASS $1"; pass=$((pass+1)); }
bad() { echo "FAIL $1"; fail=$((fail+1)); }

"$eclat" render "$data/prefabs.json" -o "$work/prefabs.png" --size 160x120 >/dev/null || bad "render prefabs.json"
"$eclat" render "$data/inline.json" -o "$work/inline.png" --size 160x120 >/dev/null || bad "render inline.json"
if cmp -s "$work/prefabs.png" "$work/inline.png"; then ok "prefabs + include + overrides == hand-written scene"; else bad "prefabs.png differs from inline.png"; fi
# Without its override the scene must differ (so the comparison above can fail).
cp "$data/rock.json" "$data/lights.json" "$work/"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["entities"][1].pop("overrides"); json.dump(d, open(sys.argv[2], "w"))' \
  "$data/prefabs.json" "$work/plain.json"
"$eclat" render "$work/plain.json" -o "$work/plain.png" --size 160x120 >/dev/null || bad "render plain.json"
if ! cmp -s "$work/prefabs.png" "$work/plain.png"; then ok "the override changes the image"; else bad "the override changed nothing"; fi
"$eclat" render "$data/prefabs.json" -o "$work/top.png" --size 160x120 --camera top >/dev/null || bad "render --camera top"
if ! cmp -s "$work/prefabs.png" "$work/top.png"; then ok "--camera top changes the view"; else bad "--camera top rendered the default view"; fi

err=$("$eclat" render "$data/prefabs.json" -o "$work/x.png" --camera tpo 2>&1 >/dev/null); rc=$?
if [[ $rc -eq 2 && "$err" == *"no camera 'tpo' (did you mean 'top'?); the scene has 0: 'top'"* && ! -e "$work/x.png" ]]; then ok "unknown --camera"; else bad "unknown --camera: exit $rc: $err"; fi

err=$("$eclat" check "$data/cycle-a.json" 2>&1); rc=$?
if [[ $rc -eq 2 && "$err" == *"cycle-b.json:1:41: /entities/0/scene: cycle: cycle-a.json → cycle-b.json → cycle-a.json"* ]]; then ok "cycle through include and prefab"; else bad "cycle: exit $rc: $err"; fi

err=$("$eclat" check "$root/scenes/showcase.json" "$root/scenes/pipelines/forward.json" "$root/assets/blender/eclat_lab.glb" "$data/prefabs.json" 2>&1); rc=$?
if [[ $rc -eq 0 && -z "$err" ]]; then ok "check: clean files exit 0 silently"; else bad "check clean: exit $rc: $err"; fi

err=$("$eclat" check "$data/multi-error.json" "$root/tests/data/bad-pipelines/unknown-resource.json" 2>&1); rc=$?
want=("multi-error.json:2:30: /include/1: "
      "/materials/m/phong/ks: expected a number, found string"
      "/entities/0/mesh/shape: unknown value 'cone'"
      "/entities/1/overrides/nodes/slab~1pebbel: no node at path 'slab/pebbel' (did you mean 'slab/pebble'?)"
      "/entities/2/gltf: "
      "/entities/3/material: unknown material 'mm'"
      "multi-error.json:3:43: /materials/m/baseColorTexture: "
      "unknown-resource.json:")
lines=$(grep -c '^eclat: error: ' <<<"$err")
missing=""
for w in "${want[@]}"; do [[ "$err" == *"$w"* ]] || missing+=" [$w]"; done
if [[ $rc -eq 2 && $lines -eq ${#want[@]} && -z "$missing" ]]; then ok "check: every error, one line each"; else bad "check multi: exit $rc, $lines lines, missing$missing: $err"; fi

# Every broken scene the renderer refuses, check refuses with the same message (the GL-only
# ones — shaders, samplers, views — with --shaders).
while IFS=$'\t' read -r file want; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  flags=()
  case "$file" in broken-shader.json|missing-include.json|unknown-sampler.json|deferred-uv-view.json) flags=(--shaders) ;; esac
  err=$("$eclat" check "${flags[@]}" "$root/tests/data/bad-scenes/$file" 2>&1); rc=$?
  if [[ $rc -eq 2 && "$err" == *"$want"* ]]; then ok "check ${flags[*]} $file"; else bad "check $file: exit $rc: $err"; fi
done < "$root/tests/data/bad-scenes/expected.tsv"

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
