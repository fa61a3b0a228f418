#!/usr/bin/env bash
# Goldens of animated glTF samples at chosen times (issue 11): skins (CesiumMan, RiggedFigure),
# node animation (BoxAnimated) and morph targets (AnimatedMorphCube) posed with --time, each
# against a reviewed golden in tests/snapshots/animation. The CPU-reference tests
# (render.Skinning.*, render.Morph*) check the formulas; these catch anything else that changes
# the drawn pose (camera framing of the pose, shading of skinned normals, shadows).
# The samples live in ../shared (never in the repo): without them the test is skipped (exit 77).
set -euo pipefail
eclat=$1 root=$2 out=$3
shift 3
samples="$root/../shared/gltf-samples"
if [ ! -d "$samples" ]; then echo "skipped: no glTF samples at $samples"; exit 77; fi
samples=$(cd "$samples" && pwd)
mkdir -p "$out"
# The suite names the samples by absolute path (they are outside the project: --allow-path).
cat > "$out/animation.snapshots.json" <<JSON
{"options": {"size": "480x360"},
 "cases": [
  {"name": "CesiumMan-t0.5", "subject": "$samples/CesiumMan/glTF-Binary/CesiumMan.glb", "time": 0.5},
  {"name": "CesiumMan-t1.5", "subject": "$samples/CesiumMan/glTF-Binary/CesiumMan.glb", "time": 1.5},
  {"name": "RiggedFigure-t0.4", "subject": "$samples/RiggedFigure/glTF-Binary/RiggedFigure.glb", "time": 0.4},
  {"name": "BoxAnimated-t1.2", "subject": "$samples/BoxAnimated/glTF-Binary/BoxAnimated.glb", "time": 1.2},
  {"name": "AnimatedMorphCube-t0.6", "subject": "$samples/AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb", "time": 0.6}
 ]}
JSON
exec "$eclat" snapshot "$out/animation.snapshots.json" --goldens "$root/tests/snapshots" --out "$out/results" \
  --allow-path "$samples" "$@"
