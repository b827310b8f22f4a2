#!/usr/bin/env bash
# Fuzzes the scene loader with libFuzzer under ASan and UBSan for a bounded time (60 s, or $1 seconds)
# and fails on any crash, leak, timeout, memory blow-up or sanitizer report. tests/fuzz/corpus seeds
# it and is only read: new inputs go to build/fuzz/corpus-work, a failing input to build/fuzz/findings.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

work=build/fuzz/corpus-work
findings=build/fuzz/findings
log=build/fuzz/fuzz.log
rm -rf "$work"
mkdir -p "$work" "$findings"

status=0
ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  build/fuzz/tests/fuzz/phonglab_scene_fuzzer \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -dict=tests/fuzz/scene.dict -print_final_stats=1 -artifact_prefix="$findings/" \
  "$work" tests/fuzz/corpus >"$log" 2>&1 || status=$?

# libFuzzer prints a line per new input; show where it started and ended, and its totals.
grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::' "$log" || true
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED with status $status; the report (all of it in $log):"
  # From the first report line on, less ASan's shadow-memory map.
  awk '/ERROR: |WARNING: |runtime error: |scene fuzzer: |ALARM: |out-of-memory|deadly signal/ { shown = 1 } shown' "$log" |
    grep -v -E '^(  |=>)0x[0-9a-f]+:|^  [A-Z][A-Za-z ]+: +[0-9a-f]{2}' | head -n 60
  echo "fuzz: the failing input is in $findings/; keep it as tests/fuzz/corpus/finding-*.json with a test"
  exit 1
fi
echo "fuzz: no crash, leak or sanitizer report in ${seconds} s"
