#!/usr/bin/env bash
# Every broken scene in tests/data/bad-scenes must give exit code 2, a one-line error naming
# the file and the place (checked against expected.tsv), no crash, and no output file.
set -uo pipefail
eclat=$1 dir=$2 work=$3
mkdir -p "$work"
fail=0 pass=0
while IFS=$'\t' read -r file want; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  out="$work/${file%.json}.png"
  rm -f "$out"
  err=$("$eclat" render "$dir/$file" -o "$out" --size 64x64 2>&1 >/dev/null)
  rc=$?
  if [[ $rc -ne 2 ]]; then echo "FAIL $file: exit $rc (want 2): $err"; fail=$((fail+1)); continue; fi
  if [[ "$err" != *"$want"* ]]; then echo "FAIL $file: error does not contain '$want': $err"; fail=$((fail+1)); continue; fi
  if [[ -e "$out" ]] || compgen -G "$work/.*tmp*" >/dev/null; then echo "FAIL $file: left an output file"; fail=$((fail+1)); continue; fi
  echo "PASS $file: $(head -n1 <<<"$err")"
  pass=$((pass+1))
done < "$dir/expected.tsv"
# A bad --size or an unwritable output is refused before anything is rendered.
for args in "--size 0x5" "--size 100000x100000" "--size big"; do
  "$eclat" render "$dir/../../../scenes/lab/phong.json" -o "$work/size.png" $args >/dev/null 2>&1
  rc=$?
  if [[ $rc -eq 2 && ! -e "$work/size.png" ]]; then pass=$((pass+1)); else echo "FAIL render $args: exit $rc"; fail=$((fail+1)); fi
done
"$eclat" render "$dir/../../../scenes/lab/phong.json" -o "$work/no/such/dir/x.png" >/dev/null 2>&1
if [[ $? -eq 2 ]]; then pass=$((pass+1)); else echo "FAIL unwritable output"; fail=$((fail+1)); fi
# No usable EGL (GLVND finds no vendor library): a clear error listing every attempt, exit 2.
err=$(__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$eclat" render "$dir/../../../scenes/lab/phong.json" -o "$work/egl.png" 2>&1 >/dev/null)
rc=$?
if [[ $rc -eq 2 && "$err" == *"cannot create a headless OpenGL 4.5 core context"* && ! -e "$work/egl.png" ]]; then
  pass=$((pass+1))
else
  echo "FAIL no EGL: exit $rc: $err"; fail=$((fail+1))
fi
echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
