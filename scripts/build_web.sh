#!/usr/bin/env bash
# Builds the viewer as a web page (docs/web.md) into build/web/web/: index.html (the WebAssembly and
# its JavaScript inside it) and scenes/ beside it. Installs emscripten and the rest first (scripts/setup.sh).
# Usage: scripts/build_web.sh [-jN]
set -euo pipefail
cd "$(dirname "$0")/.."
# What is missing first, the web group included, as the README's other commands do.
scripts/setup.sh web
command -v emcmake >/dev/null || { echo "build_web: no emcmake: install emscripten (scripts/setup.sh, the web group)" >&2; exit 1; }
# Debian's emscripten runs its JavaScript optimiser on the machine's node, which finds acorn here.
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
emcmake cmake --preset web >/dev/null
cmake --build --preset web "${@:--j2}"
page=build/web/web/index.html
echo "built $page ($(du -k "$page" | cut -f1) KiB) with scenes/ beside it;" \
     "serve it with: python3 -m http.server -d build/web/web 8000, then open http://localhost:8000/"
