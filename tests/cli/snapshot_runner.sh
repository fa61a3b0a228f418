#!/usr/bin/env bash
# `eclat snapshot` as a CI runner: every status (PASS, FAIL, NEW, ERROR, MISSING, UPDATED) and
# exit code (0, 1, 2), suites with matrix expansion, glTF subjects and folder scans, duplicate
# names, --update modes, goldens untouched without --update, the JUnit file parsed, shards
# disjoint and covering, -j 2 equal to -j 1, --json alone on stdout.
set -uo pipefail
eclat=$(realpath "$1") root=$(realpath "$2") work=$3
for tool in jq xmllint; do
  command -v $tool >/dev/null || { echo "skipped: no $tool (scripts/install-deps.sh installs it)"; exit 77; }
done
rm -rf "$work"; mkdir -p "$work"
fail=0 pass=0
check() {  # check NAME CONDITION-EXIT-STATUS [detail]
  if [[ $2 -eq 0 ]]; then pass=$((pass+1)); echo "PASS $1"; else fail=$((fail+1)); echo "FAIL $1 ${3:-}"; fi
}
phong="$root/scenes/lab/phong.json"
glb="$root/assets/blender/eclat_lab.glb"
size=64x36

# A suite: one case per status, a glTF subject, and a 2-value matrix.
mkdir -p "$work/suite"
cat > "$work/suite/demo.snapshots.json" <<JSON
{
  "options": {"size": "$size"},
  "cases": [
    {"name": "ok", "subject": "$phong"},
    {"name": "changed", "subject": "$phong"},
    {"name": "fresh", "subject": "$phong", "view": "normal"},
    {"name": "broken", "subject": "$root/tests/data/bad-scenes/syntax-error.json"},
    {"name": "model", "subject": "$glb", "max-failing-fraction": 0.5},
    {"name": "views", "subject": "$phong", "matrix": {"view": ["diffuse", "specular"]}}
  ]
}
JSON
G="$work/goldens" O="$work/out"
run() { "$eclat" snapshot "$work/suite/demo.snapshots.json" --goldens "$G" --out "$O" "$@"; }

# 1. --update=new writes goldens only where none exist (all but the broken case: ERROR, exit 1).
run --update=new --json > "$work/first.json" 2> "$work/first.err"; rc=$?
check "update=new exit 1 (the broken case)" $([[ $rc -eq 1 ]]; echo $?) "rc=$rc"
check "update=new wrote 6 goldens" $([[ $(jq '.updated' "$work/first.json") -eq 6 ]]; echo $?) "$(jq -c '[.cases[]|[.name,.status]]' "$work/first.json")"
check "matrix names" $([[ -f "$G/demo/views.view-diffuse.png" && -f "$G/demo/views.view-specular.png" ]]; echo $?)
check "glTF subject rendered" $([[ -f "$G/demo/model.png" ]]; echo $?)
# views.view-diffuse drew phong.json from the worker's scene cache with the upload skipped (four
# cases of that subject came before it): the same bytes as a fresh `eclat render`.
"$eclat" render "$phong" --size $size --view diffuse -o "$work/fresh-diffuse.png" > /dev/null
check "cached scene renders as a fresh process" $(cmp -s "$work/fresh-diffuse.png" "$G/demo/views.view-diffuse.png"; echo $?)

# 2. Make "changed" differ (the golden of another view), "fresh" new, add a golden without a case.
cp "$G/demo/views.view-specular.png" "$G/demo/changed.png"
rm "$G/demo/fresh.png"
cp "$G/demo/ok.png" "$G/demo/stale.png"
sums_before=$(cd "$G" && find . -type f | sort | xargs md5sum)
run --strict --json --junit "$work/reports/junit.xml" > "$work/second.json" 2> "$work/second.err"; rc=$?
check "statuses exit 1" $([[ $rc -eq 1 ]]; echo $?) "rc=$rc"
status() { jq -r --arg n "$1" '.cases[] | select(.name == $n) | .status' "$work/second.json"; }
for want in demo/ok:PASS demo/changed:FAIL demo/fresh:NEW demo/broken:ERROR demo/stale:MISSING demo/model:PASS \
            demo/views.view-diffuse:PASS; do
  got=$(status "${want%%:*}")
  check "status ${want%%:*} = ${want##*:}" $([[ "$got" == "${want##*:}" ]]; echo $?) "got '$got'"
