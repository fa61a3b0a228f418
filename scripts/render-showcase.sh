#!/usr/bin/env bash
# The main job, from a fresh Debian 12 machine: install what is missing, build, and render the
# default showcase scene headless (EGL, no X server) to out/showcase.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh" eclat
mkdir -p "$root/out"
"$root/build/apps/eclat/eclat" render "$root/scenes/showcase.json" -o "$root/out/showcase.png" --size 1280x720
echo "rendered: $root/out/showcase.png"
