#!/bin/bash
# The floors under a cold `eclat render MODEL.glb` on this machine (bench/README.md, "Cold start,
# where the time goes"): bench/cold_floors.sh MODEL.glb [RUNS]
# - decode: the GLB's JPEG images decoded by TurboJPEG as image_jpeg.cpp does, on 1 thread and
#   on every core (cold_floors/jpeg_floor.cpp), with glibc's huge-page malloc as eclat uses it;
# - context: a process that only makes a surfaceless EGL context on Mesa (cold_floors/context_floor.cpp);
# - start-up: `eclat --help` (dynamic loading, CLI set-up, exit).
# Each line: the wall ms of the best of RUNS runs and the CPU ms (task-clock) of that run.
set -euo pipefail
model=$1 runs=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
eclat=${ECLAT:-$here/../build/apps/eclat/eclat}
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
g++ -O2 -std=c++20 -o "$work/jpeg_floor" "$here/cold_floors/jpeg_floor.cpp" -lturbojpeg -pthread
g++ -O2 -std=c++20 -o "$work/context_floor" "$here/cold_floors/context_floor.cpp" -lEGL -lGL
python3 - "$model" "$work" <<'PY'
import json, struct, sys
b = open(sys.argv[1], 'rb').read()
n = struct.unpack('<I', b[12:16])[0]
gltf = json.loads(b[20:20 + n])
binary = 20 + n + 8
for i, image in enumerate(gltf.get('images', [])):
    if image.get('mimeType') != 'image/jpeg' or 'bufferView' not in image: continue
    view = gltf['bufferViews'][image['bufferView']]
    start = binary + view.get('byteOffset', 0)
    open(f'{sys.argv[2]}/image{i}.jpg', 'wb').write(b[start:start + view['byteLength']])
PY
best() {  # LABEL COMMAND...: the run with the best wall time of $runs, and its CPU (perf stat)
    local label=$1; shift
    for _ in $(seq "$runs"); do
        perf stat -x, -e task-clock,duration_time -o "$work/stat" "$@" >/dev/null 2>&1
        awk -F, '/task-clock/ { cpu = $1 } /duration_time/ { wall = $1 / 1e6 } END { printf "%.0f %.0f\n", wall, cpu }' "$work/stat"
    done | sort -n | head -1 | awk -v l="$label" '{ printf "%-44s wall %5d ms | cpu %5d ms\n", l, $1, $2 }'
}
jpegs=("$work"/image*.jpg)
echo "load average $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores, ${#jpegs[@]} JPEGs"
best "decode, 1 thread" env GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$work/jpeg_floor" 1 1 "${jpegs[@]}"
best "decode, $(nproc) threads" env GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$work/jpeg_floor" "$(nproc)" 1 "${jpegs[@]}"
best "EGL context only (process)" "$work/context_floor"
best "eclat --help (process)" "$eclat" --help
