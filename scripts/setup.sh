#!/usr/bin/env bash
# Installs every Debian package phonglab needs to build, test and run; does nothing when they are there.
# Names no release's versions: clang's runtime is the one of the clang installed, OSMesa comes where
# the distribution still has it. Other systems: docs/headless.md.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev catch2 libstb-dev python3-glad
  libegl-dev libegl-mesa0 libgl1-mesa-dri
  nlohmann-json3-dev libcli11-dev
  clang llvm
  xvfb xauth xdotool procps
  gnuplot-nox
)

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

install_missing "${packages[@]}"

# libFuzzer and the sanitizers' runtime for clang (the fuzz preset) are packaged per LLVM release:
# take the one that matches the clang just found (14 on Debian 12, 19 on Debian 13).
clang_major="$(clang -dumpversion | cut -d. -f1)"
install_missing "libclang-rt-${clang_major}-dev"

# OSMesa, the second headless context, where the distribution still has it (Mesa 25.1 removed it).
# The package lists were updated above if anything was missing, as on any fresh system.
if installed libosmesa6-dev || available libosmesa6-dev; then
  install_missing libosmesa6-dev
fi

# The web page (docs/web.md) and its stage in scripts/test.sh: emscripten (whose optimiser needs
# acorn), Chromium and its WebDriver, selenium for Debian's python3. Installed where the web stage is
# to run: PHONGLAB_TEST_STAGES unset (its default names web) or naming web; the Debian 13 stage, which
# runs the release stage alone, leaves them out.
web_packages=(emscripten node-acorn chromium chromium-driver python3-selenium)
case " ${PHONGLAB_TEST_STAGES:-web} " in
  *" web "*) install_missing "${web_packages[@]}" ;;
esac
