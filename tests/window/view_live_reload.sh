#!/usr/bin/env bash
# Live reload in a running `eclat view` (Xvfb), read back with --screenshot-on-signal:
#   a copy of scenes/lab/phong.json with its pipeline and shaders copied beside it;
#   change the material colour (written in place)  → the next screenshot changes and equals
#                                                     `eclat render` of the edited file;
#   break the file (syntax error)                   → the error, naming the file, is printed and
#                                                     the screenshot is the old image;
#   fix it with another colour (saved by rename)    → the new image, equal to `eclat render`;
#   break a shader (#error), then restore it        → the error names the shader, the image
#                                                     stays, and the restored shader reloads.
set -euo pipefail
eclat=$1 repo=$2 out=$3
if [[ -z "${ECLAT_UNDER_XVFB:-}" ]]; then
  ECLAT_UNDER_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
rm -rf "$out" && mkdir -p "$out/pipelines" "$out/shaders"
cp -r "$repo/scenes/pipelines/." "$out/pipelines/"
cp -r "$repo/shaders/." "$out/shaders/"
scene=$out/scene.json
# Programs name shipped shaders ("phong.frag"); point them at the copies ("../shaders/...",
# relative to the pipeline file) so a shader edit here reaches the running view.
python3 - "$repo" "$out" <<'PY'
import json, pathlib, sys
repo, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
for part in (out / "pipelines").rglob("*.json"):
    doc = json.loads(part.read_text())
    for program in doc.get("programs", {}).values():
        for stage in ("vertex", "tessControl", "tessEval", "geometry", "fragment"):
            if stage in program:
                program[stage] = "../shaders/" + program[stage]
    part.write_text(json.dumps(doc, indent=1))
scene = json.loads((repo / "scenes/lab/phong.json").read_text())
scene["pipeline"] = "pipelines/forward.json"
rock = scene["materials"]["rock"]
# Relative to the scene: confinement (docs/security.md) refuses absolute paths; the test folder
# is under the build tree, so the repository is its project root.
import os
rock["baseColorTexture"] = os.path.relpath(repo / "assets/textures/rock/basecolor.png", out)
rock["baseColor"] = [1, 1, 1, 1]
(out / "scene.json").write_text(json.dumps(scene, indent=1))
(out / "template.json").write_text(json.dumps(scene, indent=1))
PY
set_colour() {  # set_colour R G B [rename]: the scene with this base colour, in place or by rename
  python3 - "$scene" "$1" "$2" "$3" "${4:-}" <<'PY'
import json, os, sys
path, r, g, b, mode = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
doc = json.load(open(os.path.join(os.path.dirname(path), "template.json")))
doc["materials"]["rock"]["baseColor"] = [r, g, b, 1]
text = json.dumps(doc, indent=1)
if mode == "rename":  # as vim and most editors save: a new file renamed over the old one
    open(path + ".tmp", "w").write(text)
    os.replace(path + ".tmp", path)
else:
    open(path, "w").write(text)
PY
}

log=$out/view.log
size=320x180
"$eclat" view "$scene" --size "$size" --screenshot-on-signal "$out/shot.png" 2>"$log" &
pid=$!
trap 'kill $pid 2>/dev/null || true; wait $pid 2>/dev/null || true' EXIT

count() { grep -c -- "$1" "$log" || true; }
wait_count() {  # wait_count PATTERN N: until the log has N lines matching PATTERN
  for _ in $(seq 600); do
    [[ $(count "$1") -ge $2 ]] && return 0
    kill -0 $pid 2>/dev/null || { echo "eclat view exited early:"; cat "$log"; exit 1; }
    sleep 0.1
  done
  echo "timed out waiting for $2 × '$1' in the log:"; cat "$log"; exit 1
}
shot() {  # shot NAME: a screenshot of the running view as $out/NAME.png
  local n; n=$(count "eclat view: saved")
  kill -USR1 $pid
  wait_count "eclat view: saved" $((n + 1))
  cp "$out/shot.png" "$out/$1.png"
}
same() { idiff -fail 0 -failpercent 0 "$1" "$2" >/dev/null; }
headless() { "$eclat" render "$scene" --no-direct --size "$size" -o "$out/$1.png" >/dev/null; }

wait_count "eclat view: watching" 1
shot before

set_colour 0.2 0.9 0.2
wait_count "eclat view: reloaded" 1
shot green
headless green-headless
! same "$out/before.png" "$out/green.png" || { echo "FAIL: the colour edit did not change the image"; exit 1; }
same "$out/green.png" "$out/green-headless.png" || { echo "FAIL: after the edit the view differs from eclat render"; exit 1; }

errors=$(count "eclat: error:")
sed -i '$ d' "$scene"  # drop the closing brace: a syntax error
wait_count "eclat: error:" $((errors + 1))
grep -q "eclat: error: .*scene.json:[0-9]*:[0-9]*" "$log" || { echo "FAIL: the error does not name scene.json:line:col"; cat "$log"; exit 1; }
shot broken
same "$out/green.png" "$out/broken.png" || { echo "FAIL: a bad edit changed the image"; exit 1; }

set_colour 0.9 0.3 0.1 rename
wait_count "eclat view: reloaded" 2
shot fixed
headless fixed-headless
same "$out/fixed.png" "$out/fixed-headless.png" || { echo "FAIL: after the fix the view differs from eclat render"; exit 1; }
! same "$out/green.png" "$out/fixed.png" || { echo "FAIL: the fix did not change the image"; exit 1; }

cp "$out/shaders/tonemap.frag" "$out/tonemap.frag.orig"
errors=$(count "eclat: error:")
echo '#error live reload test' >>"$out/shaders/tonemap.frag"
wait_count "eclat: error:" $((errors + 1))
grep "eclat: error:" "$log" | tail -1 | grep -q "tonemap.frag" || { echo "FAIL: the shader error does not name tonemap.frag"; cat "$log"; exit 1; }
shot shader-broken
same "$out/fixed.png" "$out/shader-broken.png" || { echo "FAIL: a broken shader changed the image"; exit 1; }
cp "$out/tonemap.frag.orig" "$out/shaders/tonemap.frag"
wait_count "eclat view: reloaded pipeline" 1
shot shader-fixed
same "$out/fixed.png" "$out/shader-fixed.png" || { echo "FAIL: the restored shader draws another image"; exit 1; }
echo "live reload: colour edit, bad edit, fix by rename, shader break and restore all as expected"
