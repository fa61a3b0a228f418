#!/usr/bin/env bash
# `eclat view` in a real (Xvfb) window, read back after one frame, must equal `eclat render`
# of the same scene and size: the window path and the headless path share everything above
# the platform layer.
set -euo pipefail
eclat=$1 scene=$2 out=$3
mkdir -p "$out"
size=320x180
xvfb-run -a -s "-screen 0 1024x768x24" "$eclat" view "$scene" --size "$size" --frames 1 --screenshot "$out/window.png"
# A window draws the full graph (its back buffer takes no depth texture), so the headless side
# does too: the direct path agrees within 1/255, this test wants equality.
"$eclat" render "$scene" --size "$size" -o "$out/headless.png" --no-direct >/dev/null
# idiff (OpenImageIO): -fail 0 means any differing channel value fails.
idiff -fail 0 -failpercent 0 "$out/window.png" "$out/headless.png"
