#!/usr/bin/env bash
# Installs every Debian package phonglab needs to build, test and run; does nothing when they are there.
# Other systems: docs/headless.md.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev catch2 libstb-dev python3-glad
  libegl-dev libegl-mesa0 libgl1-mesa-dri
  nlohmann-json3-dev libcli11-dev
  clang libclang-rt-14-dev llvm
  xvfb xauth xdotool
  gnuplot-nox
)

# OSMesa, the second headless context, where the distribution still has it (Mesa 25.1 removed it).
if dpkg-query -W -f='${Status}' libosmesa6-dev 2>/dev/null | grep -q "install ok installed" ||
  apt-cache policy libosmesa6-dev 2>/dev/null | grep -q 'Candidate: [0-9]'; then
  packages+=(libosmesa6-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
