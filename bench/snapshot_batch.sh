#!/usr/bin/env bash
# ms per snapshot of `eclat snapshot` on two 20-case batches at 1280x720 (issue 14's targets):
#   repeated: DamagedHelmet, NormalTangentMirrorTest, WaterBottle, FlightHelmet, five cases each
#   distinct: 20 different glTF sample files
# Each batch is a suite file in a scratch folder; one untimed --update run writes its goldens
# (and fills Mesa's shader cache), then RUNS timed runs compare against them (all PASS).
# Prints wall ms per snapshot for each run (the whole process: start, context, loads, renders,
# compares, exit), CPU ms per snapshot (user + system of the process and its workers; the system
# part alone too), and the medians. Usage: bench/snapshot_batch.sh ECLAT [RUNS] [extra snapshot flags]
set -euo pipefail
eclat=$(realpath "$1"); runs=${2:-3}; shift $(( $# >= 2 ? 2 : 1 ))
root=$(cd "$(dirname "$0")/.." && pwd)
samples="$root/../shared/gltf-samples"
[[ -d "$samples" ]] || { echo "skipped: no glTF samples at $samples"; exit 77; }
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

suite() {  # suite FILE NAME=SUBJECT...
  local file=$1; shift
  { echo '{"options": {"size": "1280x720"}, "cases": ['
    local sep=""
    for pair in "$@"; do printf '%s{"name": "%s", "subject": "%s"}\n' "$sep" "${pair%%=*}" "$samples/${pair#*=}"; sep=","; done
    echo ']}'; } > "$file"
}
repeated=()
for i in 1 2 3 4 5; do
  repeated+=("helmet-$i=DamagedHelmet/glTF-Binary/DamagedHelmet.glb"
             "mirror-$i=NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb"
             "bottle-$i=WaterBottle/glTF/WaterBottle.gltf"
             "flight-$i=FlightHelmet/glTF/FlightHelmet.gltf")
done
distinct=()
for f in DamagedHelmet/glTF-Binary/DamagedHelmet.glb NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb \
         WaterBottle/glTF/WaterBottle.gltf FlightHelmet/glTF/FlightHelmet.gltf Avocado/glTF-Draco/Avocado.glb \
         AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb Box/glTF-Binary/Box.glb BoxTextured/glTF-Binary/BoxTextured.glb \
         CesiumMan/glTF-Binary/CesiumMan.glb CornellBox/glTF-Binary/CornellBox.glb Cubes/glTF-Binary/Cubes.glb \
         Duck/glTF-Binary/Duck.glb MultiUVTest/glTF-Binary/MultiUVTest.glb NormalTangentTest/glTF-Binary/NormalTangentTest.glb \
         OrientationTest/glTF-Binary/OrientationTest.glb TextureCoordinateTest/glTF-Binary/TextureCoordinateTest.glb \
         TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb TextureTransformTest/glTF/TextureTransformTest.gltf \
         2CylinderEngine/glTF-Draco/2CylinderEngine.gltf VertexColorTest/glTF-Binary/VertexColorTest.glb; do
  distinct+=("$(basename "${f%.*}")=$f")
done
suite "$work/repeated.snapshots.json" "${repeated[@]}"
suite "$work/distinct.snapshots.json" "${distinct[@]}"

for batch in repeated distinct; do
  "$eclat" snapshot "$work/$batch.snapshots.json" --goldens "$work/goldens" --out "$work/out" --update "$@" > /dev/null
  times=() cpu=() sys=()
  for ((r = 0; r < runs; ++r)); do
    start=$(date +%s%N)
    /usr/bin/time -f '%U %S' -o "$work/time.txt" \
      "$eclat" snapshot "$work/$batch.snapshots.json" --goldens "$work/goldens" --out "$work/out" --json "$@" \
      > "$work/$batch.json" 2> /dev/null || { echo "$batch: not every case passed:"; jq -r '.cases[]|select(.status!="PASS")|.name+" "+.status+" "+.message' "$work/$batch.json"; exit 1; }
    end=$(date +%s%N)
    n=$(jq '.total' "$work/$batch.json")
    times+=("$(( (end - start) / 1000000 / n ))")
    # CPU (user + system, every thread and worker) per snapshot: less sensitive to the load than wall.
    cpu+=("$(awk -v n="$n" '{ printf "%d", ($1 + $2) * 1000 / n }' "$work/time.txt")")
    # System time alone: what first touches of fresh pages cost. On a VM that hands freed pages
    # back to its host it triples after a pause (bench/README.md, "Quiet, after the session-12
    # merges"), so a run that follows a pause shows here.
    sys+=("$(awk -v n="$n" '{ printf "%d", $2 * 1000 / n }' "$work/time.txt")")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  cpu_median=$(printf '%s\n' "${cpu[@]}" | sort -n | sed -n "$(( (runs + 1) / 2 ))p")
  echo "$batch: $n snapshots at 1280x720, wall ms/snapshot per run: ${times[*]}; median $median;" \
       "CPU ms/snapshot: ${cpu[*]}; median $cpu_median (of it system: ${sys[*]}) (load $(cut -d' ' -f1 /proc/loadavg))"
done
