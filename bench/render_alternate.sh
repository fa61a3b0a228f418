#!/bin/bash
# Steady frames of one render with and without FLAG (e.g. --no-direct, --no-shader-variants),
# alternating run by run so a busy machine slows both alike:
# bench/render_alternate.sh FLAG MODEL [ROUNDS] [eclat render options...]
# Prints one line per run: default|FLAG, the median ms/frame of `eclat render --frames N --timings`
# (N = $FRAMES, default 21; frames 2..N), the first frame (it compiles what the frame needs), the
# shaders phase, the process CPU seconds (user + sys, all threads) and the load average.
# MESA_SHADER_CACHE_DISABLE=true measures compiles without Mesa's disk cache.
set -euo pipefail
eclat=${ECLAT:-build/apps/eclat/eclat}
flag=$1
model=$2
rounds=${3:-5}
shift $(($# < 3 ? $# : 3))
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for _ in $(seq "$rounds"); do
    for mode in default "$flag"; do
        flags=()
        [ "$mode" = "$flag" ] && flags=("$flag")
        load=$(cut -d' ' -f1 /proc/loadavg)
        log=$({ /usr/bin/time -f "cpu %U %S" "$eclat" render "$model" -o "$out/run.png" --size 1280x720 \
            --frames "${FRAMES:-21}" --timings "${flags[@]}" "$@"; } 2>&1)
        median=$(grep -o 'median [0-9.]* ms' <<<"$log" | cut -d' ' -f2)
        shaders=$(grep -o 'shaders [0-9.]*' <<<"$log" | cut -d' ' -f2)
        draw=$(grep -o '| draw [0-9.]*' <<<"$log" | cut -d' ' -f3)
        cpu=$(awk '/^cpu/ {print $2 + $3}' <<<"$log")
        echo "$mode $median ms/frame | first frame $draw ms | shaders $shaders ms | cpu $cpu s | load $load"
    done
done
