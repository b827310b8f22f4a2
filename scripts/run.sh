#!/usr/bin/env bash
# The run command of the README: installs what the viewer and the command line need and is missing
# (not the tests' tools, nor the web page's), builds the release preset, starts the viewer.
# Arguments go to phonglab (for instance --scene scenes/four-lights.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh run
cmake --preset release >/dev/null
cmake --build --preset release
exec build/release/src/phonglab "$@"
