# Sourced by viewer_e2e.sh (its helpers and X server): the viewer as a student sees it.
# 9. The selected light's marker follows the mouse, from the front, from above the pole and upside down.
# 10. The help leaves every pixel of the scene that its letters do not cover exactly as it was.
# 11. The selected marker stands out by a ring, and a light with a black diffuse colour still has a visible marker.
# 12. On the sphere every key's console line says what happened; scrolling sideways and at the limit.
# 13. A multisamples the window: only the outline changes; Shift+A goes back; a count the window's GL
#     does not offer is refused before the window opens.

magenta="255 0 255" # light 0's diffuse (1, 0, 1): no lit pixel of the egg is exactly this colour
marker_at() {       # the magenta marker's centroid in $1.png: "x y"
    python3 "$pixels" "$1.png" $magenta | sed -n 's/.*cx=\([-0-9.]*\) cy=\([-0-9.]*\).*/\1 \2/p'
}
lights_for_views='"lights": [
    {"ambient": [0, 0, 0], "diffuse": [1, 0, 1], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 60, "phi_deg": LIGHT_PHI}},
    {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 150, "phi_deg": -20}}]'
view_scene() { # view_scene NAME EYE UP LIGHT_PHI: a scene file NAME.json
    echo "{\"camera\": {\"eye\": $2, \"up\": $3}, ${lights_for_views/LIGHT_PHI/$4}}" > "$1.json"
}
view_scene front "[0, 0, 20]" "[0, 1, 0]" 20
view_scene above_pole "[0, 20, 0]" "[0, 0, -1]" 50
view_scene upside_down "[0, 0, 20]" "[0, -1, 0]" 20

echo "marker displacement (window pixels, y down) for 40 px drags, 800x800:"
for view in front above_pole upside_down; do
    start_viewer "$view.json" "console-before-$view"
    expect "phonglab viewer: H shows the keys, Esc or Q quits"
    next_line
    shoot "$view-0"
    before=$(marker_at "$view-0")
    [ "${before%% *}" != "-1.00" ] || fail "$view: no magenta marker on screen"
    step=0
    for direction in "right 40 0" "left -40 0" "up 0 -40" "down 0 40"; do
        set -- $direction
        step=$((step + 1))
        drag 1 400 700 "$2" "$3"
        dragged_light 0
        shoot "$view-$step"
        after=$(marker_at "$view-$step")
        read -r dx dy < <(awk -v a="$before" -v b="$after" 'BEGIN { split(a, p, " "); split(b, q, " "); printf "%+.1f %+.1f\n", q[1] - p[1], q[2] - p[2] }')
        echo "  $view: drag $1 ($2, $3) -> marker ($dx, $dy); light 0 at theta $theta phi $phi"
        # The marker moves the mouse's way, by more than it moves across.
        awk -v dx="$dx" -v dy="$dy" -v mx="$2" -v my="$3" 'BEGIN {
            along = (mx != 0) ? dx * (mx > 0 ? 1 : -1) : dy * (my > 0 ? 1 : -1)
            across = (mx != 0) ? dy : dx
            exit !(along > 10 && along > (across < 0 ? -across : across)) }' ||
            fail "$view: a drag $1 moved the marker by ($dx, $dy)"
        before=$after
    done
    quit_viewer
done

# 10-12 in one session: two lights of one colour, left and right, and a third, black one at the top.
cat > select.json <<'EOF'
{
  "lights": [
    {"ambient": [0, 0, 0], "diffuse": [0.2, 0.6, 1.0], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 30, "phi_deg": 20}},
    {"ambient": [0, 0, 0], "diffuse": [0.2, 0.6, 1.0], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 150, "phi_deg": 20}},
    {"ambient": [0, 0, 0], "diffuse": [0, 0, 0], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 90, "phi_deg": 40}}
  ]
}
EOF
start_viewer select.json console-before-select
expect "phonglab viewer: H shows the keys, Esc or Q quits"
expect "light 0  ambient 0.00 0.00 0.00  diffuse 0.20 0.60 1.00  specular 1.00 1.00 1.00  [ambient.R]"

# 10. Help off and on: what changed must be letters (white) or their outline (black).
shoot help_off
press h
expect "help: shown"
shoot help_on
press h
expect "help: hidden"
python3 "$here/overlay_check.py" help_off.png help_on.png > overlay.txt ||
    fail "the help changed pixels other than its letters: $(cat overlay.txt)"
echo "help on against help off: $(cat overlay.txt)"
python3 "$here/overlay_check.py" help_off.png help_on.png --dim > overlay_dimmed.txt &&
    fail "the overlay check passed an image dimmed under a box: $(cat overlay_dimmed.txt)"

