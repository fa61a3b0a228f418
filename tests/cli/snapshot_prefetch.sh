#!/usr/bin/env bash
# The worker's scene prefetch (docs/snapshots.md "Speed"): a file loaded ahead on a thread of
# the worker, while the cases before it draw, gives the same run as loading it when its case
# comes (--no-prefetch): byte-identical renders (--update into two golden folders), the same
# statuses, comparison numbers and error messages, with -j 1 and -j 2; and the prefetch is used
# (`prefetched` in --json) for every subject after the first on each worker.
set -uo pipefail
eclat=$(realpath "$1") root=$(realpath "$2") work=$3
command -v jq >/dev/null || { echo "skipped: no jq (scripts/install-deps.sh installs it)"; exit 77; }
rm -rf "$work"; mkdir -p "$work"
fail=0 pass=0
check() {  # check NAME CONDITION-EXIT-STATUS [detail]
  if [[ $2 -eq 0 ]]; then pass=$((pass+1)); echo "PASS $1"; else fail=$((fail+1)); echo "FAIL $1 ${3:-}"; fi
}
# Four subjects, interleaved as a repeated batch is, and a broken one in the middle: the
# runner groups each subject's cases on one worker and hints the next subject to load.
phong="$root/scenes/lab/phong.json" glb="$root/assets/blender/eclat_lab.glb"
shadows="$root/scenes/lab/shadows.json" maps="$root/scenes/lab/all-maps.json"
broken="$root/tests/data/bad-scenes/syntax-error.json"
cat > "$work/batch.snapshots.json" <<JSON
{
  "options": {"size": "96x54"},
  "cases": [
    {"name": "phong-1", "subject": "$phong"}, {"name": "model-1", "subject": "$glb"},
    {"name": "shadows-1", "subject": "$shadows"}, {"name": "broken", "subject": "$broken"},
    {"name": "maps-1", "subject": "$maps"}, {"name": "phong-2", "subject": "$phong", "view": "normal"},
    {"name": "model-2", "subject": "$glb", "view": "diffuse"}, {"name": "shadows-2", "subject": "$shadows"},
    {"name": "maps-2", "subject": "$maps", "no-ao": true}
  ]
}
JSON
run() { "$eclat" snapshot "$work/batch.snapshots.json" --out "$work/out" --json "$@" 2>/dev/null; }
key='[.cases[] | {name, status, message, comparison}]'

for jobs in 1 2; do
  run --goldens "$work/g-ahead-$jobs" --update -j $jobs > "$work/ahead-$jobs.json"
  run --goldens "$work/g-plain-$jobs" --update -j $jobs --no-prefetch > "$work/plain-$jobs.json"
  same=0
  for f in "$work/g-plain-$jobs"/batch/*.png; do cmp -s "$f" "$work/g-ahead-$jobs/batch/$(basename "$f")" || same=1; done
  n=$(ls "$work/g-ahead-$jobs"/batch/*.png 2>/dev/null | wc -l)
  check "-j $jobs: 8 renders, byte-identical with and without the prefetch" $([[ $same -eq 0 && $n -eq 8 ]]; echo $?) "n=$n"
  msg() { jq -r '.cases[] | select(.name == "batch/broken") | .status + " " + .message' "$1"; }
  check "-j $jobs: the broken file is ERROR with the same message" \
    $([[ "$(msg "$work/ahead-$jobs.json")" == "$(msg "$work/plain-$jobs.json")" && "$(msg "$work/ahead-$jobs.json")" == ERROR*syntax-error.json:* ]]; echo $?) \
    "'$(msg "$work/ahead-$jobs.json")' vs '$(msg "$work/plain-$jobs.json")'"
  # Compare against the goldens written without the prefetch: same statuses and numbers.
  run --goldens "$work/g-plain-$jobs" -j $jobs | jq -c "$key" > "$work/cmp-ahead-$jobs.txt"
  run --goldens "$work/g-plain-$jobs" -j $jobs --no-prefetch | jq -c "$key" > "$work/cmp-plain-$jobs.txt"
  check "-j $jobs: same statuses and numbers" $(cmp -s "$work/cmp-ahead-$jobs.txt" "$work/cmp-plain-$jobs.txt"; echo $?) \
    "$(diff "$work/cmp-ahead-$jobs.txt" "$work/cmp-plain-$jobs.txt")"
  check "-j $jobs: every case passes (but the broken one)" \
    $([[ $(jq '[.[] | select(.status == "PASS")] | length' "$work/cmp-ahead-$jobs.txt") -eq 8 ]]; echo $?)
  prefetched=$(jq '[.cases[] | select(.prefetched)] | length' "$work/ahead-$jobs.json")
  check "-j $jobs: --no-prefetch loads nothing ahead" $([[ $(jq '[.cases[] | select(.prefetched)] | length' "$work/plain-$jobs.json") -eq 0 ]]; echo $?)
  # -j 1: the first case of each of the five subjects comes from the prefetch (the first one
  # too: it loads while the context starts). -j 2: at least the subjects after each worker's first.
  want=$([[ $jobs -eq 1 ]] && echo 4 || echo 2)
  check "-j $jobs: subjects loaded ahead ($prefetched of 5, at least $want; the broken one is a failed load)" $([[ $prefetched -ge $want ]]; echo $?)
done
# Textures uploaded while a prefetched load still decodes (its image handoff, served by the
# case that waits for it): byte-identical to uploading them with the scene. Big images make the
# first case's load outlast the context and programs, so some usually arrive that way; how many
# is reported, not asserted (it depends on the machine's load).
samples="$root/../shared/gltf-samples"
if [[ -d "$samples" ]]; then
  cat > "$work/big.snapshots.json" <<JSON
{
  "options": {"size": "160x90"},
  "cases": [
    {"name": "helmet", "subject": "$samples/DamagedHelmet/glTF-Binary/DamagedHelmet.glb"},
    {"name": "bottle", "subject": "$samples/WaterBottle/glTF/WaterBottle.gltf"},
    {"name": "helmet-normal", "subject": "$samples/DamagedHelmet/glTF-Binary/DamagedHelmet.glb", "view": "normal"},
    {"name": "bottle-diffuse", "subject": "$samples/WaterBottle/glTF/WaterBottle.gltf", "view": "diffuse"}
  ]
}
JSON
  big() { "$eclat" snapshot "$work/big.snapshots.json" --out "$work/out" --json "$@" 2>/dev/null; }
  big --goldens "$work/g-big-ahead" --update > "$work/big-ahead.json"
  big --goldens "$work/g-big-plain" --update --no-prefetch > "$work/big-plain.json"
  same=0
  for f in "$work/g-big-plain"/big/*.png; do cmp -s "$f" "$work/g-big-ahead/big/$(basename "$f")" || same=1; done
  n=$(ls "$work/g-big-ahead"/big/*.png 2>/dev/null | wc -l)
  early=$(jq '[.cases[].phases.earlyTextures] | add' "$work/big-ahead.json")
  check "glTF samples: 4 renders byte-identical with textures uploaded while loading ($early) and without" \
    $([[ $same -eq 0 && $n -eq 4 ]]; echo $?) "n=$n"
else
  echo "(no glTF samples at $samples: the handoff checks are left out)"
fi
echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
