#!/usr/bin/env bash
# Fuzzes the scene loader and compare's readers (the image, its records, the ties file and its line
# record) with libFuzzer under ASan and UBSan for a bounded time (60 s in all, or $1 seconds, half
# each) and fails on any crash, leak, timeout, memory blow-up or sanitizer report. tests/fuzz/corpus
# and tests/fuzz/compare-corpus seed them and are only read: new inputs go to
# build/fuzz/<fuzzer>-work, a failing input to build/fuzz/findings.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

findings=build/fuzz/findings
mkdir -p "$findings"

# One fuzzer for its share of the time: NAME CORPUS MAX_LEN [libFuzzer options...]; prints its
# totals, and on a failure the report and where the input is.
fuzz_one() {
  local name=$1 corpus=$2 max_len=$3 status=0
  shift 3
  local work=build/fuzz/$name-work log=build/fuzz/$name.log
  rm -rf "$work"
  mkdir -p "$work"
  echo "fuzz: $name, $((seconds / 2)) s"
  ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "build/fuzz/tests/fuzz/phonglab_${name}_fuzzer" \
    -max_total_time="$((seconds / 2))" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
    -print_final_stats=1 -artifact_prefix="$findings/$name-" "$@" "$work" "$corpus" >"$log" 2>&1 || status=$?
  # libFuzzer prints a line per new input; show where it started and ended, and its totals.
  grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::' "$log" || true
  [ "$status" -eq 0 ] && return 0
  echo "fuzz: $name FAILED with status $status; the report (all of it in $log):"
  # From the first report line on, less ASan's shadow-memory map.
  awk '/ERROR: |WARNING: |runtime error: |fuzzer: |ALARM: |out-of-memory|deadly signal/ { shown = 1 } shown' "$log" |
    grep -v -E '^(  |=>)0x[0-9a-f]+:|^  [A-Z][A-Za-z ]+: +[0-9a-f]{2}' | head -n 60
  echo "fuzz: the failing input is in $findings/; keep it in $corpus as finding-* with a test"
  return 1
}

status=0
fuzz_one scene tests/fuzz/corpus 4096 -dict=tests/fuzz/scene.dict || status=1
fuzz_one compare tests/fuzz/compare-corpus 65536 || status=1
[ "$status" -eq 0 ] || exit 1
echo "fuzz: no crash, leak or sanitizer report in ${seconds} s"