# 11. The selected marker has a ring around it (its colour halfway to white) and is otherwise drawn
#     as the other, which has the same colour: the same wire sphere, not a thickened blob.
marker_pixels() { # pixels of the two blue markers' colour in the right and left halves of $1.png
    echo "$(python3 "$pixels" "$1.png" 51 153 255 400 0 800 800 | sed -n 's/.*matching=\([0-9]*\).*/\1/p')" \
        "$(python3 "$pixels" "$1.png" 51 153 255 0 0 400 800 | sed -n 's/.*matching=\([0-9]*\).*/\1/p')"
}
ring_pixels() { # pixels of the ring's colour (0.6, 0.8, 1.0) in the right and left halves of $1.png
    echo "$(python3 "$pixels" "$1.png" 153 204 255 400 0 800 800 | sed -n 's/.*matching=\([0-9]*\).*/\1/p')" \
        "$(python3 "$pixels" "$1.png" 153 204 255 0 0 400 800 | sed -n 's/.*matching=\([0-9]*\).*/\1/p')"
}
stands_out() { # $1 $2: the selected and the other marker's pixels, $3 $4: their ring pixels
    echo "the selected marker: $1 pixels and a ring of $3; the other: $2 pixels, ring $4"
    [ "$3" -gt 60 ] && [ "$4" -lt 10 ] || fail "the selected marker has no ring: $3 ring pixels against $4"
    [ "$2" -gt 20 ] && [ "$1" -le $((2 * $2)) ] && [ "$2" -le $((2 * $1)) ] ||
        fail "the selected marker is not drawn as the other: $1 pixels against $2"
}
read -r right left < <(marker_pixels help_off) # light 0 (θ 30°) is on the right
read -r ring_right ring_left < <(ring_pixels help_off)
stands_out "$right" "$left" "$ring_right" "$ring_left"
press Tab
selected 1
shoot light1_selected
read -r right left < <(marker_pixels light1_selected)
read -r ring_right ring_left < <(ring_pixels light1_selected)
stands_out "$left" "$right" "$ring_left" "$ring_right"
# The black light's marker (top middle, above the egg) is outlined in white on the black background.
white_top() { python3 "$pixels" "$1.png" 255 255 255 300 0 500 200 | sed -n 's/.*matching=\([0-9]*\).*/\1/p'; }
press l
expect "markers: hidden"
shoot markers_hidden
press l
expect "markers: shown"
echo "the black light's marker: $(white_top light1_selected) white pixels with markers shown, $(white_top markers_hidden) hidden"
[ "$(white_top light1_selected)" -gt $(($(white_top markers_hidden) + 50)) ] || fail "the black light's marker cannot be seen"

# 12. The sphere: every key, and what it said.
press o
expect "object: sphere"
sphere_from=$seen
colour_line() { echo "light $1  ambient $2  diffuse 0.20 0.60 1.00  specular 1.00 1.00 1.00  [$3]"; }
press shift+Tab
selected 0
press Tab
selected 1
press c
expect "$(colour_line 1 "0.00 0.00 0.00" ambient.G)"
press shift+c
expect "$(colour_line 1 "0.00 0.00 0.00" ambient.R)"
press Up equal Down minus
expect "$(colour_line 1 "0.10 0.00 0.00" ambient.R)"
expect "$(colour_line 1 "0.20 0.00 0.00" ambient.R)"
expect "$(colour_line 1 "0.10 0.00 0.00" ambient.R)"
expect "$(colour_line 1 "0.00 0.00 0.00" ambient.R)"
press n n
expect "normals: shown"
expect "normals: hidden"
press f
expect "normals: the sphere's are exact (position / radius), nothing to fix; F changes the egg's"
press g g g
expect "shading: vertex"
expect "shading: surface"
expect "shading: fragment"
press x x
expect "object: ray-cast, no mesh"
expect "object: drawn from its mesh"
press m m
expect "model: fixed-function"
expect "model: phong"
press bracketleft bracketright
expect "tessellation: the sphere keeps its 10 slices and 10 stacks; [ and ] change the egg"
expect "tessellation: the sphere keeps its 10 slices and 10 stacks; [ and ] change the egg"
press l l
expect "markers: hidden"
expect "markers: shown"
press h
expect "help: shown"
shoot sphere_help
press h
expect "help: hidden"
press s
expect "saved scene select-2.json (select.json was not written by this viewer, so it is left as it was)"
# Sideways scrolling says nothing; the wheel does; at the far limit one line, then quiet.
xdotool click 6 click 7 click 4
expect "camera distance 18.00"
xdotool click --repeat 30 --delay 20 5
sleep 1
far_lines=$(($(wc -l < console.txt) - seen))
last_far=$(tail -1 console.txt)
[[ "$last_far" =~ ^camera\ distance\ [0-9.]+\ \(the\ limit\)$ ]] || fail "the far limit said '$last_far'"
[ "$(tail -n "$far_lines" console.txt | sort | uniq -d)" = "" ] || fail "a zoom line repeated: $(tail -n "$far_lines" console.txt)"
seen=$((seen + far_lines))
echo "30 notches out: $far_lines lines, the last '$last_far'"
press r
expect "reset: select.json as it was loaded (lights, colours, camera, object, switches); selected light 0, ambient.R"
press o
expect "object: sphere" # reset brought the egg back
press bracketleft
next_line
[[ "$line" =~ ^tessellation:\ the\ sphere ]] || fail "[ on the sphere printed '$line'"
press o bracketleft bracketright
expect "object: egg"
next_line
[[ "$line" =~ ^tessellation:\ N\ =\ ([0-9]+)$ ]] || fail "[ from auto printed '$line'"
next_line
[[ "$line" =~ ^tessellation:\ auto,\ N\ =\ [0-9]+\ at\ 800x800$ ]] || fail "] back to auto printed '$line'"
echo "the sphere session's console, from O on:"
tail -n "+$sphere_from" console.txt | sed 's/^/  /'
quit_viewer

