#!/usr/bin/env bash
# Peak RSS of `eclat snapshot` over 10 cases and over 400 (issue 16: memory stays flat over long
# runs; target: the 400-case peak within 5 % of the 10-case peak). Each case is a copy of a lab
# scene (its texture decodes and uploads per case; the renderer's per-pipeline cache is shared), so
# only per-case state that is never released could grow. Usage: bench/snapshot_rss.sh [BUILD_DIR] [SMALL] [LARGE] [SIZE]
# ECLAT_RSS_EXTRA adds flags to every snapshot run here (a diagnostic, e.g. "--cache-mib 0" or "-j 2").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath "${1:-$root/build}")
small=${2:-10} large=${3:-400} size=${4:-64x64}
eclat=$build/apps/eclat/eclat
work=$(mktemp -d /tmp/eclat-rss-XXXXXX)
trap 'rm -rf "$work"' EXIT
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
make_cases() {  # N DIR: a project of N copies of scenes/lab/phong.json (a textured sphere, one light)
  # The copies keep their relative paths (../pipelines, ../../assets), so the project holds what
  # they name: path confinement allows nothing else. snapshot skips the pipelines/ folder.
  mkdir -p "$2/.git" "$2/scenes/lab" "$2/scenes/pipelines" "$2/assets/textures/rock"
  for i in $(seq 1 "$1"); do cp "$root/scenes/lab/phong.json" "$2/scenes/lab/case-$i.json"; done
  cp "$root/assets/textures/rock/basecolor.png" "$2/assets/textures/rock/"
  cp -r "$root/scenes/pipelines/." "$2/scenes/pipelines/"
}
peak_kb() {  # CASES_DIR → max RSS in KiB of one snapshot run (goldens written by --update)
  /usr/bin/time -f '%M' -o "$1/time.txt" "$eclat" snapshot "$1/scenes" --goldens "$1/goldens" --update --size "$size" \
    --out "$1/out" ${ECLAT_RSS_EXTRA:-} >/dev/null 2>"$1/err.txt" || { cat "$1/err.txt" >&2; exit 2; }
  tail -n1 "$1/time.txt"
}
make_cases "$small" "$work/small"
make_cases "$large" "$work/large"
# Goldens first (--update), then the measured runs compare against them, as CI does.
peak_kb "$work/small" >/dev/null
peak_kb "$work/large" >/dev/null
measure() {
  /usr/bin/time -f '%M %e' -o "$1/time.txt" "$eclat" snapshot "$1/scenes" --goldens "$1/goldens" --size "$size" \
    --out "$1/out" ${ECLAT_RSS_EXTRA:-} >/dev/null 2>"$1/err.txt" || { cat "$1/err.txt" >&2; exit 2; }
  tail -n1 "$1/time.txt"
}
read -r s_kb s_s < <(measure "$work/small")
read -r l_kb l_s < <(measure "$work/large")
growth=$(awk -v a="$s_kb" -v b="$l_kb" 'BEGIN { printf "%.1f", (b - a) * 100.0 / a }')
echo "snapshot $small cases: peak RSS ${s_kb} KiB (${s_s} s)"
echo "snapshot $large cases: peak RSS ${l_kb} KiB (${l_s} s)"
echo "growth: ${growth} % (target <= 5 %)"
