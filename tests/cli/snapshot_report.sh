#!/usr/bin/env bash
# The HTML report of `eclat snapshot --report DIR`, opened in headless Chromium from disk (no
# server, no network): every image it shows loads (the page counts them in data-broken-images
# on load), failures come first, the filter box and slider are there, and a screenshot is made.
# Skipped (77) when no chromium is installed.
set -uo pipefail
eclat=$(realpath "$1") root=$(realpath "$2") work=$3
chromium=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$chromium" ]]; then echo "skipped: no chromium (apt-get install chromium)"; exit 77; fi
rm -rf "$work"; mkdir -p "$work"
phong="$root/scenes/lab/phong.json"
cat > "$work/r.snapshots.json" <<JSON
{"options": {"size": "96x54"},
 "cases": [{"name": "same", "subject": "$phong"}, {"name": "other", "subject": "$phong"},
           {"name": "fresh", "subject": "$phong", "view": "normal"}]}
JSON
G="$work/goldens"
"$eclat" snapshot "$work/r.snapshots.json" --goldens "$G" --filter 'r/[so]*' --update=new >/dev/null || exit 1
"$eclat" render "$phong" --size 96x54 --view specular -o "$G/r/other.png" >/dev/null || exit 1
"$eclat" snapshot "$work/r.snapshots.json" --goldens "$G" --out "$work/out" --report "$work/report" >/dev/null
rc=$?
fail=0
[[ $rc -eq 1 ]] || { echo "FAIL exit $rc (want 1)"; fail=1; }
rm -rf "$work/out" "$G"  # the report must stand alone: its images are its own copies
export HOME="$work/home"  # chromium wants a writable profile
flags=(--headless --no-sandbox --disable-gpu --allow-file-access-from-files --virtual-time-budget=5000)
dom=$(timeout 60 "$chromium" "${flags[@]}" --dump-dom "file://$work/report/index.html" 2>/dev/null)
images=$(sed -n 's/.*data-images="\([0-9]*\)".*/\1/p' <<<"$dom" | head -n1)
broken=$(sed -n 's/.*data-broken-images="\([0-9]*\)".*/\1/p' <<<"$dom" | head -n1)
echo "report: $images images, ${broken:-?} broken"
# other (FAIL): golden, render, diff + the slider's two; fresh (NEW): render; same (PASS): golden.
[[ "$images" == 7 && "$broken" == 0 ]] || { echo "FAIL images: $images, broken: $broken"; fail=1; }
order=$(grep -o 'data-name="r/[a-z]*"' <<<"$dom" | tr '\n' ' ')
[[ "$order" == 'data-name="r/other" data-name="r/fresh" data-name="r/same" ' ]] || { echo "FAIL order: $order"; fail=1; }
grep -q 'id="filter"' <<<"$dom" || { echo "FAIL no filter box"; fail=1; }
grep -q 'type="range"' <<<"$dom" || { echo "FAIL no slider"; fail=1; }
timeout 60 "$chromium" "${flags[@]}" --window-size=1200,900 --screenshot="$work/report.png" "file://$work/report/index.html" >/dev/null 2>&1
[[ -s "$work/report.png" ]] || { echo "FAIL no screenshot"; fail=1; }
[[ $fail -eq 0 ]] && echo "report opens offline with every image (screenshot: $work/report.png)"
exit $fail
