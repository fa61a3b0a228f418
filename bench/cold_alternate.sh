#!/bin/bash
# Cold `eclat render MODEL` (process start → PNG, 1280×720) of two binaries, alternating run by
# run so a busy machine slows both alike: bench/cold_alternate.sh A B MODEL [ROUNDS] [options...]
# (A, B: eclat binaries, e.g. /work/main/build/apps/eclat/eclat build/apps/eclat/eclat).
# Each run prints the binary (A|B), wall ms, process CPU ms (user + sys, all threads), page
# faults, the --timings phases and the load average; then the medians of wall and CPU per binary.
# Mesa's disk shader cache stays as it is (warm after the first run: the default).
set -euo pipefail
a=$1 b=$2 model=$3 rounds=${4:-5}
shift $(($# < 4 ? $# : 4))
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$a" render "$model" -o "$out/warm.png" --size 1280x720 "$@" >/dev/null  # untimed: page cache, shader cache
"$b" render "$model" -o "$out/warm.png" --size 1280x720 "$@" >/dev/null
for _ in $(seq "$rounds"); do
    for which in A B; do
        bin=$a
        [ "$which" = B ] && bin=$b
        load=$(cut -d' ' -f1 /proc/loadavg)
        log=$({ /usr/bin/time -f "time %e %U %S %R" "$bin" render "$model" -o "$out/$which.png" --size 1280x720 \
            --timings "$@" >/dev/null; } 2>&1)
        phases=$(grep -o 'timings (ms): .*' <<<"$log" | sed 's/timings (ms): //')
        awk -v w="$which" -v l="$load" -v p="$phases" '/^time/ {
            printf "%s wall %.0f ms | cpu %.0f ms | faults %d | %s | load %s\n", w, $2 * 1000, ($3 + $4) * 1000, $5, p, l }' <<<"$log"
    done
done | tee "$out/runs.txt"
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }
for which in A B; do
    wall=$(awk -v w="$which" '$1 == w { print $3 }' "$out/runs.txt" | median)
    cpu=$(awk -v w="$which" '$1 == w { print $7 }' "$out/runs.txt" | median)
    echo "$which: median wall $wall ms, median cpu $cpu ms over $rounds runs"
done
cmp -s "$out/A.png" "$out/B.png" && echo "A and B wrote the same PNG" || echo "A and B wrote DIFFERENT PNGs"
