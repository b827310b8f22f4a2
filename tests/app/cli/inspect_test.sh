#!/usr/bin/env bash
# phonglab inspect as a user runs it. bad-input: a malformed pixel or size, a pixel outside the image,
# one that sees only the background, a missing scene: each exits 2 with one clear line and prints
# nothing on stdout. terms: for both lighting models and both shading rates, at several pixels, the
# JSON's base plus its lights' contributions, clamped, is its colour; per vertex the weighted vertex
# colours are that colour too; the reference drew that colour in 8 bits, and (with a headless
# context) the GPU drew the reference's colour.
# Usage: inspect_test.sh PHONGLAB SECTION [CONTEXTS]
set -uo pipefail

phonglab="$(realpath "$1")"
section="$2"
contexts=" ${3-egl osmesa} "
work="$(mktemp -d "${TMPDIR:-/tmp}/phonglab-inspect.XXXXXX")"
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAILED: $*"
  failures=$((failures + 1))
}

# refused "FIRST LINE OF STDERR" ARGS...: exit 2, that message, nothing on stdout.
refused() {
  local want="$1"
  shift
  "$phonglab" inspect "$@" >"$work/out" 2>"$work/err"
  local status=$?
  local first
  first="$(grep -v '^libEGL warning: ' "$work/err" | head -n 1)"
  [ "$status" -eq 2 ] || fail "inspect $*: exit $status, want 2"
  [ "$first" = "$want" ] || fail "inspect $*: stderr '$first', want '$want'"
  [ ! -s "$work/out" ] || fail "inspect $*: printed on stdout: $(cat "$work/out")"
}

bad_input() {
  refused "phonglab inspect: --pixel 12: expected X,Y, two non-negative integers" --pixel 12
  refused "phonglab inspect: --pixel 1,2,3: expected X,Y, two non-negative integers" --pixel 1,2,3
  refused "phonglab inspect: --pixel -1,5: expected X,Y, two non-negative integers" --pixel -1,5
  refused "phonglab inspect: --pixel a,b: expected X,Y, two non-negative integers" --pixel a,b
  refused "phonglab inspect: --size 0x10: expected WxH, each in [1, 16384]" --pixel 1,1 --size 0x10
  refused "phonglab inspect: --pixel 64,10: outside the 64x64 image (x in [0, 63], y in [0, 63])" \
    --pixel 64,10 --size 64x64
  refused "phonglab inspect: --pixel 0,0: sees no object there, only the background" --pixel 0,0 --size 64x64
  refused "$work/none.json: cannot open: No such file or directory" --pixel 1,1 --scene "$work/none.json"
  "$phonglab" inspect >"$work/out" 2>"$work/err"
  [ $? -eq 2 ] || fail "inspect without --pixel: not exit 2"
}

# A scene: the default one with the lighting model and shading rate given.
scene_with() {
  "$phonglab" scene --default | python3 -c '
import json, sys
scene = json.load(sys.stdin)
scene["lighting"]["model"], scene["lighting"]["shading"] = sys.argv[1], sys.argv[2]
json.dump(scene, sys.stdout)' "$1" "$2" >"$work/$1-$2.json"
}

# check_json FILE GPU(0|1): the sum property and the drawn colours.
check_json() {
  python3 - "$1" "$2" <<'PY' || fail "$1: $(cat "$1" | head -c 300)"
import json, sys
d = json.load(open(sys.argv[1]))
clamp = lambda x: min(max(x, 0.0), 1.0)
sums = [clamp(d["base"][c] + sum(l["contribution"][c] for l in d["lights"])) for c in range(3)]
vertex_clamped = False
if d["shading"] == "vertex":
    blend = [sum(v["weight"] * v["colour"][c] for v in d["vertices"]) for c in range(3)]
    assert all(abs(blend[c] - d["colour"][c]) < 1e-9 for c in range(3)), ("weights", blend, d["colour"])
    assert abs(sum(v["weight"] for v in d["vertices"]) - 1) < 1e-9
    for v in d["vertices"]:
        raw = [v["base"][c] + sum(l["contribution"][c] for l in v["lights"]) for c in range(3)]
        vertex_clamped |= any(x < 0 or x > 1 for x in raw)
if not vertex_clamped:
    assert all(abs(sums[c] - d["colour"][c]) < 1e-9 for c in range(3)), ("sum", sums, d["colour"])
assert all(abs(round(d["colour"][c] * 255) - round(d["reference"][c] * 255)) <= 1 for c in range(3)), "reference"
if sys.argv[2] == "1":
    assert d["gpu"] is not None, d["gpu_note"]
    assert all(abs(d["gpu"][c] - d["reference"][c]) * 255 <= 1.01 for c in range(3)), ("gpu", d["gpu"], d["reference"])
assert len(d["lights"]) == 2 and all("contribution" in l for l in d["lights"])
print(d["model"], d["shading"], d["pixel"], "colour", [round(x * 255, 2) for x in d["colour"]],
      "a vertex colour clamped: the weighted vertex colours checked" if vertex_clamped else "base + contributions ok")
PY
}

terms() {
  local gpu=0
  [ "$contexts" != "  " ] && gpu=1
  for model in phong fixed-function; do
    for shading in fragment vertex; do
      scene_with "$model" "$shading"
      for pixel in 400,300 330,460 432,378 470,380; do
        local json="$work/$model-$shading-$pixel.out"
        "$phonglab" inspect --scene "$work/$model-$shading.json" --pixel "$pixel" --json >"$json" 2>"$work/err" ||
          { fail "$model $shading $pixel: exit $?: $(cat "$work/err")"; continue; }
        check_json "$json" "$gpu"
      done
      "$phonglab" inspect --scene "$work/$model-$shading.json" --pixel 400,300 >"$work/text" 2>&1 || fail "text: exit $?"
      grep -q '^sum: ' "$work/text" && grep -q '^colour (reference): ' "$work/text" && grep -q '^exact surface: ' "$work/text" ||
        fail "$model $shading: the text lacks its sum, colour or exact lines: $(cat "$work/text")"
    done
  done
}

case "$section" in
  bad-input) bad_input ;;
  terms) terms ;;
  *) echo "unknown section $section"; exit 2 ;;
esac
[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
echo "inspect $section: all passed"
