#!/usr/bin/env bash
# End-to-end test of the viewer: the real phonglab binary in a private Xvfb, driven with xdotool the
# way the lab's student would (two lights, one recoloured, both dragged, normals shown raw then fixed),
# checked through its console lines, the scene file it saves and its screenshots. Then, in
# viewer_e2e_student.sh, what a student sees: the light's marker following the mouse from three
# cameras, the help leaving the scene's colours alone, the selected marker standing out, and the
# console line of every key on the sphere.
# usage: viewer_e2e.sh PHONGLAB_BINARY    (exit 77 = skipped: Xvfb, xdotool or python3 missing)
set -euo pipefail

phonglab=$(realpath "$1")
here=$(dirname "$(realpath "$0")")
pixels="$here/png_pixels.py"
# Under the asan preset: the system libraries' own leaks are theirs; phonglab's are still reported.
# (The preset sets the same suppressions; a run by hand gets them here.)
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/../../sanitizers/lsan-system.supp}"
source "$here/../../xvfb_session.sh"
require_tools Xvfb xdotool python3
start_session

# Two lights at known places, so that every angle a drag gives can be computed by hand.
cat > scene.json <<'EOF'
{
  "lights": [
    {"ambient": [0.1, 0.1, 0.0], "diffuse": [0.8, 0.8, 0.0], "specular": [1, 1, 1],
     "orbit": {"radius": 10, "theta_deg": 90, "phi_deg": 0}},
    {"ambient": [0.0, 0.0, 0.1], "diffuse": [0.2, 0.4, 0.9], "specular": [1, 1, 1],
     "orbit": {"radius": 10, "theta_deg": 30, "phi_deg": 20}}
  ]
}
EOF

# 1. Without a display the viewer renders headlessly and says how to get the window.
env -u DISPLAY -u WAYLAND_DISPLAY "$phonglab" --scene scene.json > headless.txt 2>&1 || fail "headless fallback exited $?"
grep -q "^no display .*rendered the scene to phonglab.png; run phonglab on a desktop (or under xvfb-run)" headless.txt ||
    fail "headless fallback said: $(cat headless.txt)"
# ... and says nothing that reads as a failure (GLFW 3.4 would try Wayland, whose library writes an
# "error:" line where no compositor runs).
! grep -qi "error" headless.txt || fail "the headless fallback's good run printed an error: $(cat headless.txt)"
[ -s phonglab.png ] || fail "headless fallback wrote no phonglab.png"
# ... and the image looks like the window: opaque everywhere, on the scene's black background
# (render's output keeps alpha as coverage: there the background pixels have alpha 0).
stats=$(python3 "$pixels" phonglab.png 0 0 0)
[[ "$stats" == *"covered=640000 "* ]] || fail "phonglab.png is not opaque everywhere: $stats"
black=$(sed -n 's/.*matching=\([0-9]*\).*/\1/p' <<<"$stats")
[ "$black" -gt 200000 ] || fail "phonglab.png has $black black pixels, not the scene's background around the egg: $stats"

# A bad scene file is refused with its JSON pointer, exit status 2, before any window.
echo '{"lights": [{"diffuse": [0.5, 0.5, 1.5]}]}' > bad.json
status=0
"$phonglab" --scene bad.json > bad.txt 2>&1 || status=$?
[ "$status" = 2 ] && grep -q "/lights/0/diffuse/2" bad.txt || fail "a bad scene gave status $status: $(cat bad.txt)"

# 2. A private X server on a free display.
start_xvfb

# Under ASan the window runs check memory errors but not leaks: Mesa's DRI driver is unloaded at
# exit, so LSan cannot name (or suppress) the few bytes it leaves. The headless runs above and the
# controller's unit tests still check phonglab's own leaks.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"

# A display without OpenGL 3.3 core (Mesa told to offer 3.1): said so, exit status 1, nothing written.
status=0
MESA_GL_VERSION_OVERRIDE=3.1 timeout 30 "$phonglab" --scene scene.json > old_gl.txt 2>&1 || status=$?
[ "$status" = 1 ] && grep -q "^phonglab: the display $DISPLAY is there, but it offers no OpenGL 3.3 core (.*): the viewer needs OpenGL 3.3 core; nothing was drawn" old_gl.txt ||
    fail "GL 3.1 gave status $status: $(cat old_gl.txt)"

# A display whose X server has no GLX at all: the same rule, and it says that the GL is missing.
exec 4>display_noglx.txt
Xvfb -displayfd 4 -extension GLX -screen 0 640x480x24 -nolisten tcp >xvfb_noglx.txt 2>&1 &
noglx_pid=$!
exec 4>&-
for _ in $(seq 100); do [ -s display_noglx.txt ] && break; sleep 0.1; done
mkdir noglx
status=0
(cd noglx && DISPLAY=":$(head -1 ../display_noglx.txt)" timeout 30 "$phonglab" --scene ../scene.json > ../noglx.txt 2>&1) || status=$?
kill "$noglx_pid" 2>/dev/null || true
[ "$status" = 1 ] && grep -q "is there, but it has no OpenGL (GLX: GLX extension not found): the viewer needs OpenGL 3.3 core" noglx.txt ||
    fail "a display without GLX gave status $status: $(cat noglx.txt)"
