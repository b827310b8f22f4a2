#!/usr/bin/env bash
# The test command of the README, and all that CI runs: installs what is missing, then three stages,
# each announced and timed: (1) the release build and its ctest suite; (2) the asan preset (ASan +
# UBSan) and its whole ctest suite, GPU tests included; (3) 60 s of fuzzing the scene loader
# (scripts/fuzz.sh). Every stage runs; the command fails if any of them failed. Arguments go to both
# ctest runs (for instance -L core).
set -uo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh || exit 1

failed=0
passed=0
stage() {
  local name="$1" start=$SECONDS
  shift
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

stage "release build and tests" release "$@"
stage "ASan + UBSan build and tests (GPU tests included)" sanitized "$@"
stage "60 s of fuzzing the scene loader" scripts/fuzz.sh 60
echo "test stages: $passed of $((passed + failed)) passed"
[ "$failed" -eq 0 ]
