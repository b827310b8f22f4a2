# Sourced by viewer_e2e.sh after viewer_e2e_inspect.sh (its helpers and its X server).
# 19. The panel: a strip of its own at the window's right, so that the scene's pixels are the same
#     with it shown, hidden (E: the window shrinks by the strip) and shown again, and P saves the
#     scene's part alone; a drag on a slider prints the key's line and is in the saved scene; a
#     choice made in a list prints the line of the key for it. The rows' places are the panel's
#     layout for the default scene's two lights (imgui_panel.cpp): a change there moves them.
#     Then the inspector's short lines and a held key's clamp (20).

window_shot() {  # the whole window as the X server shows it, into $1.png
    python3 "$here/window_grab.py" "$window" "$1.png" > grab.txt 2>&1 || fail "cannot read the window: $(cat grab.txt)"
}
window_width() {
    xdotool getwindowgeometry "$window" | sed -n 's/.*Geometry: \([0-9]*\)x[0-9]*/\1/p'
}
wait_width() {  # the window resized to $1 (the window system answers a moment later)
    for _ in $(seq 50); do [ "$(window_width)" = "$1" ] && return; sleep 0.1; done
    fail "the window is $(window_width) wide, not $1"
}
same_scene() {  # the top left 800×800 of $1.png and $2.png hold the same pixels
    local n
    n=$(python3 "$here/png_diff.py" "$1.png" "$2.png" 0 0 800 800 | sed -n 's/^differing=//p')
    [ "$n" = 0 ] || fail "$1.png and $2.png differ in ${n:-?} of the scene's pixels"
    echo "$1 against $2: the scene's 800x800 pixels the same"
}

cp "$here/../../../scenes/default-lab5.json" panel.json
start_viewer panel.json console-before-panel
expect "phonglab viewer: H shows the keys, Esc or Q quits"
next_line
wait_width 1160
sleep 0.3
shoot panel-scene
window_shot panel-shown
same_scene panel-shown panel-scene
python3 "$pixels" panel-shown.png 0 0 0 800 0 1160 800 > panel-strip.txt
strip_black=$(sed -n 's/.*matching=\([0-9]*\).*/\1/p' panel-strip.txt)
[ "$strip_black" -lt 200000 ] || fail "the panel's strip is the scene's black background: $(cat panel-strip.txt)"

press e
expect "panel: hidden"
wait_width 800
sleep 0.3
window_shot panel-hidden
same_scene panel-hidden panel-shown
press e
expect "panel: shown"
wait_width 1160
sleep 0.3

# The linear attenuation b of light 0, dragged from 0.05 to the slider's left end: 0.
xdotool mousemove --window "$window" 927 221
sleep 0.2
xdotool mousedown 1
for x in 900 870 840 815 805; do
    xdotool mousemove --window "$window" "$x" 221
    sleep 0.15
done
xdotool mouseup 1
next_line
b_line() { echo "light 0  constant (a) 1  linear (b) $1  quadratic (c) 0.001  radius 10.00  [attenuation.linear]"; }
while [[ "$line" == "light 0  constant (a) 1  linear (b) "* && "$line" == *"  quadratic (c) 0.001  radius 10.00  [attenuation.linear]" &&
        "$line" != "$(b_line 0)" ]]; do next_line; done
[ "$line" = "$(b_line 0)" ] || fail "the slider's drag printed '$line'"
press s
next_line
[[ "$line" =~ ^saved\ scene\ (panel-2\.json) ]] || fail "S printed '$line'"
python3 - "${BASH_REMATCH[1]}" <<'PY' || fail "the saved scene does not hold the slider's b: $(cat panel-2.json)"
import json, sys
scene = json.load(open(sys.argv[1]))
assert scene["lights"][0]["attenuation"]["linear"] == 0, scene["lights"][0]
PY

# A choice in a list: shading, from fragment to vertex, says what G says.
xdotool mousemove --window "$window" 880 462
sleep 0.2
xdotool click 1
sleep 0.5
xdotool mousemove --window "$window" 850 499
sleep 0.3
xdotool click 1
expect "shading: vertex"

# 20. With the inspector on, one Up prints at most three lines (what changed at the pixel, not the
#     breakdown); Up held into the top of the range says the clamp, once.
xdotool mousemove --window "$window" 400 420
sleep 0.3
press i
next_line
[[ "$line" =~ ^pixel\ 400,420\  ]] || fail "I printed '$line'"
while [[ ! "$line" =~ ^exact\ surface: ]]; do next_line; done
press c  # back from the panel's b to light 0's ambient R, 0.10
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.R]"
press Up
sleep 0.5
up_lines=$(( $(wc -l < console.txt) - seen ))
echo "one Up with the inspector on: $up_lines console lines"
[ "$up_lines" -ge 1 ] && [ "$up_lines" -le 3 ] || fail "one Up with the inspector on printed $up_lines lines: $(tail -n "$up_lines" console.txt)"
seen=$(wc -l < console.txt)
xdotool keydown Up
sleep 3
xdotool keyup Up
sleep 0.5
held=$(tail -n +"$((seen + 1))" console.txt)
clamps=$(grep -c "(clamped: 1.00 is the top)" <<<"$held" || true)
echo "Up held for 3 s: $(wc -l <<<"$held") lines, the clamp said $clamps times"
[ "$clamps" = 1 ] || fail "Up held into the top said the clamp $clamps times: $held"
quit_viewer
