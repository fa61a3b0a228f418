#!/usr/bin/env bash
# Snapshot test of the glTF samples listed in tests/gltf-samples.txt against reviewed goldens.
# The samples live in ../shared (never in the repo): without them the test is skipped (exit 77).
set -euo pipefail
eclat=$1 root=$2 out=$3
samples="$root/../shared/gltf-samples"
if [ ! -d "$samples" ]; then echo "skipped: no glTF samples at $samples"; exit 77; fi
files=()
while read -r line; do
  [[ -z "$line" || "$line" == \#* ]] && continue
  files+=("$samples/$line")
done < "$root/tests/gltf-samples.txt"
shift 3
exec "$eclat" snapshot "${files[@]}" --goldens "$root/tests/snapshots/gltf-samples" --out "$out" "$@"
