#!/usr/bin/env bash
# The tests that feed our code bad or hostile input, under AddressSanitizer + UndefinedBehavior-
# Sanitizer (GCC): the unit tests (they replay tests/data/gltf-bad, the bad pipelines and every
# bad scene value), the CLI bad-input test (tests/data/bad-scenes, GL through llvmpipe) and the
# fuzz replays (the fuzz corpora and the bad-input files). Built into build-asan/ (-O1, debug
# info, assertions on), only the targets those tests need. scripts/test.sh runs it after the
# main tests; it also runs alone (after scripts/install-deps.sh).
#
# Any sanitizer report fails the run, even from a process whose test expected it to fail: every
# report goes to build-asan/sanitizer-reports/, and the stage fails when that folder is not
# empty. Leaks inside Mesa and OpenImageIO are suppressed by tests/sanitizers/lsan.supp (each
# entry with its evidence); nothing of ours is.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-asan"
reports="$build/sanitizer-reports"
start=$(date +%s)

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS=-O1" -DECLAT_SANITIZE=address,undefined \
  -DECLAT_BUILD_BENCH=OFF -DECLAT_BUILD_TESTS=ON >/dev/null

# Sanitizer settings for everything below, the unit tests' gtest discovery at build time included.
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export GALLIUM_DRIVER=llvmpipe LIBGL_ALWAYS_SOFTWARE=1

cmake --build "$build" --parallel "$(nproc)" --target eclat_unit_tests eclat eclat_fuzz_replay
built=$(date +%s)

status=0
ctest --test-dir "$build" --output-on-failure --no-tests=error --parallel "$(nproc)" --timeout 900 \
  -R '^(unit\.|fuzz\.replay_)' || status=$?
# The CLI test makes GL contexts. eglTerminate dlcloses Mesa's driver (swrast_dri.so), and the
# blocks its globals still pointed to then look leaked, from "<unknown module>", which no
# suppression can name (see tests/sanitizers/lsan.supp). Preloading the driver keeps it mapped,
# so LeakSanitizer sees those globals and reports only what is really lost (ASan's runtime must
# come first in the list).
mesa_driver=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n1)
asan_runtime=$(readlink -f "$(g++ -print-file-name=libasan.so)")
LD_PRELOAD="$asan_runtime${mesa_driver:+:$mesa_driver}" \
  ctest --test-dir "$build" --output-on-failure --no-tests=error --timeout 900 -R '^cli\.bad_input$' || status=$?

if compgen -G "$reports/*" >/dev/null; then
  echo "test-sanitizers: sanitizer reports (each fails the run):"
  for f in "$reports"/*; do echo "=== $f"; cat "$f"; done
  status=1
fi
end=$(date +%s)
echo "test-sanitizers: build $((built - start)) s, tests $((end - built)) s"
exit $status
