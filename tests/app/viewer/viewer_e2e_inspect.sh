# Sourced by viewer_e2e.sh after viewer_e2e_drag.sh (its helpers and its X server).
# 17. The inspector: I over the egg prints the pixel's breakdown, whose base and contributions add up
#     to its sum and whose GPU value is the reference's (inspect_sum_check.py, shown to catch a wrong
#     sum); it follows the scene through M (fixed-function) and G (per vertex, on the surface) with
#     a line or two of what changed at the pixel, not the breakdown again; I again there turns it off
#     (no arrows), and I after that prints the new breakdown; the arrows are drawn.

check_inspection() {  # reads the next breakdown from the console into $1.txt and checks it
    : > "$1.txt"
    next_line
    [[ "$line" =~ ^pixel\ 432,378\ \(row\ 0\ at\ the\ top\) ]] || fail "I printed '$line'"
    echo "$line" >> "$1.txt"
    while [[ ! "$line" =~ ^exact\ surface: ]]; do
        next_line
        echo "$line" >> "$1.txt"
    done
    grep -q "^model: $2, shading: $3" "$1.txt" || fail "the $1 breakdown is not for $2 $3: $(sed -n 2p "$1.txt")"
    python3 "$here/inspect_sum_check.py" < "$1.txt" > "$1-check.txt" || fail "$1: $(cat "$1-check.txt")"
    echo "$1: $(cat "$1-check.txt")"
}
check_change() {  # the line or two a change prints at the pixel, into $1.txt: its colour, then the terms
    next_line
    [[ "$line" =~ ^pixel\ 432,378\ \ colour\ \( ]] || fail "a change with the inspector on printed '$line'"
    echo "$line" > "$1.txt"
    sleep 0.2  # the lines come in one write; a second one is there by now
    local after
    after=$(sed -n "$((seen + 1))p" console.txt)
    if [[ "$after" == "  "* ]]; then
        next_line
        echo "$line" >> "$1.txt"
    fi
    echo "$1: $(tr '\n' '|' < "$1.txt")"
}
inspector_off_then_on() {  # I on the inspected pixel: off, no line and no arrows; I again: on, into $1
    press i
    shoot "$1-off"
    [ "$(arrow_pixels "$1-off")" -le $(($(arrow_pixels before-inspect) + 10)) ] ||
        fail "the arrows stayed after I turned the inspector off: $(arrow_pixels "$1-off") pixels"
    press i
}
arrow_pixels() {  # pixels of the N arrow's cyan and of the R or H arrow's magenta around the point in $1.png
    echo $(($(python3 "$pixels" "$1.png" 0 255 255 232 178 632 578 | sed -n 's/.*matching=\([0-9]*\).*/\1/p') +
            $(python3 "$pixels" "$1.png" 255 64 255 232 178 632 578 | sed -n 's/.*matching=\([0-9]*\).*/\1/p')))
}

cp "$here/../../../scenes/default-lab5.json" inspect.json
start_viewer inspect.json console-before-inspect
expect "phonglab viewer: H shows the keys, Esc or Q quits"
next_line
shoot before-inspect
xdotool mousemove --window "$window" 432 378
sleep 0.3
press i
check_inspection inspect-phong "phong" "per fragment"
shoot inspected
echo "the arrows: $(arrow_pixels before-inspect) cyan or magenta pixels before I, $(arrow_pixels inspected) after"
[ "$(arrow_pixels inspected)" -gt $(($(arrow_pixels before-inspect) + 40)) ] || fail "no arrows at the inspected point"

# The check catches a wrong sum: one light's contribution changed by 0.01.
python3 - inspect-phong.txt > inspect-wrong.txt <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r"^(  adds .*= \()(-?[0-9.]+)", text, re.M)
print(text[:m.start(2)] + "%.4f" % (float(m.group(2)) + 0.01) + text[m.end(2):], end="")
PY
cmp -s inspect-phong.txt inspect-wrong.txt && fail "the wrong breakdown was not made"
python3 "$here/inspect_sum_check.py" < inspect-wrong.txt > inspect-wrong-check.txt &&
    fail "the inspect check passed a wrong sum: $(cat inspect-wrong-check.txt)"
