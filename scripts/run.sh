#!/usr/bin/env bash
# The run command of the README: installs what is missing, builds the release preset, starts the viewer.
# Arguments go to phonglab (for instance --scene scenes/four-lights.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
exec build/release/src/phonglab "$@"
