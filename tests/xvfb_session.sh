# Sourced by the viewer tests (tests/app/viewer/viewer_e2e.sh, tests/soak/viewer_soak.sh): the tools they
# need, a work folder kept when a run fails, fail(), and a private Xvfb on a display it picks itself.
# They set app_pid to the viewer's pid (cleanup kills it) and passed=1 at the end.

# require_tools TOOL...: exit 77 (ctest: skipped) when one is missing.
require_tools() {
  for tool in "$@"; do
    command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed (scripts/setup.sh installs it)"; exit 77; }
  done
}

# A fresh work folder, made the current one; removed at exit when passed=1, else kept and named.
start_session() {
  work=$(mktemp -d)
  xvfb_pid="" app_pid="" passed=0
  trap cleanup EXIT
  cd "$work" || exit 1
}
cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  if [ "$passed" = 1 ]; then rm -rf "$work"; else echo "kept the files of the failed run in $work"; fi
}

# fail MESSAGE: says why, then the viewer's console and stderr (their last log_lines lines when
# log_lines is set), and exits 1.
fail() {
  echo "FAIL: $*"
  local show=(cat)
  [ -n "${log_lines:-}" ] && show=(tail -n "$log_lines")
  echo "--- console:"; "${show[@]}" "$work/console.txt" 2>/dev/null || true
  echo "--- stderr:"; "${show[@]}" "$work/stderr.txt" 2>/dev/null || true
  exit 1
}

# A private X server on a free display: Xvfb picks the number and writes it to fd 3; DISPLAY is set.
start_xvfb() {
  exec 3>display.txt
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp >xvfb.txt 2>&1 &
  xvfb_pid=$!
  exec 3>&-
  for _ in $(seq 100); do [ -s display.txt ] && break; sleep 0.1; done
  [ -s display.txt ] || fail "Xvfb did not start: $(cat xvfb.txt)"
  export DISPLAY=":$(head -1 display.txt)"
}
