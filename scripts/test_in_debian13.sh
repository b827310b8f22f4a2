#!/usr/bin/env bash
# The README's two commands in a fresh Debian 13 (trixie) root, on a fresh clone of this repository's
# HEAD (commit first): scripts/test.sh with every stage (release, ASan + UBSan, fuzzing, the web
# page), then scripts/run.sh, which without a display must render phonglab.png. CI runs it after the
# usual stages (.ci/run). Needs root (or sudo) for debootstrap, mount and chroot; on a system that is
# Debian 13 already, says so and does nothing. PHONGLAB_TEST_STAGES, where set, picks the stages here
# too (for instance "release" for a quick look).
#
# The base root, made by `debootstrap --variant=minbase trixie` once, and apt's downloaded packages
# are kept in $PHONGLAB_DEBIAN13_CACHE (default /var/cache/phonglab/debian13), outside the clone, so
# later runs reuse them; remove that folder to start from nothing. Each run copies the base root,
# installs into the copy with scripts/setup.sh, and removes the copy when it passed.
set -euo pipefail
cd "$(dirname "$0")/.."
repo="$(pwd)"

if [ "$(. /etc/os-release && echo "${ID:-}-${VERSION_ID:-}")" = debian-13 ]; then
  echo "debian 13: this system is Debian 13; the stages above ran on it: skipped"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
cache="${PHONGLAB_DEBIAN13_CACHE:-/var/cache/phonglab/debian13}"
base="$cache/base"
archives="$cache/archives"
root="$cache/run"

# The mount points under $root, deepest first.
mounts_under_root() { awk -v r="$root/" 'index($2, r) == 1 { print $2 }' /proc/mounts | sort -r; }
unmount_root() {
  local m
  for m in $(mounts_under_root); do $sudo umount -l "$m" 2>/dev/null || true; done
}
# Removes $root, never while anything is mounted under it (a bind mount of /dev would go with it).
remove_root() {
  unmount_root
  if [ -n "$(mounts_under_root)" ]; then
    echo "debian 13: still mounted under $root, left in place: $(mounts_under_root | tr '\n' ' ')"
    return 1
  fi
  $sudo rm -rf "$root"
}

if ! command -v debootstrap >/dev/null; then
  echo "debian 13: installing debootstrap"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends debootstrap
fi

$sudo mkdir -p "$cache" "$archives/partial"
if [ ! -d "$base" ]; then
  echo "debian 13: making the base root in $base (debootstrap, once)"
  $sudo rm -rf "$base.partial"
  $sudo debootstrap --variant=minbase trixie "$base.partial" >"$cache/debootstrap.log" 2>&1 ||
    { echo "debian 13: debootstrap failed; its log: $cache/debootstrap.log"; tail -n 20 "$cache/debootstrap.log"; exit 1; }
  $sudo mv "$base.partial" "$base"
fi

remove_root
$sudo cp -a "$base" "$root"
trap unmount_root EXIT
$sudo cp /etc/resolv.conf "$root/etc/resolv.conf"
$sudo mount -t proc proc "$root/proc"
$sudo mount --rbind /dev "$root/dev"
$sudo mount --make-rslave "$root/dev"
$sudo mount --bind "$archives" "$root/var/cache/apt/archives"
$sudo git clone --quiet "$repo" "$root/phonglab"
echo "debian 13: $(. "$root/etc/os-release" && echo "$PRETTY_NAME"), debian_version $(cat "$root/etc/debian_version"), clone of $(git rev-parse --short HEAD)"

# in_root [--isolated] COMMAND: runs it as root in the root, in the clone, with a clean environment.
# --isolated: in a network namespace of its own, so that the root's Xvfb and any on the host never
# meet on one display's socket (the tests need no network; installing does).
in_root() {
  local isolate=()
  if [ "$1" = --isolated ]; then
    isolate=(unshare --net sh -c 'ip link set lo up 2>/dev/null; exec "$@"' sh)
    shift
  fi
  $sudo "${isolate[@]}" chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 CI="${CI:-}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin bash -c "cd /phonglab && $1"
}

# 1. The run command first, on the bare root: it installs what the viewer needs and nothing of the
# tests' or the web page's, builds the release preset (the release stage below reuses that build) and,
# without a display, renders phonglab.png.
status=0
echo "debian 13: scripts/run.sh on the bare root (its output: $root/run.log)"
start=$SECONDS
if in_root "env -u DISPLAY scripts/run.sh >/run.log 2>&1 && test -s phonglab.png"; then
  $sudo cp "$root/phonglab/phonglab.png" "$cache/phonglab.png"
  echo "debian 13: scripts/run.sh rendered phonglab.png in $((SECONDS - start)) s (a copy to look at: $cache/phonglab.png)"
  extra=$(in_root 'for p in emscripten chromium chromium-driver python3-selenium clang xvfb xdotool; do
                     dpkg-query -W -f="\${Status} \${Package}\n" "$p" 2>/dev/null; done | sed -n "s/^install ok installed //p"')
  if [ -n "$extra" ]; then
    status=1
    echo "debian 13: scripts/run.sh FAILED: it installed what it does not run: ${extra//$'\n'/ }"
  fi
else
  status=1
  tail -n 30 "$root/run.log"
  echo "debian 13: scripts/run.sh FAILED: no phonglab.png"
fi

# 2. The test command with its stages (the tests' tools, clang, emscripten and Chromium come now).
stages="${PHONGLAB_TEST_STAGES:-release asan fuzz web}"
echo "debian 13: scripts/setup.sh $stages (its output: $root/setup.log)"
# shellcheck disable=SC2086
in_root "scripts/setup.sh $stages >/setup.log 2>&1" || { tail -n 30 "$root/setup.log"; echo "debian 13: setup FAILED"; exit 1; }
in_root 'dpkg-query -W -f="debian 13: \${Package} \${Version}\n" libegl-mesa0 llvm clang catch2 libglfw3-dev \
           libglm-dev libcli11-dev nlohmann-json3-dev emscripten chromium 2>/dev/null' || true
in_root --isolated "PHONGLAB_TEST_STAGES='$stages' scripts/test.sh" || status=1
if [ "$status" -eq 0 ]; then
  remove_root
  echo "debian 13: passed"
else
  unmount_root
  echo "debian 13: FAILED (status $status); the root is kept in $root"
fi
exit "$status"
