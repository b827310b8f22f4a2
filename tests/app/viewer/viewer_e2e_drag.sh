# Sourced by viewer_e2e.sh after viewer_e2e_student.sh (its helpers, its X server, marker_at).
# 14. The student's drag: light 0 of the default scene grabbed on its marker, dragged right by 100 px
#     and then up by 80 px: the marker stays under the cursor until the orbit's outline, then runs
#     along the outline, and up is always up. The console says where the light is while it moves.
# 15. A light behind the egg is still seen: its marker is drawn through the egg, dimmed.
# 16. A key the viewer does not bind says that H shows the keys.

cat > drag.json <<'EOF2'
{"lights": [
  {"ambient": [0, 0, 0], "diffuse": [1, 0, 1], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 60, "phi_deg": 20}},
  {"ambient": [0, 0, 0.1], "diffuse": [0.2, 0.4, 1.0], "specular": [1, 1, 1], "orbit": {"radius": 10, "theta_deg": 150, "phi_deg": -20}}]}
EOF2
start_viewer drag.json console-before-drag
expect "phonglab viewer: H shows the keys, Esc or Q quits"
next_line
shoot drag-0
read -r mx my < <(marker_at drag-0)
cx=$(printf '%.0f' "$mx") cy=$(printf '%.0f' "$my")
echo "the student's drag (window pixels, y down): marker at ($mx, $my), pressed there"
xdotool mousemove --window "$window" "$cx" "$cy"
sleep 0.2
xdotool mousedown 1
step=0 last_y=$my
for move in "20 0" "20 0" "20 0" "20 0" "20 0" "0 -20" "0 -20" "0 -20" "0 -20"; do
    set -- $move
    step=$((step + 1)) cx=$((cx + $1)) cy=$((cy + $2))
    xdotool mousemove --window "$window" "$cx" "$cy"
    sleep 0.2
    shoot "drag-$step"
    read -r mx my < <(marker_at "drag-$step")
    off=$(awk -v x="$mx" -v y="$my" -v cx="$cx" -v cy="$cy" 'BEGIN { printf "%.1f", sqrt((x - cx) ^ 2 + (y - cy) ^ 2) }')
    echo "  step $step: cursor ($cx, $cy) -> marker ($mx, $my), $off px from the cursor"
    # The first three steps stay well inside the orbit's outline: the marker is under the cursor.
    if [ "$step" -le 3 ]; then less_than "$off" 2 || fail "step $step: the marker is $off px from the cursor"; fi
    # Up is up: each step up raises the marker.
    if [ "$2" -lt 0 ]; then less_than "$my" "$last_y" || fail "step $step: a drag up moved the marker from y $last_y to $my"; fi
    last_y=$my
done
xdotool mouseup 1
dragged_light 0
echo "  released: light 0 at theta $theta phi $phi; the live lines: $(grep -c '^light 0 moving: ' console.txt)"
grep -q '^light 0 moving: theta ' console.txt || fail "the drag said nothing while the light moved"

# 15. Light 0 straight behind the egg: its marker's pixels, dimmed to half its colour, in the middle.
press Tab
selected 1
press Tab
selected 0
quit_viewer
sed 's/"theta_deg": 60, "phi_deg": 20/"theta_deg": -90, "phi_deg": 0/' drag.json > behind.json
start_viewer behind.json console-before-behind
expect "phonglab viewer: H shows the keys, Esc or Q quits"
next_line
shoot behind
dimmed=0
for level in 127 128; do
    n=$(python3 "$pixels" behind.png "$level" 0 "$level" 300 250 500 550 | sed -n 's/.*matching=\([0-9]*\).*/\1/p')
    dimmed=$((dimmed + n))
done
echo "a light behind the egg: $dimmed pixels of its dimmed marker over the egg"
[ "$dimmed" -gt 30 ] || fail "the marker of a light behind the egg cannot be seen ($dimmed pixels)"

# 16. An unbound key.
press j
expect "the key j does nothing here: H shows the keys"
quit_viewer
