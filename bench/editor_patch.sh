#!/usr/bin/env bash
# ms per world update of eclat-editor after a patch (issue 13 item 1): a script of N pairs of
# edits on a scene, each followed by one frame. The first of each pair changes POINTER (a
# material value by default; a .../translation gets a vector), a cheap edit the editor applies
# to the world in place; the second rewrites the scene's "description" (the same text), which
# is no piece of the world (scene/scene_patch.hpp) and so rebuilds it from the document's text as
# every patch did before: parse, load, upload. --report gives each path's count and total time.
# Usage: bench/editor_patch.sh [EDITOR=build/editor/app/eclat-editor] [SCENE=scenes/showcase.json]
#        [POINTER=/materials/rock/phong/kd] [N=20]
set -euo pipefail
editor=${1:-build/editor/app/eclat-editor}
scene=${2:-scenes/showcase.json}
pointer=${3:-/materials/rock/phong/kd}
n=${4:-20}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
description=$(python3 -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1])).get("description", "")))' "$scene")
{
  echo "["
  for ((i = 0; i < n; ++i)); do
    sep=$([ "$i" -lt $((n - 1)) ] && echo "," || true)
    value="0.$((50 + i % 40))"
    case "$pointer" in */translation) value="[0.$((10 + i % 80)), 1, 0]" ;; esac
    echo "{\"op\": \"replace\", \"path\": \"$pointer\", \"value\": $value},"
    echo "{\"op\": \"add\", \"path\": \"/description\", \"value\": $description}$sep"
  done
  echo "]"
} >"$work/actions.json"
xvfb-run -a -s '-screen 0 1280x800x24' "$editor" "$scene" --script "$work/actions.json" --size 1280x720 \
  --report "$work/report.json" --quit >/dev/null
python3 - "$work/report.json" "$scene" "$n" "$pointer" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
inc, full = report["incremental"], report["rebuilds"]
print(f"{sys.argv[2]}: {inc['count']} updates in place ({sys.argv[4]}), "
      f"{inc['total_ms'] / max(1, inc['count']):.2f} ms each (last {inc['last_ms']:.2f} ms); "
      f"{full['count']} rebuilds (/description), {full['total_ms'] / max(1, full['count']):.1f} ms each "
      f"(last {full['last_ms']:.1f} ms)")
PY
