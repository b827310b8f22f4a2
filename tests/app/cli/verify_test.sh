#!/usr/bin/env bash
# phonglab verify as a user runs it: a short sweep prints its table and exits 0; bad options exit 2.
set -u
phonglab=$1
fail() { echo "FAIL: $*"; exit 1; }

out=$("$phonglab" verify --count 3 --seed 1 --max-side 64 2>/dev/null); status=$?
[ "$status" -eq 0 ] || fail "verify --count 3 exited $status: $out"
grep -q "GPU matches the reference *3 / 3" <<<"$out" || fail "no match line: $out"
grep -q "both (the target)" <<<"$out" || fail "no target line: $out"
grep -q "auto estimate at 1024x1024: median" <<<"$out" || fail "no estimate time: $out"

"$phonglab" verify --count 0 >/dev/null 2>&1; status=$?
[ "$status" -eq 2 ] || fail "verify --count 0 exited $status, want 2"
"$phonglab" verify --max-side 10 >/dev/null 2>&1; status=$?
[ "$status" -eq 2 ] || fail "verify --max-side 10 exited $status, want 2"
# Past 4096 a view's area-sampled truth would outgrow the memory budget (docs/memory.md).
err=$("$phonglab" verify --max-side 4097 2>&1 >/dev/null); status=$?
[ "$status" -eq 2 ] || fail "verify --max-side 4097 exited $status, want 2"
# CLI11's words: "4097 not in range 64 to 4096" (2.1), "Value 4097 not in range [64 - 4096]" (2.4).
case "$err" in *"--max-side"*"4097 not in range"*"64"*"4096"*) ;; *) fail "verify --max-side 4097 said: $err" ;; esac
echo "verify: ok"
