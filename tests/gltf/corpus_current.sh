#!/bin/sh
# gltf.corpus_current: tests/data/gltf-corpus is what gen.py writes (no hand edits, no stale file).
# Usage: corpus_current.sh PROJECT_ROOT OUT_DIR
set -eu
root=$1 out=$2
corpus="$root/tests/data/gltf-corpus"
rm -rf "$out" && mkdir -p "$out"
python3 "$corpus/gen.py" "$out" >/dev/null
status=0
for f in "$out"/* "$corpus"/*.gltf "$corpus"/*.glb "$corpus"/*.bin; do
    name=$(basename "$f")
    if ! cmp -s "$out/$name" "$corpus/$name"; then
        echo "stale: $name differs from what gen.py writes (rerun python3 tests/data/gltf-corpus/gen.py)"
        status=1
    fi
done
[ $status -eq 0 ] && echo "$(ls "$out" | wc -l) corpus files current"
exit $status
