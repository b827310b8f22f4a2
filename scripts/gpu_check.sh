#!/usr/bin/env bash
# The proof on whatever GL this machine offers, as one table: the GL context, every example scene
# rendered by the GPU and by the reference at 512x512 and compared at the level that GL calls for
# (exact on llvmpipe, conformant elsewhere, with the reference's ties file of that level),
# `phonglab verify --count 60`, and the [gpu] suite on the same context.
#   scripts/gpu_check.sh [BUILD]   (BUILD: a built tree, default build/release)
# The context is the one phonglab picks (PHONGLAB_CONTEXT, GALLIUM_DRIVER and the like pass through:
# GALLIUM_DRIVER=softpipe scripts/gpu_check.sh runs it on softpipe). Exits 1 if any row fails.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
phonglab=$build/src/phonglab
gpu_tests=$build/tests/phonglab_gpu_tests
[ -x "$phonglab" ] || { echo "$0: no $phonglab (build first: cmake --build --preset release)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
rows=()
row() { rows+=("| $1 | $2 |"); }

context=$("$phonglab" render --size 64x64 -o "$work/probe.png" 2>&1 | sed -n 's/^GL renderer: //p')
[ -n "$context" ] || { echo "$0: no GL context: $("$phonglab" render --size 64x64 -o "$work/probe.png" 2>&1)" >&2; exit 1; }
row "GL context" "$context"
# The level compare holds this GL's images to, and the ties file of that level.
if [[ $context == llvmpipe* ]]; then level=exact kind=ties; else level=conformant kind=conformant; fi

for scene in scenes/*.json; do
  name=$(basename "$scene" .json)
  "$phonglab" render --size 512x512 --scene "$scene" -o "$work/$name.gpu.png" >/dev/null 2>&1
  "$phonglab" render --size 512x512 --scene "$scene" --backend reference -o "$work/$name.png" >/dev/null 2>&1
  ties=()
  [ -e "$work/$name.$kind.png" ] && ties=(--ties "$work/$name.$kind.png")
  out=$("$phonglab" compare "$work/$name.gpu.png" "$work/$name.png" "${ties[@]}" 2>&1)
  verdict=$(tail -n 1 <<<"$out")
  lines=$(sed -n 's/^lines: *\([0-9]*\) judged as lines.*, \([0-9]*\) failed.*/, lines judged \1, failed \2/p' <<<"$out")
  marked=$(sed -n 's/^ties: *\([0-9]*\) pixels.*, \([0-9]*\) decided.*/, ties marked \1, taken \2/p' <<<"$out")
  row "$name (512x512)" "$verdict at the $(sed -n 's/^level: *\([a-z]*\).*/\1/p' <<<"$out") level$marked$lines"
  [ "$verdict" = match ] || failed=1
done

# verify also holds each egg view to the error target against the exact surface; a view that misses
# it makes verify exit 1, and is a tessellation figure, not the match: its own row says so.
verify=$("$phonglab" verify --count 60 2>&1)
status=$?
matched=$(sed -n 's/^GPU matches the reference *//p' <<<"$verify")
row "verify --count 60: GPU matches the reference" "$matched, $(sed -n 's/^the match at the //p' <<<"$verify")"
row "verify --count 60: egg views within the error target" "$(sed -n 's/^  both (the target) *//p' <<<"$verify") (verify's exit status $status)"
[[ $matched =~ ^([0-9]+)\ /\ ([0-9]+) ]] && [ "${BASH_REMATCH[1]}" = "${BASH_REMATCH[2]}" ] || failed=1

if [ -x "$gpu_tests" ]; then
  "$gpu_tests" >"$work/gpu-tests.log" 2>&1
  summary=$(grep -E '^(All tests passed|test cases:)' "$work/gpu-tests.log")
  skipped=$(grep -c '^PHONGLAB-SKIPPED' "$work/gpu-tests.log")
  # Catch prints a test's name under a line of dashes and "FAILED:" under it for each failed check.
  failing=$(awk 'length($0) == 79 && /^-+$/ { if (!open) { getline; name = $0 } open = !open; next }
              /FAILED:$/ && !seen[name]++ { print name }' \
    "$work/gpu-tests.log" | head -n 5 | paste -sd ';' -)
  row "[gpu] suite" "${summary:-no summary}; $skipped skipped (what only llvmpipe, or 4 samples, can show)${failing:+; failed: $failing}"
  grep -q '^All tests passed' <<<"$summary" || failed=1
else
  row "[gpu] suite" "not built ($gpu_tests)"
fi

echo "| check on this GL | result |"
echo "| --- | --- |"
printf '%s\n' "${rows[@]}"
exit $failed
