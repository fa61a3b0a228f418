#!/usr/bin/env bash
# eclat render re-executes itself with glibc.malloc.hugetlb=1 where the kernel's THP mode is
# "madvise" (apps/eclat/huge_pages.hpp): its big allocations (llvmpipe's 64 MiB shadow array,
# textures, targets) then sit on huge pages, which --timings shows as "on huge pages X" (from
# /proc/self/smaps_rollup). ECLAT_HUGE_PAGES=0, or a GLIBC_TUNABLES that names the tunable,
# keeps 4 KiB pages; the image is the same byte for byte either way.
set -uo pipefail
eclat=$1 scene=$2 out=$3
mkdir -p "$out"
grep -q '\[madvise\]' /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null ||
  { echo "SKIP: transparent huge pages are not in madvise mode here"; exit 77; }
huge_mib() { sed -n 's/^eclat: memory (MiB): .* | on huge pages \([0-9.]*\)$/\1/p' "$1"; }
render() {  # NAME, then environment assignments
  local name=$1; shift
  env "$@" "$eclat" render "$scene" -o "$out/$name.png" --timings >/dev/null 2>"$out/$name.err" ||
    { echo "FAIL: render ($name)"; cat "$out/$name.err"; exit 1; }
  [[ -n $(huge_mib "$out/$name.err") ]] || { echo "FAIL: no 'on huge pages' in the memory line ($name)"; cat "$out/$name.err"; exit 1; }
}
render huge -u ECLAT_HUGE_PAGES -u GLIBC_TUNABLES
render off ECLAT_HUGE_PAGES=0
render user -u ECLAT_HUGE_PAGES GLIBC_TUNABLES=glibc.malloc.hugetlb=0
awk -v m="$(huge_mib "$out/huge.err")" 'BEGIN { exit !(m >= 2) }' ||
  { echo "FAIL: $(huge_mib "$out/huge.err") MiB on huge pages by default (want >= 2)"; exit 1; }
for name in off user; do
  [[ $(huge_mib "$out/$name.err") == 0.0 ]] || { echo "FAIL: $(huge_mib "$out/$name.err") MiB on huge pages ($name)"; exit 1; }
  cmp -s "$out/huge.png" "$out/$name.png" || { echo "FAIL: the image with huge pages differs ($name)"; exit 1; }
done
echo "huge pages: 1 passed, 0 failed"
