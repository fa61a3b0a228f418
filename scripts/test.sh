#!/usr/bin/env bash
# Every test, from a fresh Debian 12 machine: install what is missing, build everything, run
# the unit, render (llvmpipe forced), snapshot and windowed (Xvfb) tests through CTest, then
# the bad-input tests again under ASan + UBSan (scripts/test-sanitizers.sh, build-asan/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
export GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1
ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)" --timeout 600
bash "$root/scripts/test-sanitizers.sh"
