#!/usr/bin/env bash
# A pass-graph edit in a running `eclat view`, whose scene freed its CPU copies after the upload
# (LiveSceneOptions::release_cpu_copies): `view --frames N --watch --screenshot` on a copy of
# scenes/lab/phong.json with its pipeline copied beside it; mid-run the pipeline's tone-map part
# gains "exposure": -1.5 (saved by rename). The view reloads only the pass graph (the new renderer takes
# the old one's upload: there are no copies to upload again), and its last frame equals a fresh
# `eclat render` of the edited files, and differs from the render before the edit.
set -euo pipefail
eclat=$1 repo=$2 out=$3
if [[ -z "${ECLAT_UNDER_XVFB:-}" ]]; then
  ECLAT_UNDER_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
source "$(dirname "$0")/view_watch.sh"
rm -rf "$out" && mkdir -p "$out/pipelines"
cp -r "$repo/scenes/pipelines/." "$out/pipelines/"
# The edit goes into an included part: the pipeline file itself is one of the scene's files too
# (the scene names it), and editing it reloads the scene as well.
scene=$out/scene.json pipeline=$out/pipelines/parts/tonemap.json
# Relative to the scene: confinement (docs/security.md) refuses absolute paths; the test folder
# is under the build tree, so the repository is its project root.
python3 - "$repo" "$out" <<'PY'
import json, os, pathlib, sys
repo, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
scene = json.loads((repo / "scenes/lab/phong.json").read_text())
scene["pipeline"] = "pipelines/forward.json"
scene["materials"]["rock"]["baseColorTexture"] = os.path.relpath(repo / "assets/textures/rock/basecolor.png", out)
(out / "scene.json").write_text(json.dumps(scene, indent=1))
PY
size=160x90
log=$out/view.log
same() { idiff -fail 0 -failpercent 0 "$1" "$2" >/dev/null; }
headless() { "$eclat" render "$scene" --no-direct --size "$size" -o "$out/$1.png" >/dev/null; }
headless before-edit

start_watching_view "$log" "$scene" --size "$size" --frames 1800 --watch --screenshot "$out/edited.png"
edit_json_by_rename "$pipeline" 'doc["exposure"] = -1.5'
finish_view "$log"
grep -q "eclat view: reloaded pipeline" "$log" || {
  echo "FAIL: the pass-graph edit did not reload the pipeline alone (or the run ended first: raise frames):"; cat "$log"; exit 1
}
! grep -q "eclat: error:" "$log" || { echo "FAIL: the reload reported an error:"; cat "$log"; exit 1; }

headless after-edit
same "$out/edited.png" "$out/after-edit.png" || {
  echo "FAIL: after the pass-graph edit the view differs from eclat render"; idiff "$out/edited.png" "$out/after-edit.png" || true; exit 1
}
! same "$out/after-edit.png" "$out/before-edit.png" || { echo "FAIL: the exposure edit did not change the image"; exit 1; }
echo "pass-graph edit with the scene's copies freed: the view's last frame equals eclat render of the edited files"
