#!/usr/bin/env bash
# Every rule that depends only on the pass graph and the command line is the graph compiler's:
# for each broken pipeline in tests/data/bad-pipelines, `eclat graph` and `eclat render` must
# both exit 2 and print the same one-line error, naming the file, line:col and JSON pointer
# (checked against expected.tsv), and render must write no image.
set -uo pipefail
eclat=$1 dir=$2 scene=$3 work=$4
mkdir -p "$work"
dir=$(cd "$dir" && pwd)  # render names the pipeline by its absolute path; graph as given
fail=0 pass=0
check() {  # file, arguments for both commands (- = --size 64x64), expected text
  local file=$1 want="$dir/$1$3" out="$work/${1%.json}.png" args=(--size 64x64)
  [[ "$2" != "-" ]] && read -r -a args <<<"$2"
  rm -f "$out"
  local graph_err render_err graph_rc render_rc
  graph_err=$("$eclat" graph "$dir/$file" "${args[@]}" 2>&1 >/dev/null); graph_rc=$?
  render_err=$("$eclat" render "$scene" --pipeline "$dir/$file" -o "$out" "${args[@]}" 2>&1 >/dev/null); render_rc=$?
  if [[ $graph_rc -ne 2 || $render_rc -ne 2 ]]; then
    echo "FAIL $file: graph exit $graph_rc, render exit $render_rc (want 2 and 2): graph: $graph_err render: $render_err"; return 1
  fi
  if [[ "$graph_err" != "$render_err" ]]; then
    echo "FAIL $file: the commands disagree"; echo "  graph:  $graph_err"; echo "  render: $render_err"; return 1
  fi
  if [[ $(wc -l <<<"$graph_err") -ne 1 ]]; then echo "FAIL $file: not one line: $graph_err"; return 1; fi
  if [[ "$graph_err" != "eclat: error: $want"* ]]; then echo "FAIL $file: want 'eclat: error: $want...', got: $graph_err"; return 1; fi
  if [[ -e "$out" ]] || compgen -G "$work/.*tmp*" >/dev/null; then echo "FAIL $file: render left an output file"; return 1; fi
  echo "PASS $file: ${graph_err#eclat: error: $dir/}"
}
while IFS=$'\t' read -r file args want; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  if check "$file" "$args" "$want"; then pass=$((pass+1)); else fail=$((fail+1)); fi
done < "$dir/expected.tsv"
# The size rule depends on --size: the same pipeline fits at the default size.
if "$eclat" graph "$dir/texture-too-large.json" --size 64x64 >/dev/null; then pass=$((pass+1)); else
  echo "FAIL texture-too-large.json at 64x64: refused"; fail=$((fail+1)); fi
echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