[ -z "$(ls noglx)" ] || fail "a display without GLX wrote files: $(ls noglx)"

# Starts the viewer on scene file $1 with a fresh console.txt (the last session's is kept as $2.txt).
start_viewer() {
    [ -s console.txt ] && mv console.txt "${2:-previous}.txt"
    "$phonglab" --scene "$1" > console.txt 2> stderr.txt &
    app_pid=$!
    window=$(timeout 30 xdotool search --sync --onlyvisible --pid "$app_pid" --name '^phonglab' | head -1) ||
        fail "no viewer window appeared"
    xdotool windowfocus --sync "$window"
    sleep 0.5
    seen=0 shots=0
}
quit_viewer() {  # Esc: the viewer must quit with status 0
    xdotool key Escape
    for _ in $(seq 100); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$app_pid" 2>/dev/null && fail "Esc did not quit the viewer"
    local status=0
    wait "$app_pid" || status=$?
    app_pid=""
    [ "$status" = 0 ] || fail "the viewer exited with status $status"
}
start_viewer scene.json
# Waits for the next console line (20 s at most) and leaves it in $line.
next_line() {
    local deadline=$((SECONDS + 20))
    while [ "$(wc -l < console.txt)" -le "$seen" ]; do
        kill -0 "$app_pid" 2>/dev/null || fail "the viewer exited early"
        [ "$SECONDS" -lt "$deadline" ] || fail "no console line after: ${line:-the start}"
        sleep 0.05
    done
    seen=$((seen + 1))
    line=$(sed -n "${seen}p" console.txt)
}
expect() {  # the next console line must be exactly $1
    next_line
    [ "$line" = "$1" ] || fail "expected the line '$1', got '$line'"
}
press() {  # presses each key in turn (the caller expects its lines)
    local key
    for key in "$@"; do xdotool key "$key"; sleep 0.1; done
}
shoot() {  # P, then copies the screenshot to $1.png (the first of a session is followed by a note)
    press p
    next_line
    while [[ "$line" =~ ^light\ [0-9]+\ moving:\  ]]; do next_line; done  # a drag's live lines before it
    [[ "$line" =~ ^saved\ screenshot\ (phonglab-[0-9]{8}-[0-9]{6}-[0-9]{2}\.png)$ ]] || fail "P printed '$line'"
    cp "${BASH_REMATCH[1]}" "$1.png"
    shots=$((shots + 1))
    [ "$shots" -gt 1 ] || expect "(screenshots are opaque, as the window shows them; phonglab compare reads coverage from alpha, so compare images from phonglab render)"
}
dragged_light() {  # past the live lines, the next must say where light $1 went; leaves theta and phi
    next_line
    while [[ "$line" =~ ^light\ $1\ moving:\ theta\ -?[0-9.]+\ phi\ -?[0-9.]+$ ]]; do next_line; done
    [[ "$line" =~ ^light\ $1\ at\ theta\ (-?[0-9.]+)\ phi\ (-?[0-9.]+)$ ]] || fail "the drag printed '$line'"
    theta=${BASH_REMATCH[1]} phi=${BASH_REMATCH[2]}
}
drag() {  # drags with button $1 from ($2, $3) by ($4, $5) pixels in five steps
    xdotool mousemove --window "$window" "$2" "$3"
    sleep 0.2
    xdotool mousedown "$1"
    local i
    for i in 1 2 3 4 5; do
        xdotool mousemove --window "$window" $(($2 + $4 * i / 5)) $(($3 + $5 * i / 5))
        sleep 0.05
    done
    xdotool mouseup "$1"
}
selected() {  # Tab's four lines: the light selected, where it is, its colours, its a, b, c and radius
    expect "selected light $1"
    next_line
    [[ "$line" =~ ^light\ $1\ at\ theta\ -?[0-9.]+\ phi\ -?[0-9.]+\ radius\ [0-9.]+$ ]] || fail "Tab printed '$line'"
    next_line
    [[ "$line" =~ ^light\ $1\ \ ambient\  ]] || fail "Tab printed '$line'"
    next_line
    [[ "$line" == "light $1  constant (a) "*"  linear (b) "* ]] || fail "Tab printed '$line'"
}
differ() {  # phonglab compare exits 1 when two renders differ
    local status=0
    "$phonglab" compare "$1.png" "$2.png" > "compare-$1-$2.txt" || status=$?
    [ "$status" = 1 ] ||
        fail "$1.png and $2.png should differ (compare exited $status): $(cat "compare-$1-$2.txt")"
}
same() {
    "$phonglab" compare "$1.png" "$2.png" > "compare-$1-$2.txt" ||
        fail "$1.png and $2.png should match: $(cat "compare-$1-$2.txt")"
}
figure() {  # one figure of png_pixels.py, e.g. figure start mean_g (matching: pixels in the normal-line colour)
    python3 "$pixels" "$1.png" 51 255 102 | sed -n "s/.*$2=\([0-9.x]*\).*/\1/p"
}
less_than() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a < b) }'; }

