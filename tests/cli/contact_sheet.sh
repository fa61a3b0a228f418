#!/usr/bin/env bash
# eclat contact-sheet: a folder of broken files gives exit 2, a sheet with one cell per file and
# an error line per broken file; a folder of good files (the Box sample, when ../shared has it)
# gives exit 0.
set -uo pipefail
eclat=$1 root=$2 out=$3
mkdir -p "$out"
bad="$root/tests/data/gltf-bad"
n=$(find "$bad" -name '*.gltf' -o -name '*.glb' | wc -l)
# One run: its stderr (one "eclat:" line per broken file) and its exit code.
"$eclat" contact-sheet "$bad" -o "$out/bad.png" --cell 64x48 >/dev/null 2>"$out/bad.err"
rc=$?
errors=$(grep -c "eclat: " "$out/bad.err")
[[ $rc -eq 2 ]] || { echo "FAIL: broken folder exit $rc (want 2)"; exit 1; }
[[ -s "$out/bad.png" ]] || { echo "FAIL: no sheet written for the broken folder"; exit 1; }
base_files=$(find "$bad" -name 'base.gltf' -o -name 'base.glb' | wc -l)
[[ $errors -eq $((n - base_files)) ]] || { echo "FAIL: $errors errors for $n files ($base_files valid)"; exit 1; }
box="$root/../shared/gltf-samples/Box"
if [[ -d "$box" ]]; then
  "$eclat" contact-sheet "$box" -o "$out/box.png" --cell 64x48 >/dev/null || { echo "FAIL: Box sheet"; exit 1; }
  [[ -s "$out/box.png" ]] || { echo "FAIL: no Box sheet"; exit 1; }
fi
echo "contact-sheet: 1 passed, 0 failed"
