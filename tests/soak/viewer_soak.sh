#!/usr/bin/env bash
# A long viewer session: 10 000 scripted X events (keys and mouse drags, a fixed pseudo-random mix)
# sent by xdotool to the real viewer in a private Xvfb. Checks that the viewer lives through them,
# that its memory footprint is stable (the resident size, sampled after every batch of about 100
# events: after the first 2000, its median over the second half of the session may exceed that
# over the first half by 4 MiB at most), and that every colour
# value, printed or saved, stays exactly on the 0.1 grid. Prints the figures.
# usage: viewer_soak.sh PHONGLAB_BINARY [EVENTS]   (exit 77 = skipped: Xvfb or xdotool missing)
# Under ASan (libasan linked) the footprint is the sanitizer's (its quarantine keeps freed memory):
# the session then checks memory errors only, and prints the figures without judging them.
set -euo pipefail

phonglab=$(realpath "$1")
total_events=${2:-10000}
warm_up_events=2000
allowed_growth_kb=4096 # 4 MiB over ~4000 events: a leak of 1 kB per event would pass it
here="$(dirname "$(realpath "$0")")"
source "$here/../xvfb_session.sh"
log_lines=40
require_tools Xvfb xdotool python3
sanitized=0
# (The whole of ldd's output is read before matching: `ldd | grep -q` would stop reading at the
# match, and under pipefail ldd's SIGPIPE would make a match count as none, now and then.)
[[ "$(ldd "$phonglab")" == *libasan* ]] && sanitized=1
# Mesa's DRI driver is unloaded at exit, so LeakSanitizer cannot name the bytes it leaves (as in
# viewer_e2e.sh); memory errors are still reported.
[ "$sanitized" = 1 ] && export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

start_session
echo '{}' >scene.json # the default scene: two lights

start_xvfb

# Under ASan, Mesa's GLX driver now and then leaks 112 bytes in a module it has unloaded by exit,
# where LeakSanitizer cannot name it and no suppression can match it: leak detection is off for this
# run alone (address errors and UB still abort it); the footprint check below measures growth.
ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" "$phonglab" --scene scene.json >console.txt 2>stderr.txt &
app_pid=$!
window=$(timeout 30 xdotool search --sync --onlyvisible --name '^phonglab' | head -1) || fail "no viewer window appeared"
xdotool windowfocus --sync "$window"
sleep 0.5

rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$app_pid/status"; }

# A batch of about 100 events, sent by a few xdotool calls (its key command takes all the arguments
# after it: keys are gathered until a drag). RANDOM is seeded, so every run sends the same session.
# Colour keys dominate, as in a lab session; ] is always followed by [ so that the tessellation stays
# at 64 or 128, and no key resets, saves or quits.
RANDOM=2026
events=0
keys=()
colour_keys=(Up Down equal minus)
toggles=(n f g m l h o)
send_keys() {
  [ "${#keys[@]}" -eq 0 ] || xdotool key --delay 2 "${keys[@]}"
  keys=()
}
drag() { # button 1 moves the selected light, button 3 orbits the camera; 8 moves
  local button=$1 x=$((200 + RANDOM % 400)) y=$((200 + RANDOM % 400)) i
  local dx=$((RANDOM % 121 - 60)) dy=$((RANDOM % 121 - 60)) moves=()
  for i in 1 2 3 4 5 6 7 8; do moves+=(mousemove --window "$window" $((x + dx * i / 8)) $((y + dy * i / 8))); done
  xdotool mousemove --window "$window" "$x" "$y" mousedown "$button" "${moves[@]}" mouseup "$button"
}
send_batch() {
  local n=0 r k
  while [ "$n" -lt 100 ]; do
    r=$((RANDOM % 100))
    if [ "$r" -lt 55 ]; then
      local repeats=$((1 + RANDOM % 4))
      for ((k = 0; k < repeats; k++)); do keys+=("${colour_keys[RANDOM % 4]}"); n=$((n + 1)); done
    elif [ "$r" -lt 67 ]; then
      keys+=(c); n=$((n + 1))
    elif [ "$r" -lt 72 ]; then
      keys+=(Tab); n=$((n + 1))
    elif [ "$r" -lt 80 ]; then
      keys+=("${toggles[RANDOM % 7]}"); n=$((n + 1))
    elif [ "$r" -lt 84 ]; then
      keys+=(bracketright bracketleft); n=$((n + 2))
    else
      send_keys
      drag $((RANDOM % 2 == 0 ? 1 : 3))
      n=$((n + 11)) # a move, a press, 8 moves, a release
    fi
  done
  send_keys
  events=$((events + n))
}

