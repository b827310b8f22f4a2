#!/usr/bin/env bash
# Under the asan preset, with its LeakSanitizer suppressions in force: a frame drawn through Mesa
# leaves nothing that the suppressions do not cover (exit 0), and an image that phonglab's code
# loses on purpose is still reported, alone, with its allocation's stack (tests/sanitizers/
# deliberate_leak.cpp). usage: leak_still_reported.sh DELIBERATE_LEAK_BINARY
set -uo pipefail
binary="$1"
fail() { echo "FAIL: $*"; exit 1; }

[[ "${LSAN_OPTIONS:-}" == *suppressions=*lsan-system.supp* ]] ||
    fail "LSAN_OPTIONS does not name the suppressions (run it through ctest --preset asan): '${LSAN_OPTIONS:-}'"
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=1"

"$binary" --no-leak > clean.txt 2>&1
status=$?
[ "$status" -eq 77 ] && { cat clean.txt; exit 77; }
[ "$status" -eq 0 ] || fail "a frame with no leak of phonglab's exited $status:"$'\n'"$(cat clean.txt)"

"$binary" > leak.txt 2>&1
status=$?
[ "$status" -ne 0 ] || fail "the deliberate leak was not reported (exit 0):"$'\n'"$(cat leak.txt)"
grep -q "ERROR: LeakSanitizer: detected memory leaks" leak.txt || fail "no LeakSanitizer report:"$'\n'"$(cat leak.txt)"
grep -q "in leak_an_image_on_purpose" leak.txt || fail "the report does not name the leaking function:"$'\n'"$(cat leak.txt)"
# The Image (its size on this platform) and its 4096 bytes of pixels, nothing else: Mesa's leaks
# in the same process stay suppressed.
summary=$(grep "^SUMMARY: AddressSanitizer:" leak.txt)
[[ "$summary" =~ ([0-9]+)\ byte\(s\)\ leaked\ in\ 2\ allocation\(s\) ]] && [ "${BASH_REMATCH[1]}" -gt 4096 ] &&
    [ "${BASH_REMATCH[1]}" -le 4200 ] || fail "expected the image's two allocations alone, got: $summary"
echo "passed: nothing leaked beside Mesa's suppressed leaks; the deliberate leak reported alone: $summary"
