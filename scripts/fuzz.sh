#!/usr/bin/env bash
# Runs every fuzz target (glTF, pipeline, scene) for SECONDS each (default 3600), one after the other, on one core each
# (-fork=1), outside CI: scripts/fuzz.sh [SECONDS] [BUILD_DIR]. ECLAT_FUZZ_CONCURRENT=1 starts them all at once
# instead (SECONDS of wall time in all, the cores shared: a 2-core machine gives each about 2/3 of a core), and
# prints each target's CPU seconds actually received next to its wall time. Builds the instrumented fuzzers
# in BUILD_DIR (default build-fuzz, Clang 16, fuzz/README.md) when missing, collects seeds, and
# prints each target's executions and edges (a -runs=0 pass over its working corpus, so the
# number compares across runs); ECLAT_FUZZ_NICE=19 runs them at that niceness (a shared machine).
# Crashes land in BUILD_DIR/artifacts/; once fixed, minimise them
# into fuzz/corpus/<target>/ (the replay tests run that folder in every build).
set -euo pipefail
seconds=${1:-3600}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${2:-$root/build-fuzz}")
targets=(gltf pipeline scene)
if [[ ! -x "$build/fuzz/eclat_fuzz_gltf" || ! -x "$build/fuzz/eclat_fuzz_pipeline" || ! -x "$build/fuzz/eclat_fuzz_scene" ]]; then
  CC=clang-16 CXX=clang++-16 cmake -S "$root" -B "$build" -DECLAT_BUILD_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
    -DECLAT_BUILD_TESTS=OFF -DECLAT_BUILD_BENCH=OFF \
    "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1"
fi
cmake --build "$build" -j"$(nproc)" --target eclat_fuzz_gltf eclat_fuzz_pipeline eclat_fuzz_scene
[[ -d "$build/seeds" ]] || python3 "$root/fuzz/make_seeds.py" "$build/seeds"
export LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp
symbolizer=$(command -v llvm-symbolizer-16 || command -v llvm-symbolizer || true)
[[ -n "$symbolizer" ]] && export ASAN_SYMBOLIZER_PATH=$symbolizer
cd "$build"
mkdir -p artifacts
# One target: fuzz for $seconds (its log in fuzz-$t.log, /usr/bin/time's CPU seconds in fuzz-$t.time).
fuzz_target() {
  local t=$1 extra=() dict=()
  mkdir -p "work-$t"
  [[ -f "$root/fuzz/$t.dict" ]] && dict=(-dict="$root/fuzz/$t.dict")
  [[ -d "seeds/$t" ]] && extra=("seeds/$t")
  [[ $t == gltf ]] && extra+=("$root/tests/data/gltf-bad")
  [[ $t == pipeline ]] && extra+=("$root/scenes/pipelines" "$root/tests/data/pipelines")
  [[ $t == scene ]] && extra+=("$root/tests/data/bad-scenes" "$root/tests/data/compose" "$root/tests/data/schema-corpus")
  # -fork=1: the parent waits for each job, so the children's CPU time is in /usr/bin/time's count.
  /usr/bin/time -f "%e s wall, %U s user + %S s sys" -o "$build/fuzz-$t.time" \
    nice -n "${ECLAT_FUZZ_NICE:-0}" "fuzz/eclat_fuzz_$t" -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
    "${dict[@]}" -rss_limit_mb=2048 -timeout=10 -max_total_time="$seconds" -artifact_prefix=artifacts/ \
    "work-$t" "$root/fuzz/corpus/$t" "${extra[@]}" >"$build/fuzz-$t.log" 2>&1 || true
}
report_target() {
  local t=$1 log=$build/fuzz-$t.log
  # Fork mode prints "#N: cov: C ft: F corp: ... exec/s: E" lines; the last holds the totals.
  grep -E '^#[0-9]+:' "$log" | tail -n1 | sed "s/^/$t fork totals: /" || echo "$t: no progress line (see $log)"
  sed "s/^/$t time: /" "$build/fuzz-$t.time" 2>/dev/null || true
  "fuzz/eclat_fuzz_$t" -runs=0 "work-$t" 2>&1 | grep -E 'INITED|DONE' | tail -n1 | sed "s/^/$t working corpus: /" || true
}
if [[ ${ECLAT_FUZZ_CONCURRENT:-0} == 1 ]]; then
  echo "== ${targets[*]}: ${seconds}s at once (logs: $build/fuzz-TARGET.log)"
  pids=()
  for t in "${targets[@]}"; do
    fuzz_target "$t" &
    pids+=($!)
  done
  wait "${pids[@]}"
  for t in "${targets[@]}"; do report_target "$t"; done
else
  for t in "${targets[@]}"; do
    echo "== $t: ${seconds}s (log: $build/fuzz-$t.log)"
    fuzz_target "$t"
    report_target "$t"
  done
fi
echo "crashes, OOMs and timeouts found: $(find artifacts -type f | wc -l) (in $build/artifacts)"
