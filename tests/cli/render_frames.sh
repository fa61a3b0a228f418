#!/usr/bin/env bash
# eclat render --frames N: the image is the last of N frames (equal to a one-frame render: the
# scene is static and the renderer deterministic), --timings adds one line "eclat: frames N |
# median X ms | min Y ms | max Z ms" with min <= median <= max, and a bad count is exit 2.
set -uo pipefail
eclat=$1 scene=$2 out=$3
mkdir -p "$out"
"$eclat" render "$scene" -o "$out/one.png" --size 160x90 >/dev/null || { echo "FAIL: one-frame render"; exit 1; }
"$eclat" render "$scene" -o "$out/five.png" --size 160x90 --frames 5 --timings >/dev/null 2>"$out/five.err" ||
  { echo "FAIL: --frames 5 render"; cat "$out/five.err"; exit 1; }
cmp -s "$out/one.png" "$out/five.png" || { echo "FAIL: the fifth frame differs from a one-frame render"; exit 1; }
line=$(grep '^eclat: frames ' "$out/five.err")
[[ $line =~ ^eclat:\ frames\ 5\ \|\ median\ ([0-9.]+)\ ms\ \|\ min\ ([0-9.]+)\ ms\ \|\ max\ ([0-9.]+)\ ms$ ]] ||
  { echo "FAIL: frames line '$line'"; exit 1; }
med=${BASH_REMATCH[1]} min=${BASH_REMATCH[2]} max=${BASH_REMATCH[3]}
awk -v a="$min" -v b="$med" -v c="$max" 'BEGIN { exit !(a <= b && b <= c && a > 0) }' ||
  { echo "FAIL: min $min, median $med, max $max out of order"; exit 1; }
grep -q '^eclat: timings (ms): ' "$out/five.err" || { echo "FAIL: the timings line is gone"; exit 1; }
# Without --timings there is no frames line; a count of 0 is refused.
"$eclat" render "$scene" -o "$out/quiet.png" --size 160x90 --frames 3 >/dev/null 2>"$out/quiet.err" || { echo "FAIL: quiet"; exit 1; }
grep -q 'frames' "$out/quiet.err" && { echo "FAIL: frames line without --timings"; exit 1; }
"$eclat" render "$scene" -o "$out/zero.png" --size 160x90 --frames 0 >/dev/null 2>&1
rc=$?
[[ $rc -eq 2 ]] || { echo "FAIL: --frames 0 exit $rc (want 2)"; exit 1; }
echo "render --frames: 1 passed, 0 failed"
