#!/bin/sh
# gltf.validator_reports_current: reruns Khronos' glTF-Validator on the corpus and fails if the
# committed validator-reports.json differs. Skipped (77) without node or without the npm package
# (cd tools/gltf-corpus && npm ci): CI reads the committed reports instead.
set -eu
root=$1
if ! command -v node >/dev/null 2>&1 || [ ! -d "$root/tools/gltf-corpus/node_modules/gltf-validator" ]; then
    echo "skipped: gltf-validator not installed (cd tools/gltf-corpus && npm ci)"
    exit 77
fi
node "$root/tools/gltf-corpus/validate.mjs" --check