started=$SECONDS
samples=()
while [ "$events" -lt "$total_events" ]; do
  send_batch
  kill -0 "$app_pid" 2>/dev/null || fail "the viewer died after $events events"
  sleep 0.05
  rss=$(rss_kb)
  samples+=("$events:$rss")
done
# S goes through the same event queue after all the others: its line says they have all been handled.
xdotool key s
# The soak wrote scene.json itself, not the viewer: the scene goes beside it, to scene-2.json.
for _ in $(seq 600); do grep -q "^saved scene scene-2.json" console.txt && break; sleep 0.1; done
grep -q "^saved scene scene-2.json" console.txt || fail "S after $events events saved nothing"
final_rss=$(rss_kb)
took=$((SECONDS - started))

xdotool key Escape
for _ in $(seq 100); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
status=0
wait "$app_pid" || status=$?
app_pid=""
[ "$status" = 0 ] || fail "the viewer exited with status $status after $events events"

# Every printed colour: two decimals, the second 0 (e.g. "diffuse 0.80 0.50 0.00").
bad_lines=$(grep -E '^light [0-9]  ambient' console.txt | grep -cvE '^light [0-9]  ambient( [01]\.[0-9]0){3}  diffuse( [01]\.[0-9]0){3}  specular( [01]\.[0-9]0){3}  \[' || true)
[ "$bad_lines" = 0 ] || fail "$bad_lines colour lines off the 0.1 grid, e.g. $(grep -E '^light [0-9]  ambient' console.txt | grep -vE '( [01]\.[0-9]0){3}' | head -1)"
colour_lines=$(grep -cE '^light [0-9]  ambient' console.txt || true)
# Every saved colour: exactly the double nearest to k/10.
python3 - scene-2.json <<'EOF' || fail "the saved scene has colours off the 0.1 grid"
import json, sys
scene = json.load(open(sys.argv[1]))
off = [(i, key, v) for i, light in enumerate(scene.get("lights", [])) for key in ("ambient", "diffuse", "specular")
       for v in light.get(key, []) if v != round(v * 10) / 10 or not 0 <= v <= 1]
assert not off, off
EOF

# The footprint after the warm-up, in two halves: the median resident size of each (the size moves by
# a few MB as meshes, overlays and llvmpipe's buffers come and go; a median ignores those swings, a
# leak moves it).
rss_of() { printf '%s\n' "${samples[@]}" | awk -F: -v lo="$1" -v hi="$2" '$1 >= lo && $1 < hi { print $2 }'; }
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
middle=$(((warm_up_events + events) / 2))
early=$(rss_of "$warm_up_events" "$middle" | median)
late=$(rss_of "$middle" $((events + 1)) | median)
low=$(rss_of "$warm_up_events" $((events + 1)) | sort -n | head -1)
high=$(rss_of "$warm_up_events" $((events + 1)) | sort -n | tail -1)
echo "viewer soak: $events events in $took s, $colour_lines colour lines, all on the 0.1 grid"
echo "resident memory after the first $warm_up_events events: median $early kB up to event $middle," \
  "$late kB after it, range $low..$high kB; $final_rss kB at the end"
echo "resident kB by events: $(printf '%s\n' "${samples[@]}" | awk -F: '$1 >= next_at { printf "%s%d:%d", sep, $1, $2; sep = " "; next_at += 1000 }')"
if [ "$sanitized" = 1 ]; then
  echo "(ASan build: the footprint includes ASan's quarantine and is not judged)"
else
  growth=$((late - early))
  [ "$growth" -le "$allowed_growth_kb" ] ||
    fail "the median footprint grew by $growth kB from the first half to the second (allowed $allowed_growth_kb kB)"
fi
passed=1
