#!/usr/bin/env bash
# phonglab bench --quick as a user runs it: its tables and CSVs land under --out with their names,
# each with its header, and what it printed names them. Not a timing test: no figure is checked.
#   bench_files_test.sh PHONGLAB
set -uo pipefail
phonglab=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if ! "$phonglab" bench --quick --out "$out/results" >"$out/stdout" 2>"$out/stderr"; then
  if grep -q "no headless context\|cannot create a headless" "$out/stderr"; then
    echo "skipped: no GL context here"; exit 77
  fi
  echo "FAIL: bench --quick exited $?"; cat "$out/stderr"; exit 1
fi
status=0
expect() {  # FILE FIRST-LINE-PREFIX
  local file=$out/results/$1
  if [ ! -s "$file" ]; then echo "FAIL: no $1"; status=1; return; fi
  if ! head -1 "$file" | grep -q "^$2"; then echo "FAIL: $1 begins: $(head -1 "$file")"; status=1; return; fi
  grep -q "$1" "$out/stdout" || { echo "FAIL: the output does not name $1"; status=1; return; }
  echo "ok: $1"
}
expect bench.csv "size,model,rate,n,auto"
expect samples.csv "size,rate,n,auto,samples"
expect bench.txt "GPU frames: "
[ "$(ls "$out/results" | grep -cv '\.png$')" -eq 3 ] || { echo "FAIL: other files: $(ls "$out/results")"; status=1; }
exit $status
