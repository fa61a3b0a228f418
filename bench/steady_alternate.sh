#!/bin/bash
# Steady frames with and without the direct path, alternating run by run so a busy machine slows
# both alike: bench/steady_alternate.sh MODEL [ROUNDS] [eclat render options...]
# Prints one line per run: direct|full, the median ms/frame of `eclat render --frames 61
# --timings` (frames 2-61), the process CPU seconds (user + sys, all threads) and the load average.
set -euo pipefail
eclat=${ECLAT:-build/apps/eclat/eclat}
model=$1
rounds=${2:-5}
shift $(($# < 2 ? $# : 2))
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for _ in $(seq "$rounds"); do
    for mode in direct full; do
        flags=()
        [ "$mode" = full ] && flags=(--no-direct)
        load=$(cut -d' ' -f1 /proc/loadavg)
        log=$({ /usr/bin/time -f "cpu %U %S" "$eclat" render "$model" -o "$out/$mode.png" --size 1280x720 \
            --frames 61 --timings "${flags[@]}" "$@"; } 2>&1)
        median=$(grep -o 'median [0-9.]* ms' <<<"$log" | cut -d' ' -f2)
        cpu=$(awk '/^cpu/ {print $2 + $3}' <<<"$log")
        echo "$mode $median ms/frame | cpu $cpu s | load $load"
    done
done
