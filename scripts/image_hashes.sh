#!/usr/bin/env bash
# SHA-256 of every image a build renders for a fixed set of views, to show that a change keeps
# behaviour: run it with the binaries before and after, then diff the two lists (sorted by name).
#   scripts/image_hashes.sh BINARY OUTDIR   (BINARY: a build's src/phonglab; OUTDIR: made, must not exist)
# The views: every scenes/*.json (800x800) and tests/regression/*.json (the size in its name), each
# through the gl, reference and exact backends (the reference's .ties.png and .conformant.png too);
# and the 100 views of `phonglab verify --count 100` (seed 1, sides up to 1024): verify keeps no
# images, so scripts/sweep_scenes.cpp, compiled against the same build's phonglab_core, writes those
# scenes out and they are rendered the same way. verify's own report is kept as well (verify.txt,
# without its one timing line) and hashed with the images, as are the sweep's scene files and what
# render printed (render-logs.txt, OUTDIR written as such). OUTDIR/hashes.txt is the list.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BINARY OUTDIR" >&2; exit 2; }
binary=$(realpath "$1")
out=$2
mkdir "$out"
out=$(realpath "$out")
build=$(dirname "$(dirname "$binary")")
source_dir=$(sed -n 's/^phonglab_SOURCE_DIR:STATIC=//p' "$build/CMakeCache.txt")
[ -d "$source_dir" ] || { echo "$0: no phonglab_SOURCE_DIR in $build/CMakeCache.txt" >&2; exit 2; }
jobs=${JOBS:-$(nproc)}

mkdir -p "$out/scenes" "$out/images"
cp "$source_dir"/scenes/*.json "$out/scenes/"
for f in "$source_dir"/tests/regression/*.json; do cp "$f" "$out/scenes/regression-$(basename "$f")"; done
c++ -std=c++20 -O1 -I"$source_dir/include" "$source_dir/scripts/sweep_scenes.cpp" \
    "$build/src/libphonglab_core.a" -o "$out/sweep_scenes"
"$out/sweep_scenes" 1 100 1024 "$out/scenes"

# One scene through one backend; the size from a WxH before .json, else 800x800.
render_one() {
  local binary=$1 out=$2 scene=$3 backend=$4 stem size
  stem=$(basename "$scene" .json)
  size=$(sed -n 's/.*-\([0-9]*x[0-9]*\)$/\1/p' <<<"$stem")
  "$binary" render --scene "$scene" --backend "$backend" --size "${size:-800x800}" \
    -o "$out/images/$stem.$backend.png" >"$out/images/$stem.$backend.log" 2>&1 ||
    echo "exit $?" >>"$out/images/$stem.$backend.log"
}
export -f render_one
for scene in "$out"/scenes/*.json; do
  for backend in gl reference exact; do printf '%s\0%s\0' "$scene" "$backend"; done
done | xargs -0 -n 2 -P "$jobs" bash -c 'render_one "$0" "$1" "$2" "$3"' "$binary" "$out"

"$binary" verify --count 100 2>/dev/null | grep -v '^auto estimate at 1024x1024: median' >"$out/verify.txt" || true

cd "$out"
for log in images/*.log; do echo "== $log"; sed "s|$out|OUTDIR|g" "$log"; done >render-logs.txt
sha256sum images/*.png scenes/case-*.json render-logs.txt verify.txt | sort -k 2 >hashes.txt
echo "$(wc -l <hashes.txt) hashes in $out/hashes.txt"
