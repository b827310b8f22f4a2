#!/usr/bin/env bash
# The test command of the README, and all that CI runs: installs what is missing, then four stages,
# each announced and timed: (1) the release build and its ctest suite; (2) the asan preset (ASan +
# UBSan) and its whole ctest suite, GPU tests included; (3) 60 s of fuzzing the scene loader
# (scripts/fuzz.sh); (4) the web page built with emscripten and driven in headless Chromium
# (scripts/build_web.sh, tests/web/web_page_test.py; docs/web.md). Every stage runs; the command fails
# if any of them failed. Arguments go to both ctest runs (for instance -L core). PHONGLAB_TEST_STAGES
# picks stages by name (default "release asan fuzz web").
set -uo pipefail
cd "$(dirname "$0")/.."
stages=" ${PHONGLAB_TEST_STAGES:-release asan fuzz web} "
# What the stages named need, nothing more (an unknown name: setup says so).
# shellcheck disable=SC2086
scripts/setup.sh $stages || exit $?

failed=0
passed=0
stage() {
  local key="$1" name="$2" start=$SECONDS
  shift 2
  case "$stages" in *" $key "*) ;; *) return 0 ;; esac
  echo "==== test stage: $name"
  if "$@"; then
    echo "==== test stage passed in $((SECONDS - start)) s: $name"
    passed=$((passed + 1))
  else
    echo "==== test stage FAILED after $((SECONDS - start)) s: $name"
    failed=$((failed + 1))
  fi
}

release() { cmake --preset release && cmake --build --preset release && ctest --preset release "$@"; }
sanitized() { cmake --preset asan && cmake --build --preset asan && ctest --preset asan "$@"; }
# Debian's python3 by its path: python3-selenium is installed for it, whatever python3 is first on PATH.
web_page() { scripts/build_web.sh && /usr/bin/python3 tests/web/web_page_test.py; }

stage release "release build and tests" release "$@"
stage asan "ASan + UBSan build and tests (GPU tests included)" sanitized "$@"
stage fuzz "60 s of fuzzing the scene loader and compare's readers" scripts/fuzz.sh 60
stage web "the web page: its WebAssembly build and the browser test (headless Chromium, SwiftShader)" web_page
[ $((passed + failed)) -gt 0 ] || { echo "test stages: none is named in PHONGLAB_TEST_STAGES=\"$stages\""; exit 2; }
echo "test stages: $passed of $((passed + failed)) passed"
[ "$failed" -eq 0 ]
