#!/usr/bin/env bash
# A snapshot run whose goldens are PNGs written by eclat compares them without OpenImageIO:
# with ECLAT_OIIO_MODULE pointing at no file (so loading the module fails) every case still
# PASSes, FAILs with its diff image, or is UPDATED; the Yee metric, which needs the module,
# then ERRORs naming it (so the variable really stops the module from loading).
set -uo pipefail
eclat=$(realpath "$1") root=$(realpath "$2") work=$3
command -v jq >/dev/null || { echo "skipped: no jq (scripts/install-deps.sh installs it)"; exit 77; }
rm -rf "$work"; mkdir -p "$work/scenes"
fail=0 pass=0
check() {  # check NAME CONDITION-EXIT-STATUS [detail]
  if [[ $2 -eq 0 ]]; then pass=$((pass+1)); echo "PASS $1"; else fail=$((fail+1)); echo "FAIL $1 ${3:-}"; fi
}
export ECLAT_OIIO_MODULE="$work/no-such-module.so"
G="$work/goldens" O="$work/out"
run() { "$eclat" snapshot "$root/scenes/lab/phong.json" "$root/scenes/lab/spot.json" --goldens "$G" --out "$O" --size 64x36 "$@"; }

run --update --json > "$work/update.json" 2> "$work/update.err"; rc=$?
check "update without the module: exit 0" $([[ $rc -eq 0 ]]; echo $?) "rc=$rc $(cat "$work/update.err")"
run --json > "$work/pass.json" 2> "$work/pass.err"; rc=$?
check "compare without the module: exit 0" $([[ $rc -eq 0 ]]; echo $?) "rc=$rc $(cat "$work/pass.err")"
check "compare without the module: 2 PASS" $([[ $(jq '[.cases[]|select(.status=="PASS")]|length' "$work/pass.json") -eq 2 ]]; echo $?)

# A golden changed by hand: FAIL with the numbers and a diff heat map, still without the module.
cp "$G/spot.png" "$G/phong.png"
run --json > "$work/fail.json" 2> "$work/fail.err"; rc=$?
check "changed golden: exit 1" $([[ $rc -eq 1 ]]; echo $?) "rc=$rc"
status=$(jq -r '.cases[]|select(.name=="phong")|.status' "$work/fail.json")
check "changed golden: FAIL" $([[ $status == FAIL ]]; echo $?) "status=$status $(jq -c '.cases[0]' "$work/fail.json")"
check "changed golden: diff written" $([[ -s "$O/phong.diff.png" ]]; echo $?)
check "changed golden: the numbers" $(jq -e '.cases[]|select(.name=="phong")|.comparison.failingPixels > 0' "$work/fail.json" >/dev/null; echo $?)

# The Yee metric needs OpenImageIO: the case ERRORs, and says why.
run --metric yee --json > "$work/yee.json" 2> "$work/yee.err"; rc=$?
check "yee without the module: exit 1" $([[ $rc -eq 1 ]]; echo $?) "rc=$rc"
message=$(jq -r '.cases[]|select(.name=="spot")|.message' "$work/yee.json")
check "yee without the module: ERROR naming it" $([[ $message == *"needs OpenImageIO"*"no-such-module.so"* ]]; echo $?) "$message"

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
