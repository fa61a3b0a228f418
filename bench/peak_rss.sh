#!/usr/bin/env bash
# Peak RSS of each verb that draws a glTF file against issue 15's memory target: peak ≤ 1.3 ×
# (GPU bytes + the empty-context baseline). GPU bytes are what `eclat render --timings` prints on
# its memory line (Renderer::gpu_bytes(): textures with mips, vertex, index, instance buffers);
# the baseline is the same verb's peak on Box.glb (a context, its programs and a 1280×720 frame,
# almost no assets). Peak is /usr/bin/time's %M (VmHWM of the process and its workers).
# `view` runs under xvfb-run, 5 scripted frames at 1280×720, then quits.
# Usage: bench/peak_rss.sh [ROUNDS] BUILD_DIR... (each build's eclat, alternated in every round)
# Prints one line per run, then per build and verb the medians and the ratio.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
rounds=${1:-3}
shift || true
builds=("$@")
[[ ${#builds[@]} -gt 0 ]] || builds=("$root/build")
samples=${ECLAT_SAMPLES:-$root/../shared/gltf-samples}
[[ -d $samples ]] || samples=/work/shared/gltf-samples
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} LIBGL_ALWAYS_SOFTWARE=${LIBGL_ALWAYS_SOFTWARE:-1}
work=$(mktemp -d /tmp/eclat-peak-rss-XXXXXX)
trap 'rm -rf "$work"' EXIT
declare -A file=(
  [Box]=$samples/Box/glTF-Binary/Box.glb
  [DamagedHelmet]=$samples/DamagedHelmet/glTF-Binary/DamagedHelmet.glb
  [FlightHelmet]=$samples/FlightHelmet/glTF/FlightHelmet.gltf
  [WaterBottle]=$samples/WaterBottle/glTF/WaterBottle.gltf
)
models=(Box DamagedHelmet FlightHelmet WaterBottle)
for m in "${models[@]}"; do [[ -f ${file[$m]} ]] || { echo "missing ${file[$m]}" >&2; exit 77; }; done

timed() {  # OUT_PREFIX COMMAND...: runs it, prints its peak RSS in KiB
  local out=$1
  shift
  /usr/bin/time -f '%M' -o "$out.time" "$@" >"$out.out" 2>"$out.err" || { cat "$out.err" >&2; exit 2; }
  tail -n1 "$out.time"
}
run() {  # BUILD_INDEX VERB MODEL → "peak_kib gpu_mib" (gpu_mib only from render)
  local eclat=${builds[$1]}/apps/eclat/eclat f=${file[$3]} o=$work/b$1-$2-$3
  mkdir -p "$o"
  case $2 in
    render) local kb; kb=$(timed "$o/run" "$eclat" render "$f" -o "$o/out.png" --timings)
      echo "$kb $(cat "$o/run.out" "$o/run.err" | grep -o "on the GPU [0-9.]*" | awk "{print \$4}")" ;;
    snapshot)
      [[ -d $o/goldens ]] || "$eclat" snapshot "$f" --goldens "$o/goldens" --update --out "$o/snap" >/dev/null 2>&1
      echo "$(timed "$o/run" "$eclat" snapshot "$f" --goldens "$o/goldens" --out "$o/snap") -" ;;
    contact-sheet) echo "$(timed "$o/run" "$eclat" contact-sheet "$(dirname "$f")" -o "$o/sheet.png" --cell 1280x720) -" ;;
    view)  # time inside xvfb-run, so the X server's memory is not counted
      xvfb-run -a -s "-screen 0 1920x1080x24" /usr/bin/time -f '%M' -o "$o/view-time.txt" \
        "$eclat" view "$f" --size 1280x720 --frames 5 >"$o/run.out" 2>"$o/run.err" || { cat "$o/run.err" >&2; exit 2; }
      echo "$(tail -n1 "$o/view-time.txt") -" ;;
  esac
}
verbs=(render snapshot contact-sheet view)
echo "# uptime: $(uptime)"
echo "# round build verb model peak_kib gpu_mib"
for r in $(seq "$rounds"); do
  for m in "${models[@]}"; do
    for v in "${verbs[@]}"; do
      for b in "${!builds[@]}"; do echo "$r $b $v $m $(run "$b" "$v" "$m")"; done
    done
  done
done | tee "$work/runs.txt"
echo "# uptime: $(uptime)"
# Medians per (build, verb, model); GPU MiB from render's line for that model and build.
python3 - "$work/runs.txt" "${builds[@]}" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if l[0] != '#']
builds = sys.argv[2:]
peak, gpu = {}, {}
for r, b, v, m, kb, g in rows:
    peak.setdefault((b, v, m), []).append(int(kb) / 1024)
    if g != '-': gpu.setdefault((b, m), []).append(float(g))
print("build | verb | model | peak MiB (median; range) | GPU MiB | baseline MiB (Box) | ratio peak/(GPU+baseline)")
for b in sorted({k[0] for k in peak}):
    for v in ("render", "snapshot", "contact-sheet", "view"):
        base = statistics.median(peak[(b, v, "Box")])
        for m in ("DamagedHelmet", "FlightHelmet", "WaterBottle"):
            p = peak[(b, v, m)]; g = statistics.median(gpu[(b, m)])
            print(f"{builds[int(b)]} | {v} | {m} | {statistics.median(p):.0f} ({min(p):.0f}-{max(p):.0f}) | {g:.1f} | "
                  f"{base:.0f} | {statistics.median(p) / (g + base):.2f}")
PY
