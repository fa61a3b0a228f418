#!/usr/bin/env bash
# Snapshot crash isolation (issue 14, docs/snapshots.md "Workers and crashes"): a case whose
# worker process dies of a signal is ERROR with that signal named, the other cases still run
# and pass, the exit code is 1, and a crash during --update leaves that case's golden as it was.
# Checked with -j 2 and with -j 1 (the single worker is a forked process too).
# The crash: a test-only LD_PRELOAD library (crash_on_open.cpp) kills whatever process opens a
# file named crash-segv* (SIGSEGV) or crash-abort* (SIGABRT); only workers open case files.
# Usage: snapshot_crash.sh ECLAT ROOT PRELOAD_LIB WORK
set -uo pipefail
eclat=$(realpath "$1") root=$(realpath "$2") shim=$(realpath "$3") work=$4
command -v jq >/dev/null || { echo "skipped: no jq (scripts/install-deps.sh installs it)"; exit 77; }
command -v xmllint >/dev/null || { echo "skipped: no xmllint (scripts/install-deps.sh installs it)"; exit 77; }
rm -rf "$work"; mkdir -p "$work"
ulimit -c 0  # the crashes are on purpose: no core files
# Under the sanitizer stage eclat links libasan, which insists on coming first; the shim only
# wraps libc's open calls, so its place before libasan changes nothing ASan checks.
ldd "$eclat" | grep -q libasan && export ASAN_OPTIONS=verify_asan_link_order=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}
fail=0 pass=0
check() {  # check NAME CONDITION-EXIT-STATUS [detail]
  if [[ $2 -eq 0 ]]; then pass=$((pass+1)); echo "PASS $1"; else fail=$((fail+1)); echo "FAIL $1 ${3:-}"; fi
}

# A project of six copies of the lab's phong scene (relative paths kept: path confinement).
p=$work/project
mkdir -p "$p/.git" "$p/scenes/lab" "$p/scenes/pipelines" "$p/assets/textures/rock"
for n in crash-abort crash-segv ok-1 ok-2 ok-3 ok-4; do cp "$root/scenes/lab/phong.json" "$p/scenes/lab/$n.json"; done
cp "$root/assets/textures/rock/basecolor.png" "$p/assets/textures/rock/"
cp -r "$root/scenes/pipelines/." "$p/scenes/pipelines/"
G=$work/goldens O=$work/out
snap() { "$eclat" snapshot "$p/scenes" --goldens "$G" --out "$O" --size 48x32 "$@"; }
crashing() { LD_PRELOAD=$shim snap "$@"; }

# Goldens for every case, without the shim: every case renders.
snap --update > "$work/update.txt" 2>&1
check "goldens written without the shim" $([[ $(find "$G" -name '*.png' | wc -l) -eq 6 ]]; echo $?) "$(tail -n1 "$work/update.txt")"
sums=$(cd "$G" && find . -type f | sort | xargs md5sum)

status() { jq -r --arg n "$2" '.cases[] | select(.name == $n) | .status' "$1"; }
message() { jq -r --arg n "$2" '.cases[] | select(.name == $n) | .message' "$1"; }
for jobs in 2 1; do
  out=$work/j$jobs.json
  crashing -j $jobs --json --junit "$work/j$jobs.xml" > "$out" 2> "$work/j$jobs.err"; rc=$?
  check "-j $jobs: exit 1" $([[ $rc -eq 1 ]]; echo $?) "rc=$rc $(tail -n3 "$work/j$jobs.err")"
  check "-j $jobs: every case reported" $(jq -e '.total == 6 and .passed == 4 and .errors == 2' "$out" >/dev/null; echo $?) \
    "$(jq -c '[.cases[]|[.name,.status]]' "$out" 2>/dev/null)"
  for n in ok-1 ok-2 ok-3 ok-4; do
    check "-j $jobs: lab/$n PASS beside the crashes" $([[ $(status "$out" lab/$n) == PASS ]]; echo $?) "got '$(status "$out" lab/$n)'"
  done
  m=$(message "$out" lab/crash-segv)
  check "-j $jobs: SIGSEGV case is ERROR naming the signal" \
    $([[ $(status "$out" lab/crash-segv) == ERROR && "$m" == *"crash-segv.json: the worker process drawing this case killed by signal 11 (Segmentation fault)"* ]]; echo $?) "$m"
  m=$(message "$out" lab/crash-abort)
  check "-j $jobs: SIGABRT case is ERROR naming the signal" \
    $([[ $(status "$out" lab/crash-abort) == ERROR && "$m" == *"crash-abort.json: the worker process drawing this case killed by signal 6 (Aborted)"* ]]; echo $?) "$m"
  x() { xmllint --xpath "$1" "$work/j$jobs.xml" 2>/dev/null; }
  check "-j $jobs: JUnit has the two errors" $([[ "$(x 'count(//testcase/error)')" == 2 && \
    "$(x 'string(//testcase[@name="lab/crash-segv"]/error/@message)')" == *"signal 11"* ]]; echo $?)
done

# A crash while --update rewrites goldens: the others are rewritten, the crashed case's golden is
# the one it had, and no temporary is left behind.
touch -d '2000-01-01' "$G/lab/crash-segv.png" "$G/lab/ok-1.png"
crashing -j 2 --update --json > "$work/update2.json" 2> "$work/update2.err"; rc=$?
check "--update with crashes: exit 1, 4 updated" $([[ $rc -eq 1 ]] && jq -e '.updated == 4 and .errors == 2' "$work/update2.json" >/dev/null; echo $?) "rc=$rc"
check "--update: crashed case's golden untouched" $([[ $(stat -c %Y "$G/lab/crash-segv.png") -lt 1000000000 ]]; echo $?)
check "--update: the other goldens rewritten" $([[ $(stat -c %Y "$G/lab/ok-1.png") -gt 1000000000 ]]; echo $?)
check "goldens' content unchanged (same renders)" $([[ "$(cd "$G" && find . -type f | sort | xargs md5sum)" == "$sums" ]]; echo $?)
check "no temporaries left" $([[ -z "$(find "$G" "$O" -name '.*tmp*')" ]]; echo $?)

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
