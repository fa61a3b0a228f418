#!/usr/bin/env bash
# `eclat view --frames N --time T` advances the animation exactly 1/60 s per frame: its last
# frame (at T + (N − 1)/60) equals `eclat render --time` of that time; and the window differs
# from the first frame's pose (so a viewer that never advanced would fail).
set -euo pipefail
eclat=$1 scene=$2 out=$3
mkdir -p "$out"
size=320x180
xvfb-run -a -s "-screen 0 1024x768x24" "$eclat" view "$scene" --size "$size" --frames 31 --time 0.25 \
  --screenshot "$out/window.png"
"$eclat" render "$scene" --no-direct --size "$size" --time 0.75 -o "$out/at-0.75.png" >/dev/null
"$eclat" render "$scene" --no-direct --size "$size" --time 0.25 -o "$out/at-0.25.png" >/dev/null
idiff -fail 0 -failpercent 0 "$out/window.png" "$out/at-0.75.png"
if idiff -fail 0 -failpercent 0 "$out/window.png" "$out/at-0.25.png" >/dev/null; then
  echo "the window still shows the first frame's pose"; exit 1
fi
