#!/usr/bin/env bash
# ms per patch of eclat-editor's world update (issue 13 item 4): a script of N edits of one
# material value on a scene, each followed by one frame; the editor rebuilds the world from the
# document's text after each (there is no incremental path yet), and --report gives the builds'
# count and total time, measured around LiveScene::reload (parse, load, upload).
# Usage: bench/editor_patch.sh [EDITOR=build/editor/app/eclat-editor] [SCENE=scenes/showcase.json]
#        [POINTER=/materials/rock/phong/kd] [N=20]
set -euo pipefail
editor=${1:-build/editor/app/eclat-editor}
scene=${2:-scenes/showcase.json}
pointer=${3:-/materials/rock/phong/kd}
n=${4:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{
  echo "["
  for ((i = 0; i < n; ++i)); do
    sep=$([ "$i" -lt $((n - 1)) ] && echo "," || true)
    echo "{\"op\": \"replace\", \"path\": \"$pointer\", \"value\": 0.$((50 + i % 40))}$sep"
  done
  echo "]"
} >"$work/actions.json"
xvfb-run -a -s '-screen 0 1280x800x24' "$editor" "$scene" --script "$work/actions.json" --size 1280x720 \
  --report "$work/report.json" --quit >/dev/null
python3 - "$work/report.json" "$scene" "$n" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["rebuilds"]
print(f"{sys.argv[2]}: {r['count']} world rebuilds for {sys.argv[3]} patches, "
      f"{r['total_ms'] / max(1, r['count']):.1f} ms per rebuild (last {r['last_ms']:.1f} ms)")
PY