echo "a contribution off by 0.01: $(cat inspect-wrong-check.txt)"

# It follows the scene: M and G say what they changed at the pixel, in a line or two (the next line
# is the screenshot's, or shoot fails), then I twice prints the breakdown again.
press m
expect "model: fixed-function"
check_change change-fixed
inspector_off_then_on inspect-fixed
check_inspection inspect-fixed "fixed-function" "per fragment"
press g
expect "shading: vertex"
check_change change-fixed-vertex
inspector_off_then_on inspect-fixed-vertex
check_inspection inspect-fixed-vertex "fixed-function" "per vertex"
press m
expect "model: phong"
check_change change-phong-vertex
inspector_off_then_on inspect-phong-vertex
check_inspection inspect-phong-vertex "phong" "per vertex"
press g
expect "shading: surface"
check_change change-phong-surface
inspector_off_then_on inspect-phong-surface
check_inspection inspect-phong-surface "phong" "on the surface"
grep -q "^moved onto the surface along the view ray in [0-9]* Newton steps" inspect-phong-surface.txt ||
    fail "the surface rate's breakdown does not say where the point moved: $(sed -n 4p inspect-phong-surface.txt)"
quit_viewer

# 18. The window's text is the frame's own: right after I (no redraw, the X window read as it was
#     left, window_grab.py) it shows the pixel the console just printed, as P's fresh frame does; the
#     same whether another pixel was inspected first; I twice gives back the window before them; with
#     the help on, the inspector's lines open its status (they used to be hidden by the help).
grab() {  # the window as the last frame left it, into $1.png
    sleep 0.5
    python3 "$here/window_grab.py" "$window" "$1.png" > grab.txt 2>&1 || fail "cannot read the window: $(cat grab.txt)"
}
differing() {  # pixels where $1.png and $2.png differ (in the rectangle $3 … $6 where given)
    python3 "$here/png_diff.py" "$1.png" "$2.png" "${@:3}" | sed -n 's/^differing=//p'
}
same_window() {  # $1.png and $2.png must be the same, pixel for pixel (in the rectangle $4 … $7 where given)
    local n
    n=$(differing "$1" "$2" "${@:4}")
    [ "$n" = 0 ] || fail "$3: $1.png and $2.png differ in $n pixels"
}
inspect_at() {  # I at ($1, $2): the breakdown for that pixel, up to its last line
    xdotool mousemove --window "$window" "$1" "$2"
    sleep 0.3
    press i
    next_line
    [[ "$line" =~ ^pixel\ $1,$2\ \(row\ 0\ at\ the\ top\) ]] || fail "I at $1,$2 printed '$line'"
    while [[ ! "$line" =~ ^exact\ surface: ]]; do next_line; done
}
start_viewer inspect.json console-inspect-phong-surface
expect "phonglab viewer: H shows the keys, Esc or Q quits"
next_line
grab window-before
inspect_at 318 440
grab window-b
shoot window-b-redrawn
same_window window-b window-b-redrawn "the window right after I is not the frame drawn anew" 0 0 800 800
press i
grab window-b-off
same_window window-before window-b-off "I, I did not give back the window"
inspect_at 432 378
inspect_at 318 440
grab window-a-b
same_window window-b window-a-b "I at A then at B is not the window of I at B alone"
press i h
expect "help: shown"
grab window-help
inspect_at 318 440
grab window-help-b
shoot window-help-b-redrawn
same_window window-help-b window-help-b-redrawn "with the help, the window right after I is not the frame drawn anew" \
    0 0 800 800
top=$(differing window-help window-help-b 0 0 800 24)
echo "with the help: I changed $top pixels of the status's first line"
[ "$top" -gt 100 ] || fail "with the help on, the inspector's lines are not at the top of its status ($top pixels changed there)"
quit_viewer
