#!/usr/bin/env bash
# Configures and builds Éclat into build/ (Release). Extra arguments are CMake targets.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ $# -gt 0 ]; then
  for t in "$@"; do cmake --build "$root/build" --parallel "$(nproc)" --target "$t"; done
else
  cmake --build "$root/build" --parallel "$(nproc)"
fi
