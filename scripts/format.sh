#!/usr/bin/env bash
# Formats our C++ sources with the committed .clang-format (clang-format 16: the options it uses
# and the output differ between versions, so one version is pinned).
#   bash scripts/format.sh           rewrites every file that differs
#   bash scripts/format.sh --check   changes nothing; lists the files that differ, exit 1 if any
# Our sources: every tracked .cpp/.hpp/.h outside tests/data (fixtures kept as they are).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: bash scripts/format.sh [--check]" >&2; exit 2 ;;
esac

clang_format=${CLANG_FORMAT:-clang-format-16}
if ! command -v "$clang_format" >/dev/null; then
  echo "format.sh: $clang_format not found (Debian 12: apt-get install clang-format-16)" >&2
  exit 2
fi
version=$("$clang_format" --version)
if [[ "$version" != *"version 16."* ]]; then
  echo "format.sh: $clang_format is not clang-format 16 ($version); set CLANG_FORMAT" >&2
  exit 2
fi

mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' '*.h' ':!:tests/data/**')
if [[ $check -eq 0 ]]; then
  "$clang_format" -i --style=file "${files[@]}"
  echo "format.sh: formatted ${#files[@]} files"
  exit 0
fi

differ=()
for f in "${files[@]}"; do
  if ! "$clang_format" --dry-run --Werror --style=file "$f" >/dev/null 2>&1; then differ+=("$f"); fi
done
if [[ ${#differ[@]} -gt 0 ]]; then
  printf '%s\n' "${differ[@]}"
  echo "format.sh: ${#differ[@]} of ${#files[@]} files differ from .clang-format (bash scripts/format.sh fixes them)" >&2
  exit 1
fi
echo "format.sh: all ${#files[@]} files match .clang-format"
