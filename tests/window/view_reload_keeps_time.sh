#!/usr/bin/env bash
# A live reload keeps the animation's clock (issue 12): `eclat view --frames N --time T --watch`
# with its scene file edited mid-run (the light made brighter, saved by rename) ends at the same
# time as a run without the edit, T + (N − 1)/60, and not at T plus the frames drawn after the
# reload. Its last frame equals `eclat render --time T+(N−1)/60` of the edited file: the same
# pose, and the edit's light (so the reload did happen before the end). The pose at the end
# differs from the pose at T, so a clock that restarted would have to land on it by chance.
set -euo pipefail
eclat=$1 data=$2 out=$3
if [[ -z "${ECLAT_UNDER_XVFB:-}" ]]; then
  ECLAT_UNDER_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
source "$(dirname "$0")/view_watch.sh"
rm -rf "$out" && mkdir -p "$out"
cp "$data/turn_scene.json" "$data/interpolation.gltf" "$out/"
scene=$out/turn_scene.json
size=160x90
frames=1800
start=0.25
end=$(python3 -c "print(repr($start + ($frames - 1) / 60))")
log=$out/view.log

start_watching_view "$log" "$scene" --size "$size" --frames "$frames" --time "$start" --watch --screenshot "$out/edited.png"
# Saved by rename, as editors do: the light's intensity 1.0 → 1.6.
edit_json_by_rename "$scene" 'doc["entities"][0]["light"]["intensity"] = 1.6'
finish_view "$log"
grep -q "eclat view: reloaded scene" "$log" || {
  echo "FAIL: the run ended before the edit reloaded (raise frames):"; cat "$log"; exit 1
}

"$eclat" render "$scene" --no-direct --size "$size" --time "$end" -o "$out/edited-at-end.png" >/dev/null
"$eclat" render "$scene" --no-direct --size "$size" --time "$start" -o "$out/edited-at-start.png" >/dev/null
same() { idiff -fail 0 -failpercent 0 "$1" "$2" >/dev/null; }
same "$out/edited.png" "$out/edited-at-end.png" || {
  echo "FAIL: after the reload the view did not end at t = $end"; idiff "$out/edited.png" "$out/edited-at-end.png" || true; exit 1
}
! same "$out/edited-at-end.png" "$out/edited-at-start.png" || { echo "FAIL: the pose at $end equals the pose at $start"; exit 1; }
echo "live reload kept the clock: the last frame is t = $end, as without the edit"
