#!/usr/bin/env bash
# eclat graph --editor: the plan lists the editor's ID and outline passes after the graph's own
# (the outline last, reading editor-id from the ID pass); without --editor they are absent;
# --pass editor-outline=off applies to them (disabled, the ID pass still runs).
set -uo pipefail
eclat=$1 pipelines=$2
for p in forward deferred; do
  plan=$("$eclat" graph "$pipelines/$p.json" --editor) || { echo "FAIL: $p --editor exit $?"; exit 1; }
  last=$(echo "$plan" | grep -E '^  [0-9]+\. ' | tail -1)
  [[ $last =~ ^\ \ [0-9]+\.\ editor-outline\ \ \<-\ .*editor-id\ from\ editor-id ]] ||
    { echo "FAIL: $p: last step '$last'"; echo "$plan"; exit 1; }
  echo "$plan" | grep -qE '^  [0-9]+\. editor-id$' || { echo "FAIL: $p: no editor-id step"; echo "$plan"; exit 1; }
  "$eclat" graph "$pipelines/$p.json" | grep -q editor && { echo "FAIL: $p: editor passes without --editor"; exit 1; }
done
plan=$("$eclat" graph "$pipelines/forward.json" --editor --pass editor-outline=off) || { echo "FAIL: --pass exit $?"; exit 1; }
echo "$plan" | grep -q '^disabled: editor-outline$' || { echo "FAIL: outline not disabled"; echo "$plan"; exit 1; }
echo "$plan" | grep -qE '^  [0-9]+\. editor-id$' || { echo "FAIL: the ID pass was culled with the outline off"; exit 1; }
echo "graph --editor: 1 passed, 0 failed"
