#!/bin/bash
# `phonglab verify` on Mesa's second rasterizer, softpipe: a few views held to the conformant level.
# Usage: softpipe_slice.sh PHONGLAB. Exits 77 (skipped) where GALLIUM_DRIVER=softpipe does not reach
# softpipe (a hardware GPU first on the EGL device platform, or a Mesa without it).
set -u
phonglab=$1
out=$(GALLIUM_DRIVER=softpipe PHONGLAB_CONTEXT=egl "$phonglab" verify --count 6 --max-side 200 --seed 5 2>/dev/null)
status=$?
echo "$out"
if ! grep -q "^GL context: softpipe" <<<"$out"; then
    echo "skipped: GALLIUM_DRIVER=softpipe did not give a softpipe context"
    exit 77
fi
grep -q "the match at the conformant level" <<<"$out" || { echo "FAIL: softpipe not held to the conformant level"; exit 1; }
exit $status
