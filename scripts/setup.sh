#!/usr/bin/env bash
# Installs the Debian packages phonglab needs for what is to be done; does nothing when they are there.
# usage: setup.sh [GROUP...], each GROUP one of (none given: all of them)
#   run      build phonglab and run the viewer and the command line (scripts/run.sh; bench's plots: gnuplot)
#   release  the same, and the tests' tools: Xvfb, xdotool and procps for the viewer's tests
#   asan     as release, and llvm's symbolizer, which names the frames of ASan's reports
#   fuzz     clang and its libFuzzer runtime (scripts/fuzz.sh)
#   web      emscripten, Chromium and its WebDriver, selenium (scripts/build_web.sh, the browser test)
# Names no release's versions: clang's runtime is the one of the clang installed, OSMesa comes where
# the distribution still has it. Other systems: docs/headless.md.
set -euo pipefail

build_packages=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev catch2 libstb-dev python3-glad libimgui-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri
  nlohmann-json3-dev libcli11-dev
  gnuplot-nox
)
test_tools=(xvfb xauth xdotool procps)
# emscripten's JavaScript optimiser needs acorn; selenium is installed for Debian's python3.
web_packages=(emscripten node-acorn chromium chromium-driver python3-selenium)

groups=" ${*:-run release asan fuzz web} "
for group in $groups; do
  case "$group" in
    run | release | asan | fuzz | web) ;;
    *) echo "setup: unknown group '$group' (run, release, asan, fuzz, web)" >&2; exit 2 ;;
  esac
done
wants() { [[ "$groups" == *" $1 "* ]]; }

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
updated=0

# (Each reads the whole output before matching: `grep -q` in a pipe would stop reading at the first
# match, and under pipefail the writer's SIGPIPE would make a match count as a failure.)
installed() { [ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" = "install ok installed" ]; }
available() { [[ "$(apt-cache policy "$1" 2>/dev/null)" == *"Candidate: "[0-9]* ]]; }

# install_missing PACKAGE...: installs those not installed, updating the package lists once a run.
install_missing() {
  local missing=() p
  for p in "$@"; do installed "$p" || missing+=("$p"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  if [ "$updated" -eq 0 ]; then
    $sudo apt-get update -qq
    updated=1
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

install_missing "${build_packages[@]}"
# OSMesa, the second headless context, where the distribution still has it (Mesa 25.1 removed it).
# The package lists were updated above if anything was missing, as on any fresh system.
if installed libosmesa6-dev || available libosmesa6-dev; then
  install_missing libosmesa6-dev
fi
if wants release || wants asan; then install_missing "${test_tools[@]}"; fi
if wants asan || wants fuzz; then install_missing llvm; fi
# libFuzzer and the sanitizers' runtime for clang (the fuzz preset) are packaged per LLVM release:
# take the one that matches the clang just found (14 on Debian 12, 19 on Debian 13).
if wants fuzz; then
  install_missing clang
  install_missing "libclang-rt-$(clang -dumpversion | cut -d. -f1)-dev"
fi
if wants web; then install_missing "${web_packages[@]}"; fi