expect "phonglab viewer: H shows the keys, Esc or Q quits"
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.R]"
shoot start

# 3. Recolour light 0 from the keyboard: diffuse G from 0.8 down to 0.5.
press c c c c
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.G]"
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [ambient.B]"
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [diffuse.R]"
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.80 0.00  specular 1.00 1.00 1.00  [diffuse.G]"
press Down minus Down
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.70 0.00  specular 1.00 1.00 1.00  [diffuse.G]"
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.60 0.00  specular 1.00 1.00 1.00  [diffuse.G]"
expect "light 0  ambient 0.10 0.10 0.00  diffuse 0.80 0.50 0.00  specular 1.00 1.00 1.00  [diffuse.G]"
shoot recoloured
differ start recoloured
less_than "$(figure recoloured mean_g)" "$(figure start mean_g)" ||
    fail "less green light, yet the mean green did not drop: $(figure start mean_g) -> $(figure recoloured mean_g)"

# 4. Move both lights with the left button (800 px wide: 0.45° a pixel, turned about the camera's
# axes); the console's θ and φ are what the saved scene holds (checked in 7).
drag 1 400 400 80 40
dragged_light 0
light0_theta=$theta light0_phi=$phi
shoot light0_moved
differ recoloured light0_moved
press Tab
selected 1
drag 1 300 500 -60 -20
dragged_light 1
shoot light1_moved
differ light0_moved light1_moved

# 5. Normals: shown (more pixels in the normal-line colour), raw (lab 4.5), fixed again (lab 5.0).
press n
expect "normals: shown"
shoot normals_fixed
normal_pixels_before=$(figure light1_moved matching)
normal_pixels_after=$(figure normals_fixed matching)
[ "$normal_pixels_after" -gt $((normal_pixels_before + 1000)) ] ||
    fail "N showed no normal lines: $normal_pixels_before -> $normal_pixels_after pixels of (51, 255, 102)"
press f
expect "normals: raw"
shoot normals_raw
differ normals_fixed normals_raw
press f
expect "normals: fixed"
shoot normals_fixed_again
same normals_fixed normals_fixed_again

# 6. Resizing: the frame follows the framebuffer and pix2angle the width (400 px: 0.9° per pixel);
# a 1×1 window draws too. A window this narrow has no room for the panel: it is all scene.
xdotool windowsize "$window" 400 300
sleep 0.5
shoot small
[ "$(figure small size)" = 400x300 ] || fail "after resizing to 400x300 the screenshot is $(figure small size)"
drag 1 200 150 10 0
dragged_light 1
light1_theta=$theta light1_phi=$phi
xdotool windowsize "$window" 1 1
sleep 0.5
shoot tiny
[ "$(figure tiny size)" = 1x1 ] || fail "after resizing to 1x1 the screenshot is $(figure tiny size)"
xdotool windowsize "$window" 1160 800  # the scene's 800 and the panel's strip again
sleep 0.5

# 7. Save the scene and read it back: beside the --scene file, which the viewer did not write and
# leaves as it was; the saved file holds the file's keys and what changed, not every default.
cp scene.json scene-as-written.json
press s
expect "saved scene scene-2.json (scene.json was not written by this viewer, so it is left as it was)"
cmp -s scene.json scene-as-written.json || fail "S changed the student's scene.json"
grep -q '"material"' scene-2.json && fail "the saved scene holds defaults nobody changed: $(cat scene-2.json)"
python3 - scene-2.json "$light0_theta" "$light0_phi" "$light1_theta" "$light1_phi" <<'EOF' ||
import json, sys
scene = json.load(open(sys.argv[1]))
lights = scene["lights"]
printed = [float(v) for v in sys.argv[2:6]]
def near(a, b): return abs(a - b) <= 0.05  # the console prints one decimal
assert lights[0]["diffuse"] == [0.8, 0.5, 0.0], lights[0]["diffuse"]
assert near(lights[0]["orbit"]["theta_deg"], printed[0]) and near(lights[0]["orbit"]["phi_deg"], printed[1]), lights[0]["orbit"]
assert near(lights[1]["orbit"]["theta_deg"], printed[2]) and near(lights[1]["orbit"]["phi_deg"], printed[3]), lights[1]["orbit"]
assert lights[1]["diffuse"] == [0.2, 0.4, 0.9], lights[1]["diffuse"]
assert scene["overlays"]["normals"] is True and scene.get("object", {}).get("normals", "fixed") == "fixed"
EOF
    fail "the saved scene is not what the viewer showed: $(cat scene-2.json)"
press s
expect "saved scene scene-2.json (scene.json was not written by this viewer, so it is left as it was)"

# 8. Esc quits with status 0.
quit_viewer

source "$here/viewer_e2e_student.sh"
source "$here/viewer_e2e_drag.sh"
source "$here/viewer_e2e_inspect.sh"
source "$here/viewer_e2e_panel.sh"

passed=1
echo "viewer end to end: all checks passed"
