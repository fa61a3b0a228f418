#!/usr/bin/env bash
# `eclat snapshot` re-executes itself once with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES
# (apps/eclat/huge_pages.cpp, docs/snapshots.md "Speed"): the running process's
# environment shows the tunable, other tunables the user set are kept, a user's own
# glibc.malloc.hugetlb setting is left alone, and results are the same either way.
# Skipped unless the kernel's transparent huge pages are in madvise mode (the re-exec is skipped otherwise).
set -uo pipefail
eclat=$(realpath "$1") root=$(realpath "$2") work=$3
command -v jq >/dev/null || { echo "skipped: no jq (scripts/install-deps.sh installs it)"; exit 77; }
thp=$(cat /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null)
[[ "$thp" == *"[madvise]"* ]] || { echo "skipped: transparent huge pages are not in madvise mode here (the re-exec is skipped too)"; exit 77; }
rm -rf "$work"; mkdir -p "$work"
fail=0 pass=0
check() {  # check NAME CONDITION-EXIT-STATUS [detail]
  if [[ $2 -eq 0 ]]; then pass=$((pass+1)); echo "PASS $1"; else fail=$((fail+1)); echo "FAIL $1 ${3:-}"; fi
}
phong="$root/scenes/lab/phong.json"
# Enough cases that the process is still there when its environment is read.
{ echo '{"options": {"size": "160x90"}, "cases": ['
  for i in $(seq 1 12); do printf '%s{"name": "c%d", "subject": "%s", "view": "%s"}\n' "$([[ $i -gt 1 ]] && echo ,)" $i "$phong" \
    "$([[ $((i % 2)) -eq 0 ]] && echo normal || echo lit)"; done
  echo ']}'; } > "$work/s.snapshots.json"
"$eclat" snapshot "$work/s.snapshots.json" --goldens "$work/g" --out "$work/o" --update > /dev/null 2>&1

# environment_of VAR_SETTING: runs a comparison in the background with GLIBC_TUNABLES set as
# given ("-" for unset; through env, so that $! is eclat itself) and prints the process's GLIBC_TUNABLES once it contains "hugetlb",
# or the last one seen before the process ended.
environment_of() {
  local seen=""
  if [[ "$1" == "-" ]]; then env -u GLIBC_TUNABLES "$eclat" snapshot "$work/s.snapshots.json" --goldens "$work/g" --out "$work/o" --json > "$work/run.json" 2>/dev/null &
  else env GLIBC_TUNABLES="$1" "$eclat" snapshot "$work/s.snapshots.json" --goldens "$work/g" --out "$work/o" --json > "$work/run.json" 2>/dev/null & fi
  local pid=$!
  while kill -0 $pid 2>/dev/null; do
    # glibc splits GLIBC_TUNABLES in place at its ':'s (the process's raw environment then
    # holds "GLIBC_TUNABLES=a=1\0b=2"): join the pieces back.
    seen=$(tr '\0' '\n' < /proc/$pid/environ 2>/dev/null |
           awk '/^GLIBC_TUNABLES=/ { v = substr($0, 16); on = 1; next } on && /^glibc\./ { v = v ":" $0; next } { on = 0 } END { print v }')
    [[ "$seen" == *hugetlb* ]] && break
    sleep 0.02
  done
  wait $pid
  echo "$seen"
}
got=$(environment_of -)
check "unset: re-executed with glibc.malloc.hugetlb=1" $([[ "$got" == "glibc.malloc.hugetlb=1" ]]; echo $?) "got '$got'"
check "unset: every case passed" $([[ $(jq '.passed' "$work/run.json") -eq 12 ]]; echo $?)
got=$(environment_of "glibc.malloc.check=0")
check "the user's other tunables kept" $([[ "$got" == "glibc.malloc.check=0:glibc.malloc.hugetlb=1" ]]; echo $?) "got '$got'"
got=$(environment_of "glibc.malloc.hugetlb=0")
check "the user's glibc.malloc.hugetlb=0 left alone" $([[ "$got" == "glibc.malloc.hugetlb=0" ]]; echo $?) "got '$got'"
check "4 KiB pages: every case passed" $([[ $(jq '.passed' "$work/run.json") -eq 12 ]]; echo $?)
echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
