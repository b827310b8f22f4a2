#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds the release preset, runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release
ctest --preset release "$@"