done
msg=$(jq -r '.cases[] | select(.name == "demo/broken") | .message' "$work/second.json")
check "ERROR names file:line:col" $([[ "$msg" == *"syntax-error.json:3:14: JSON syntax error"* ]]; echo $?) "$msg"
check "--json: stdout is one JSON object" $(jq -e '.total == 8' "$work/second.json" >/dev/null; echo $?)
check "--json: progress lines on stderr" $(grep -q "^FAIL demo/changed" "$work/second.err"; echo $?)
check "FAIL wrote render and diff" $([[ -f "$O/demo/changed.png" && -f "$O/demo/changed.diff.png" ]]; echo $?)
check "goldens untouched without --update" $([[ "$(cd "$G" && find . -type f | sort | xargs md5sum)" == "$sums_before" ]]; echo $?)
check "no temporaries left" $([[ -z "$(find "$G" "$O" "$work/reports" -name '.*tmp*')" ]]; echo $?)

# 3. The JUnit file, read by an XML parser: counts, names, messages, relative paths.
x() { xmllint --xpath "$1" "$work/reports/junit.xml" 2>/dev/null; }
check "junit parses" $(xmllint --noout "$work/reports/junit.xml"; echo $?)
check "junit counts" $([[ "$(x 'string(/testsuites/@tests)')/$(x 'string(/testsuites/@failures)')/$(x 'string(/testsuites/@errors)')" == "8/3/1" ]]; echo $?) \
  "$(x 'string(/testsuites/@tests)')/$(x 'string(/testsuites/@failures)')/$(x 'string(/testsuites/@errors)')"
