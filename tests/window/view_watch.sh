# Sourced by the window tests that edit a file under a running `eclat view --watch`: start the
# view in the background and wait until it watches, save a JSON edit by rename (as editors do),
# and wait for the view's scripted run to end.

# start_watching_view LOG VIEW_ARGS...: `$eclat view VIEW_ARGS...` with stderr in LOG; sets $view_pid.
start_watching_view() {
  local log=$1; shift
  "$eclat" view "$@" 2>"$log" &
  view_pid=$!
  trap 'kill $view_pid 2>/dev/null || true; wait $view_pid 2>/dev/null || true' EXIT
  for _ in $(seq 600); do
    grep -q "eclat view: watching" "$log" && return 0
    kill -0 $view_pid 2>/dev/null || { echo "FAIL: eclat view exited before watching:"; cat "$log"; exit 1; }
    sleep 0.05
  done
}

# edit_json_by_rename FILE PYTHON: runs PYTHON with `doc` the parsed FILE, then writes FILE.tmp
# and renames it over FILE.
edit_json_by_rename() {
  python3 - "$1" "$2" <<'PY'
import json, os, sys
path, edit = sys.argv[1], sys.argv[2]
doc = json.load(open(path))
exec(edit)
open(path + ".tmp", "w").write(json.dumps(doc, indent=1))
os.replace(path + ".tmp", path)
PY
}

# finish_view LOG: waits for the view started above; its failure fails the test.
finish_view() {
  wait $view_pid || { echo "FAIL: eclat view failed:"; cat "$1"; exit 1; }
  trap - EXIT
}