# 13. Samples per pixel. The scene has no markers, so every edge in the image is the egg's outline;
# its N is fixed, since "auto" takes a finer mesh for more samples and that changes the inside too.
echo '{"object": {"tessellation": 64}, "overlays": {"light_markers": false}}' > plain.json
start_viewer plain.json console-before-samples
expect "phonglab viewer: H shows the keys, Esc or Q quits"
next_line
shoot samples_1
press a
next_line
[[ "$line" =~ ^samples:\ ([0-9]+)\ per\ pixel\ \(multisampled\)$ ]] || fail "A printed '$line'"
samples=${BASH_REMATCH[1]}
shoot "samples_$samples"
python3 "$here/antialias_check.py" samples_1.png "samples_$samples.png" > antialias.txt ||
    fail "$samples samples changed more than the outline, or too little of it: $(cat antialias.txt)"
echo "1 against $samples samples per pixel: $(cat antialias.txt)"
python3 "$here/antialias_check.py" samples_1.png "samples_$samples.png" --smear > antialias_smeared.txt &&
    fail "the antialiasing check passed an image changed inside the outline: $(cat antialias_smeared.txt)"
python3 "$here/antialias_check.py" samples_1.png samples_1.png > antialias_same.txt &&
    fail "the antialiasing check passed an image with no outline changed: $(cat antialias_same.txt)"
press h
expect "help: shown"
shoot samples_help
press h
expect "help: hidden"
xdotool key shift+a
expect "samples: 1 per pixel (no antialiasing)"
shoot samples_back
python3 "$pixels" samples_back.png > back.txt
python3 "$pixels" samples_1.png > first.txt
cmp -s back.txt first.txt || fail "Shift+A back to 1 sample drew another image: $(cat first.txt) / $(cat back.txt)"
press s
expect "saved scene plain-2.json (plain.json was not written by this viewer, so it is left as it was)"
python3 -c 'import json, sys; assert json.load(open(sys.argv[1])).get("samples", 1) == 1' plain-2.json ||
    fail "the saved scene has other samples than the window came back to: $(cat plain-2.json)"
quit_viewer
echo '{"samples": 3}' > three.json
status=0
timeout 30 "$phonglab" --scene three.json > three.txt 2>&1 || status=$?
[ "$status" = 2 ] && grep -q "^three.json: /samples: 3: this GL context offers 1, .* samples per pixel$" three.txt ||
    fail "a scene asking for 3 samples gave status $status: $(cat three.txt)"
echo "a scene asking for 3 samples: $(cat three.txt)"
mkdir headless_three
status=0
(cd headless_three && env -u DISPLAY -u WAYLAND_DISPLAY "$phonglab" --scene ../three.json > ../three_headless.txt 2>&1) ||
    status=$?
[ "$status" = 2 ] && grep -q "^../three.json: /samples: 3: this GL context offers" three_headless.txt &&
    [ -z "$(ls headless_three)" ] ||
    fail "without a display, a scene asking for 3 samples gave status $status and wrote '$(ls headless_three)': $(cat three_headless.txt)"