check "junit one testcase per case" $([[ "$(x 'count(//testcase)')" == 8 ]]; echo $?)
check "junit FAIL has the numbers" $(x 'string(//testcase[@name="demo/changed"]/failure/@message)' | grep -q "pixels over threshold"; echo $?)
check "junit NEW is a failure" $(x 'string(//testcase[@name="demo/fresh"]/failure/@type)' | grep -qx NEW; echo $?)
check "junit ERROR message" $(x 'string(//testcase[@name="demo/broken"]/error/@message)' | grep -q "syntax-error.json:3:14"; echo $?)
check "junit MISSING is a failure" $(x 'string(//testcase[@name="demo/stale"]/failure/@type)' | grep -qx MISSING; echo $?)
check "junit PASS has no child" $([[ "$(x 'count(//testcase[@name="demo/ok"]/*)')" == 0 ]]; echo $?)
diff_rel=$(x 'string(//testcase[@name="demo/changed"]/failure)' | sed -n 's/^diff: //p')
check "junit diff path relative to the XML" $([[ "$diff_rel" == ../* && -f "$work/reports/$diff_rel" ]]; echo $?) "'$diff_rel'"

# 4. --update=failed rewrites only the failed golden; the run then passes (but for the broken case).
run --update=failed --json > "$work/third.json" 2>/dev/null
check "update=failed rewrote changed" $([[ "$(jq -r '.cases[]|select(.name=="demo/changed")|.status' "$work/third.json")" == UPDATED ]]; echo $?)
check "update=failed left ok alone" $([[ "$(jq -r '.cases[]|select(.name=="demo/ok")|.status' "$work/third.json")" == PASS ]]; echo $?)
"$eclat" snapshot "$work/suite/demo.snapshots.json" --goldens "$G" --out "$O" --filter 'demo/[!b]*' > "$work/fourth.txt"; rc=$?
check "all pass: exit 0" $([[ $rc -eq 0 ]]; echo $?) "rc=$rc: $(tail -n 3 "$work/fourth.txt")"
check "plain lines when not a TTY" $(grep -q "^PASS demo/ok (" "$work/fourth.txt"; echo $?)

# 5. Bad input to the runner: exit 2 and a message naming the place.
expect2() {  # NAME WANT ARGS...
  local name=$1 want=$2; shift 2
  err=$("$eclat" snapshot "$@" 2>&1 >/dev/null); rc=$?
  check "$name: exit 2" $([[ $rc -eq 2 && "$err" == *"$want"* ]]; echo $?) "rc=$rc: $err"
}
expect2 "unknown flag" "--frobnicate" "$phong" --goldens "$G" --frobnicate
expect2 "unreadable suite" "nope.snapshots.json" "$work/nope.snapshots.json" --goldens "$G"
printf '{"cases": [{"subject": "x.json", "veiw": "lit"}]}\n' > "$work/suite-typo.snapshots.json"
expect2 "unknown suite key" "suite-typo.snapshots.json:1:42: /cases/0/veiw: unknown case option 'veiw' (did you mean 'view'?)" \
  "$work/suite-typo.snapshots.json" --goldens "$G"
printf '{"cases": [{"subject": "x.json",\n "view": "sideways"}]}\n' > "$work/suite-value.snapshots.json"
expect2 "bad suite value" "suite-value.snapshots.json:2:10: /cases/0/view" "$work/suite-value.snapshots.json" --goldens "$G"
printf '{"cases": [{"subject": "x.json", "matrix": {"view": []}}]}\n' > "$work/suite-matrix.snapshots.json"
expect2 "empty matrix" "/cases/0/matrix/view: a matrix key takes a non-empty array" "$work/suite-matrix.snapshots.json" --goldens "$G"
expect2 "update mode needs =" "no such scene file or folder" "$phong" --goldens "$G" --update new
expect2 "bad update mode" "--update" "$phong" --goldens "$G" --update=some
expect2 "bad shard" "--shard" "$phong" --goldens "$G" --shard 4/3
mkdir -p "$work/dup"
cp "$phong" "$work/dup/a.json"; cp "$glb" "$work/dup/a.glb"
expect2 "two subjects one name" "two snapshot cases are named 'a': $work/dup/a.glb and $work/dup/a.json" "$work/dup" --goldens "$G"

# 6. A folder scan finds scenes, glTF files and suites; shards are disjoint and cover it.
mkdir -p "$work/tree/models" "$work/tree/lab"
cp "$phong" "$work/tree/lab/phong.json"; cp "$glb" "$work/tree/models/lab.glb"
cp "$work/suite/demo.snapshots.json" "$work/tree/demo.snapshots.json"
"$eclat" snapshot "$work/tree" --goldens "$work/g2" --out "$work/o2" --size $size --json > "$work/all.json" 2>/dev/null
all=$(jq -r '.cases[].name' "$work/all.json" | sort)
check "folder scan names" $([[ "$all" == *"lab/phong"* && "$all" == *"models/lab"* && "$all" == *"demo/views.view-specular"* ]]; echo $?) "$all"
union=""
for k in 1 2 3; do
  "$eclat" snapshot "$work/tree" --goldens "$work/g2" --out "$work/o2" --size $size --shard $k/3 --json > "$work/shard$k.json" 2>/dev/null
  union+=$(jq -r '.cases[].name' "$work/shard$k.json")$'\n'
done
union=$(grep -v '^$' <<<"$union" | sort)
check "shards cover every case once" $([[ "$union" == "$all" ]]; echo $?) "$(diff <(echo "$all") <(echo "$union"))"
check "shards are not all in one" $([[ $(jq '.total' "$work/shard1.json") -lt $(jq '.total' "$work/all.json") ]]; echo $?)
"$eclat" snapshot "$work/tree" --goldens "$work/g2" --out "$work/o2" --size $size --filter 'demo/*' --shard 2/2 --json > "$work/fs.json" 2>/dev/null
check "shard after filter" $(jq -e '[.cases[].name | startswith("demo/")] | all' "$work/fs.json" >/dev/null; echo $?)

# 7. -j 2 gives the same results as -j 1 (statuses and comparison numbers, case by case).
key='[.cases[] | [.name, .status, .comparison.failingPixels, .comparison.maxError]]'
"$eclat" snapshot "$work/suite/demo.snapshots.json" --goldens "$G" --out "$work/j1" --strict -j 1 --json 2>/dev/null | jq -c "$key" > "$work/j1.txt"
"$eclat" snapshot "$work/suite/demo.snapshots.json" --goldens "$G" --out "$work/j2" --strict -j 2 --json 2>/dev/null | jq -c "$key" > "$work/j2.txt"
check "-j 2 equals -j 1" $(cmp -s "$work/j1.txt" "$work/j2.txt"; echo $?) "$(diff "$work/j1.txt" "$work/j2.txt")"

# 8. Interrupted (SIGINT, as Ctrl-C sends it): exit 130, no report, no half-written golden or temporary.
"$eclat" snapshot "$root/scenes" "$work/suite/demo.snapshots.json" --goldens "$work/g3" --out "$work/o3" --size 640x360 \
  --update --junit "$work/int/junit.xml" --report "$work/int/report" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 100); do [[ -n "$(find "$work/g3" -name '*.png' 2>/dev/null)" ]] && break; sleep 0.1; done
kill -INT $pid; wait $pid; rc=$?
check "interrupt: exit 130" $([[ $rc -eq 130 ]]; echo $?) "rc=$rc"
check "interrupt: no report" $([[ ! -e "$work/int/junit.xml" && ! -e "$work/int/report/index.html" ]]; echo $?)
check "interrupt: no temporaries" $([[ -z "$(find "$work/g3" "$work/o3" -name '.*' 2>/dev/null)" ]]; echo $?)
bad=0
for png in $(find "$work/g3" -name '*.png'); do  # a whole PNG ends with its IEND chunk
  [[ "$(tail -c 8 "$png" | od -An -tx1 | tr -d ' \n')" == 49454e44ae426082 ]] || bad=$((bad+1))
done
check "interrupt: every golden written is a whole PNG" $([[ $bad -eq 0 ]]; echo $?) "$bad truncated"

echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
