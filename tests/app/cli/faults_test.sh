#!/usr/bin/env bash
# The phonglab binary under bad input and faults, run as a user runs it: each case's exit status, the
# first line of its message on stderr, and the files around it. A refused command must leave every
# file as it was: out.png is created beforehand with known bytes and must keep them, and no file may
# appear (no new output, no temporary file); each refusal with -o out.png is also tried with -o
# new.png, which must not appear.
# Usage: faults_test.sh PHONGLAB SECTION [CONTEXTS], SECTION one of bad-input, command-line,
# gl-faults, saving, no-lights, depth-ties; CONTEXTS the headless contexts the build has ("egl
# osmesa"; where empty, every section but bad-input and command-line exits 77: skipped, and
# command-line leaves out the gl backend's render).
set -uo pipefail

phonglab="$(realpath "$1")"
# An ASan build reports Mesa's own leaks at exit; the asan preset suppresses them, and so does a run by hand.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$(dirname "$(realpath "$0")")/../../sanitizers/lsan-system.supp}"
section="$2"
contexts=" ${3-egl osmesa} "
if [ "$contexts" = "  " ] && [ "$section" != bad-input ] && [ "$section" != command-line ]; then
  echo "skipped: this build has no headless context (PHONGLAB_WITH_EGL and PHONGLAB_WITH_OSMESA are OFF)"
  exit 77
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/phonglab-faults.XXXXXX")"
trap 'rm -rf "$work"' EXIT
failures=0
cases=0
printf 'known bytes, not a PNG' >"$work/known"

fail() {
  echo "FAILED: $case_name: $*"
  failures=$((failures + 1))
}

# A fresh directory for the case, made the current one, with out.png holding the known bytes.
new_case() {
  case_name="$1"
  cases=$((cases + 1))
  case_dir="$work/case-$cases"
  mkdir -p "$case_dir"
  cd "$case_dir" || exit 1
  cp "$work/known" out.png
}

# Every file under the case directory with its checksum: what a refused command must not change.
snapshot() { (cd "$case_dir" && find . -mindepth 1 | LC_ALL=C sort | while read -r f; do
  if [ -f "$f" ]; then echo "$f $(md5sum <"$f")"; else echo "$f/"; fi
done); }

# run STATUS COMMAND...: runs it in the case directory; sets status, out, err.
run() {
  "$@" >"$work/stdout" 2>"$work/stderr"
  status=$?
  out="$(cat "$work/stdout")"
  err="$(cat "$work/stderr")"
}

# refused STATUS "FIRST LINE OF STDERR" COMMAND...: the command fails with STATUS, says so, and
# changes no file. A command writing -o out.png is tried again with -o new.png.
refused() {
  local want_status="$1" want_line="$2"
  shift 2
  local before
  before="$(snapshot)"
  run "$@"
  [ "$status" -eq "$want_status" ] || fail "exit status $status, want $want_status; stderr: $err"
  # Mesa's own warnings ("libEGL warning: ...") may come before phonglab's message.
  local first
  first="$(grep -v '^libEGL warning: ' <<<"$err" | head -n 1)"
  if [ "${want_prefix_only:-0}" = 1 ]; then
    [ "${first#"$want_line"}" != "$first" ] || fail "stderr's first line is '$first', want it to start with '$want_line'"
  else
    [ "$first" = "$want_line" ] || fail "stderr's first line is '$first', want '$want_line'"
  fi
  case "$err" in *Sanitizer* | *"runtime error"*) fail "a sanitizer report: $err" ;; esac
  case "$out" in *rendered*) fail "stdout says it rendered: $out" ;; esac
  [ "$(snapshot)" = "$before" ] || fail "files changed: before
$before
after
$(snapshot)"
  cmp -s out.png "$work/known" || fail "out.png lost its bytes"

  local args=() has_out=0
  for a in "$@"; do
    if [ "$a" = out.png ]; then args+=(new.png) has_out=1; else args+=("$a"); fi
  done
  if [ "$has_out" -eq 1 ]; then
    run "${args[@]}"
    [ "$status" -eq "$want_status" ] || fail "with -o new.png: exit status $status, want $want_status"
    [ ! -e new.png ] || fail "with -o new.png: new.png appeared"
    [ "$(snapshot)" = "$before" ] || fail "with -o new.png: files changed"
  fi
}

# help_shows COMMAND OPTION DEFAULT: the last --help output ($out) lists OPTION on a line of its own
# that shows DEFAULT as its default. The layout around it is CLI11's: 2.1 writes "=DEFAULT" after the
# option's type, 2.4 "[DEFAULT]"; either is taken, any other value is not.
help_shows() {
  local line
  line="$(grep -E -- "^ +(-[a-zA-Z],)?$2( |$)" <<<"$out" | head -n 1)"
  [ -n "$line" ] || { fail "$1 --help lists no $2: $out"; return; }
  case "$line" in
    *"=$3"* | *"[$3]"*) ;;
    *) fail "$1 --help: the line of $2 does not show its default '$3': $line" ;;
  esac
}

# egl_says LINE...: each line is one of the last refusal's stderr (which platform failed, and why).
egl_says() {
  local line
  for line in "$@"; do grep -qxF -- "$line" <<<"$err" || fail "stderr lacks the line '$line': $err"; done
}

# bad_scene NAME JSON "MESSAGE": render refuses the scene file with exit status 2 and the message.
bad_scene() {
  new_case "$1"
  printf '%s' "$2" >scene.json
  refused 2 "$3" "$phonglab" render --scene scene.json -o out.png
}

# bad_scene_for_exact NAME JSON "MESSAGE": the same for render --backend exact.
bad_scene_for_exact() {
  new_case "$1"
  printf '%s' "$2" >scene.json
  refused 2 "$3" "$phonglab" render --backend exact --size 8x8 --scene scene.json -o out.png
}

# bad_syntax NAME JSON "PREFIX": as bad_scene, for JSON that does not parse: the message starts with
# PREFIX (the file, the line and the column); the JSON parser's reason after it is its own wording.
bad_syntax() {
  want_prefix_only=1
  bad_scene "$@"
  want_prefix_only=0
}

bad_input() {
  bad_syntax "syntax error" '{"camera": {"eye": [0, 0, 10]' "scene.json: syntax error at line 1, column 30: "
  bad_syntax "syntax error on a later line" $'{\n  "object": {"shape": "egg",}\n}' \
    "scene.json: syntax error at line 2, column 29: "
  bad_syntax "NaN is not JSON" '{"material": {"shininess": NaN}}' "scene.json: syntax error at line 1, column 28: "
  bad_scene "wrong type: a string for a number" '{"material": {"shininess": "20"}}' \
    'scene.json: /material/shininess: "20" is not a number'
  bad_scene "wrong type: two numbers for a point" '{"camera": {"eye": [0, 0]}}' \
    'scene.json: /camera/eye: [0,0] is not an array of 3 numbers'
  bad_scene "wrong type: a number for a boolean" '{"overlays": {"normals": 1}}' \
    'scene.json: /overlays/normals: 1 is not a boolean'
  bad_scene "unknown key" '{"lights": [{}, {"colour": [1, 0, 0]}]}' \
    'scene.json: /lights/1/colour: unknown key (allowed: ambient, diffuse, specular, orbit, attenuation)'
  bad_scene "misspelt key" '{"object": {"tesselation": 64}}' \
    'scene.json: /object/tesselation: unknown key (allowed: shape, tessellation, normals, radius, slices, stacks)'
  bad_scene "an escape sequence in a key stays out of the terminal" '{"\u001b[2J": 1}' \
    'scene.json: /\u001b[2J: unknown key (allowed: camera, background, object, material, lighting, lights, overlays, samples)'
  bad_scene "1e999" '{"lights": [{}, {"orbit": {"radius": 1e999}}]}' \
    'scene.json: /lights/1/orbit/radius: 1e999 is not a finite number'
  bad_scene "-1e999" '{"background": [0, -1e999, 0]}' \
    'scene.json: /background/1: -1e999 is not a finite number'
  bad_scene "colour above 1" '{"lights": [{}, {"diffuse": [0, 1, 1.5]}]}' \
    'scene.json: /lights/1/diffuse/2: 1.5 is outside [0, 1]'
  bad_scene "colour below 0" '{"background": [-0.1, 0, 0]}' \
    'scene.json: /background/0: -0.1 is outside [0, 1]'
  bad_scene "shininess below 0" '{"material": {"shininess": -1}}' \
    'scene.json: /material/shininess: -1 is outside [0, 10000]'
  bad_scene "shininess above 10000" '{"material": {"shininess": 10000.5}}' \
    'scene.json: /material/shininess: 10000.5 is outside [0, 10000]'
  bad_scene "shininess above GL's 128, fixed-function" \
    '{"material": {"shininess": 128.5}, "lighting": {"model": "fixed-function"}}' \
    "scene.json: /material/shininess: 128.5 is outside [0, 128] (GL's limit, and the lighting model is fixed-function)"
  bad_scene "zero attenuation" '{"lights": [{"attenuation": {"constant": 0, "linear": 0, "quadratic": 0}}]}' \
    'scene.json: /lights/0/attenuation: constant, linear and quadratic are all 0: the light would be infinitely bright'
  bad_scene "negative attenuation" '{"lights": [{}, {"attenuation": {"linear": -0.5}}]}' \
    'scene.json: /lights/1/attenuation/linear: -0.5 is negative'
  bad_scene "degenerate camera: the eye on the target" '{"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}}' \
    'scene.json: /camera/eye: the eye is on the target'
  bad_scene "degenerate camera: up along the view" '{"camera": {"up": [0, 0, -2]}}' \
    'scene.json: /camera/up: up is parallel to the view direction'
  bad_scene "degenerate camera: near 0" '{"camera": {"near": 0}}' 'scene.json: /camera/near: 0 is not > 0'
  bad_scene "degenerate camera: fovy 180" '{"camera": {"fovy_deg": 180}}' \
    'scene.json: /camera/fovy_deg: 180 is outside (0, 180)'
  bad_scene "9 lights" '{"lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]}' 'scene.json: /lights: 9 lights, at most 8'
  local cap="(the memory cap: the mesh is about 200 MB at 2048)"
  bad_scene "tessellation 0" '{"object": {"tessellation": 0}}' \
    "scene.json: /object/tessellation: 0 is outside [2, 2048] $cap"
  bad_scene "tessellation 1" '{"object": {"tessellation": 1}}' \
    "scene.json: /object/tessellation: 1 is outside [2, 2048] $cap"
  bad_scene "tessellation 100000" '{"object": {"tessellation": 100000}}' \
    "scene.json: /object/tessellation: 100000 is outside [2, 2048] $cap"

  new_case "a huge file"
  { head -c 1048576 /dev/zero | tr '\0' ' '; echo '{}'; } >scene.json
  refused 2 "scene.json: larger than 1048576 bytes, too large for a scene file" \
    "$phonglab" render --scene scene.json -o out.png
  new_case "a directory instead of a scene file"
  mkdir adir
  refused 2 "adir: is a directory, not a scene file" "$phonglab" render --scene adir -o out.png
  new_case "a missing scene file"
  refused 2 "missing.json: cannot open: No such file or directory" \
    "$phonglab" render --scene missing.json -o out.png
  new_case "the viewer: a missing scene file"
  refused 2 "--scene: File does not exist: missing.json" env -u DISPLAY "$phonglab" --scene missing.json
  new_case "the viewer: a directory instead of a scene file"
  mkdir adir
  refused 2 "--scene: File is actually a directory: adir" env -u DISPLAY "$phonglab" --scene adir
  new_case "the viewer: a bad scene"
  printf '%s' '{"lights": [{}, {"diffuse": [0, 1, 1.5]}]}' >scene.json
  refused 2 "scene.json: /lights/1/diffuse/2: 1.5 is outside [0, 1]" env -u DISPLAY "$phonglab" --scene scene.json

  new_case "a size of 0"
  refused 2 "phonglab render: --size 0x10: expected WxH, each in [1, 16384]" \
    "$phonglab" render --size 0x10 -o out.png
  new_case "a size beyond 16384, the context's limit"
  refused 2 "phonglab render: --size 16385x16: expected WxH, each in [1, 16384]" \
    "$phonglab" render --size 16385x16 -o out.png
  new_case "a size that is not WxH"
  refused 2 "phonglab render: --size 10: expected WxH, each in [1, 16384]" "$phonglab" render --size 10 -o out.png
  new_case "an unknown backend"
  refused 2 "--backend: vulkan not in {gl,reference,exact,ray-cast}" "$phonglab" render --backend vulkan -o out.png
  new_case "the ray-cast at more than one sample per pixel"
  refused 2 "phonglab render: --samples 4: the ray-cast shades one ray per pixel; 1 sample only (the gl backend multisamples the mesh)" \
    "$phonglab" render --backend ray-cast --samples 4 --size 8x8 -o out.png
  new_case "the ray-cast with the eye beyond float's reach"
  printf '{"camera": {"eye": [0, 0, 200000], "near": 199990, "far": 200010}}' >scene.json
  refused 2 "phonglab render: scene.json: /camera/eye: 200000 from the object: the ray-cast keeps its error target in float only to 1e5 (docs/accuracy.md); the gl backend draws the mesh" \
    "$phonglab" render --backend ray-cast --scene scene.json --size 8x8 -o out.png
  new_case "the exact backend: rays per pixel that are no square"
  refused 2 "phonglab render: --samples 3: the exact backend takes a square number of rays per pixel: 1, 4, 9, 16, ... 256 (k x k, k = 1 ... 16)" \
    "$phonglab" render --backend exact --samples 3 --size 8x8 -o out.png
  bad_scene_for_exact "the exact backend: a scene's samples that are no square" '{"samples": 8}' \
    "phonglab render: scene.json: /samples: 8: the exact backend takes a square number of rays per pixel: 1, 4, 9, 16, ... 256 (k x k, k = 1 ... 16)"
  new_case "the reference at a count it has no sample positions for: --samples 2"
  refused 2 "phonglab render: --samples 2: the reference has sample positions for 1, 4 samples per pixel" \
    "$phonglab" render --backend reference --samples 2 --size 16x16 -o out.png
  new_case "the reference at a count it has no sample positions for: the scene's /samples 16"
  printf '{"samples": 16}' >scene.json
  refused 2 "phonglab render: scene.json: /samples: 16: the reference has sample positions for 1, 4 samples per pixel" \
    "$phonglab" render --backend reference --scene scene.json --size 16x16 -o out.png
  new_case "compare: a missing image"
  refused 2 "phonglab compare: missing.png: cannot read as PNG: can't fopen" \
    "$phonglab" compare missing.png missing.png
}

# The command line explains itself: options out of place say where they belong (exit 2, nothing
# rendered), --help shows the defaults, render's default name carries the backend, and `scene`
# prints a file's scene with every default filled in.
command_line() {
  new_case "misplaced: the viewer's --scene before render"
  printf '%s' '{"material": {"shininess": 42}}' >scene.json
  refused 2 'phonglab: --scene before `render` is the viewer'"'"'s; put it after `render`' \
    "$phonglab" --scene scene.json render --size 32x32 -o out.png
  new_case "misplaced: the viewer's --scene before compare, which has none"
  printf '%s' '{}' >scene.json
  refused 2 'phonglab: --scene before `compare` is the viewer'"'"'s, and `compare` has no --scene' \
    "$phonglab" --scene scene.json compare out.png out.png
  new_case "misplaced: render's --size before render"
  refused 2 'phonglab: --size before `render` is `render`'"'"'s; put it after `render`' \
    "$phonglab" --size 32x32 render -o out.png
  new_case "misplaced: render's --backend on the viewer"
  refused 2 'phonglab: --backend is not the viewer'"'"'s; it is `render`'"'"'s (phonglab render --backend)' \
    env -u DISPLAY "$phonglab" --backend exact
  new_case "misplaced: compare's --heatmap on render"
  refused 2 'phonglab render: --heatmap is not `render`'"'"'s; it is `compare`'"'"'s (phonglab compare --heatmap)' \
    "$phonglab" render --size 32x32 --heatmap heat.png -o out.png
  new_case "misplaced: bench's --quick on render, as --quick=1"
  refused 2 'phonglab render: --quick is not `render`'"'"'s; it is `bench`'"'"'s (phonglab bench --quick)' \
    "$phonglab" render --size 32x32 --quick=1 -o out.png
  new_case "misplaced: --scene on compare belongs to five others"
  refused 2 'phonglab compare: --scene is not `compare`'"'"'s; it is the viewer'"'"'s (phonglab --scene), `render`'"'"'s (phonglab render --scene), `bench`'"'"'s (phonglab bench --scene), `scene`'"'"'s (phonglab scene --scene) or `inspect`'"'"'s (phonglab inspect --scene)' \
    "$phonglab" compare out.png out.png --scene x.json
  new_case "misplaced: render's --context before render"
  refused 2 'phonglab: --context before `render` is `render`'"'"'s; put it after `render`' \
    "$phonglab" --context osmesa render --size 32x32 -o out.png
  new_case "misplaced: --context on compare belongs to render, bench and inspect"
  refused 2 'phonglab compare: --context is not `compare`'"'"'s; it is `render`'"'"'s (phonglab render --context), `bench`'"'"'s (phonglab bench --context) or `inspect`'"'"'s (phonglab inspect --context)' \
    "$phonglab" compare out.png out.png --context egl
  new_case "misplaced: an option no command has"
  refused 2 'phonglab render: --colour is no option of phonglab'"'"'s (phonglab render --help lists `render`'"'"'s)' \
    "$phonglab" render --colour red -o out.png
  new_case "misplaced: a stray argument after render"
  refused 2 'phonglab render: unexpected argument `out.png` (phonglab render --help)' \
    "$phonglab" render --size 32x32 out.png
  new_case "misplaced: a command misspelt"
  refused 2 'phonglab: `rendr` is not a command (the commands: render, bench, verify, compare, scene, inspect)' \
    env -u DISPLAY "$phonglab" rendr -o out.png
  new_case "scene: --default and --scene together"
  refused 2 "--scene excludes --default" "$phonglab" scene --default --scene out.png

  new_case "--help shows the defaults"
  run "$phonglab" render --help
  [ "$status" -eq 0 ] || fail "render --help: exit status $status"
  help_shows render --backend gl
  help_shows render --size 800x800
  help_shows render --output phonglab-BACKEND.png
  help_shows render --scene 'the default scene'
  help_shows render --frames 0
  help_shows render --context 'PHONGLAB_CONTEXT, else egl'
  run "$phonglab" bench --help
  help_shows bench --out bench-results
  help_shows bench --frames '15, 5 with --quick'
  help_shows bench --scene 'the default scene'
  help_shows bench --context 'PHONGLAB_CONTEXT, else egl'
  run "$phonglab" --help
  help_shows phonglab --scene 'the default scene'

  new_case "render without -o: the name carries the backend"
  rm out.png
  local backends="reference exact"
  [ "$contexts" = "  " ] || backends="gl $backends"
  for backend in $backends; do
    run "$phonglab" render --backend "$backend" --size 48x32
    [ "$status" -eq 0 ] || fail "$backend: exit status $status: $err"
    [ -s "phonglab-$backend.png" ] || fail "$backend: no phonglab-$backend.png: $(ls -A)"
    grep -q "^rendered the default scene with the $backend backend at 48x32 to phonglab-$backend.png$" <<<"$out" ||
      fail "$backend: stdout does not name phonglab-$backend.png: $out"
  done
  [ ! -e phonglab.png ] || fail "phonglab.png appeared"

  new_case "scene: the default scene, with or without --default"
  run "$phonglab" scene
  [ "$status" -eq 0 ] || fail "scene: exit status $status: $err"
  local plain="$out"
  run "$phonglab" scene --default
  [ "$out" = "$plain" ] || fail "scene and scene --default differ"
  grep -q '"shininess": 20' <<<"$plain" || fail "the default scene has no shininess 20: $plain"
  new_case "scene --scene FILE: the file's scene with every default filled in"
  "$phonglab" scene >default.json
  printf '%s' '{"material": {"shininess": 42}}' >scene.json
  run "$phonglab" scene --scene scene.json
  [ "$status" -eq 0 ] || fail "exit status $status: $err"
  [ "$out" = "$(sed 's/"shininess": 20/"shininess": 42/' default.json)" ] ||
    fail "not the default scene with shininess 42: $(diff <(echo "$out") default.json)"
  new_case "scene --scene FILE: a bad file is refused like render refuses it"
  printf '%s' '{"background": [-0.1, 0, 0]}' >scene.json
  refused 2 'scene.json: /background/0: -0.1 is outside [0, 1]' "$phonglab" scene --scene scene.json
}

gl_faults() {
  case "$contexts" in *" egl "*)
    local egl_failed="phonglab render: cannot create an EGL OpenGL 3.3 core context:"
    new_case "EGL: no 3.3 core context: MESA_GL_VERSION_OVERRIDE=3.2"
    refused 1 "$egl_failed" env MESA_GL_VERSION_OVERRIDE=3.2 "$phonglab" render --context egl --size 64x64 -o out.png
    egl_says "  EGL surfaceless platform: no OpenGL 3.3 core context (eglCreateContext: EGL_BAD_MATCH)" \
      "  (MESA_GL_VERSION_OVERRIDE=3.2 is set: unset it)"
    new_case "EGL: no driver: GALLIUM_DRIVER=bogus"
    # Mesa leaks about 18 KB inside the driver it fails to start and then unloads (dlclose): under
    # ASan, LeakSanitizer cannot name the unloaded library, so no suppression can match it. Leak
    # detection is off for this case alone; address errors and UB are still reported.
    refused 1 "$egl_failed" env GALLIUM_DRIVER=bogus ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" \
      "$phonglab" render --size 64x64 -o out.png
    egl_says "  EGL surfaceless platform: eglInitialize failed (EGL_NOT_INITIALIZED)" \
      "  (GALLIUM_DRIVER=bogus is set: unset it)"
    new_case "EGL: GLSL 1.30"
    refused 1 "$egl_failed" env MESA_GLSL_VERSION_OVERRIDE=130 "$phonglab" render --size 64x64 -o out.png
    egl_says "  (MESA_GLSL_VERSION_OVERRIDE=130 is set: unset it)"
    new_case "EGL: an unknown PHONGLAB_EGL_PLATFORM"
    refused 1 "phonglab render: PHONGLAB_EGL_PLATFORM=x11: expected device or surfaceless (or unset: both)" \
      env PHONGLAB_EGL_PLATFORM=x11 "$phonglab" render --size 64x64 -o out.png
    ;;
  esac
  case "$contexts" in *" osmesa "*)
    new_case "OSMesa: no 3.3 core context: MESA_GL_VERSION_OVERRIDE=3.2"
    refused 1 "phonglab render: cannot create an OSMesa OpenGL 3.3 core context (MESA_GL_VERSION_OVERRIDE=3.2 is set; unset it)" \
      env MESA_GL_VERSION_OVERRIDE=3.2 "$phonglab" render --context osmesa --size 64x64 -o out.png
    new_case "OSMesa: a driver OSMesa does not have (Mesa would crash)"
    refused 1 "phonglab render: cannot create an OSMesa context: GALLIUM_DRIVER=bogus: OSMesa renders only with llvmpipe or softpipe; unset it" \
      env GALLIUM_DRIVER=bogus "$phonglab" render --context osmesa --size 64x64 -o out.png
    new_case "OSMesa: GLSL 1.30 (Mesa would crash)"
    refused 1 "phonglab render: cannot create an OSMesa context: MESA_GLSL_VERSION_OVERRIDE=130: phonglab's shaders need GLSL 3.30; unset it" \
      env MESA_GLSL_VERSION_OVERRIDE=130 "$phonglab" render --context osmesa --size 64x64 -o out.png
    ;;
  *)
    new_case "a context this build lacks: --context osmesa"
    refused 1 "phonglab render: this build has no osmesa context (configured with PHONGLAB_WITH_OSMESA=OFF, or its library was not found)" \
      "$phonglab" render --context osmesa --size 64x64 -o out.png
    ;;
  esac
  new_case "an unknown --context"
  refused 2 "--context: vulkan not in {egl,osmesa}" "$phonglab" render --context vulkan -o out.png

  # llvmpipe offers 1 and 4 samples per pixel; a request of 2 would be given 4 and is refused.
  local context
  for context in $contexts; do
    new_case "$context: samples per pixel the context does not offer: --samples 2"
    refused 2 "phonglab render: --samples 2: this GL context offers 1, 4 samples per pixel" \
      "$phonglab" render --context "$context" --samples 2 --size 64x64 -o out.png
    new_case "$context: samples per pixel the context does not offer: the scene's /samples 8"
    printf '{"samples": 8}' >scene.json
    refused 2 "phonglab render: scene.json: /samples: 8: this GL context offers 1, 4 samples per pixel" \
      "$phonglab" render --context "$context" --scene scene.json --size 64x64 -o out.png
  done

  # The context's limit (GL_MAX_VIEWPORT_DIMS, GL_MAX_RENDERBUFFER_SIZE; OSMesa's OSMESA_MAX_WIDTH) is 16384, the
  # same as --size's: 16385 is refused as bad input above, 16384 itself renders.
  new_case "a size at the context's limit renders"
  run "$phonglab" render --size 16384x16 -o out.png
  [ "$status" -eq 0 ] || fail "exit status $status: $err"
  cmp -s out.png "$work/known" && fail "out.png was not replaced"

  # Mesa dumps each shader it compiles under the SHA-1 of its source, and reads a replacement of the
  # same name from MESA_SHADER_READ_PATH: the vertex shaders replaced by a broken one.
  new_case "a shader that fails to compile"
  local shaders="$work/shaders"
  mkdir -p "$shaders"
  MESA_SHADER_DUMP_PATH="$shaders" "$phonglab" render --size 8x8 -o "$work/dumped.png" >/dev/null 2>&1
  local dumped=("$shaders"/VS_*.glsl)
  if [ ! -e "${dumped[0]}" ]; then
    fail "Mesa dumped no vertex shader into MESA_SHADER_DUMP_PATH"
  else
    for f in "${dumped[@]}"; do printf '#version 330 core\nvoid main() { gl_Position = undefined_thing; }\n' >"$f"; done
    refused 1 "phonglab render: cannot compile the vertex shader of 'object, per fragment, phong, 2 lights':" \
      env MESA_SHADER_READ_PATH="$shaders" "$phonglab" render --size 64x64 -o out.png
    case "$err" in *"undefined_thing' undeclared"*) ;; *) fail "the compiler's log is not printed: $err" ;; esac
  fi
}

# The reference's three files are written all or none: a failure at the second or the third leaves
# every one of them as it was (out.png its known bytes, an old ties file its own, none appearing).
reference_set_saving() {
  local scene="$work/set-ties.json"
  "$phonglab" scene --default | sed -e 's/"normals": false/"normals": true/' >"$scene"
  new_case "reference: the conformant file's path is a directory: none of the three written"
  mkdir out.conformant.png new.conformant.png  # with a file in each, as a directory in the way has
  printf 'kept' >out.conformant.png/inside
  printf 'kept' >new.conformant.png/inside
  printf 'old ties' >out.ties.png
  refused 2 "phonglab render: not saved: out.conformant.png: cannot replace: Is a directory" \
    "$phonglab" render --backend reference --scene "$scene" --size 64x64 -o out.png
  # $err is the last run's, with -o new.png.
  grep -qxF "phonglab render: nothing written: new.png, new.ties.png and new.conformant.png are as they were" <<<"$err" ||
    fail "render did not say that nothing was written: $err"
  new_case "reference: the ties file's path is a directory: none of the three written"
  mkdir out.ties.png new.ties.png
  printf 'kept' >out.ties.png/inside
  printf 'kept' >new.ties.png/inside
  refused 2 "phonglab render: not saved: out.ties.png: cannot replace: Is a directory" \
    "$phonglab" render --backend reference --scene "$scene" --size 64x64 -o out.png
  new_case "reference: the three files replace the old ones together, no temporary file left"
  printf 'old ties' >out.ties.png
  printf 'old conformant ties' >out.conformant.png
  run "$phonglab" render --backend reference --scene "$scene" --size 64x64 -o out.png
  [ "$status" -eq 0 ] || fail "exit status $status: $err"
  [ "$(ls -A | tr '\n' ' ')" = "out.conformant.png out.png out.ties.png " ] || fail "files beside it: $(ls -A)"
  run "$phonglab" compare out.png out.png --ties out.ties.png
  [ "$status" -eq 0 ] || fail "the new ties file does not belong to the new image: $out $err"
  run "$phonglab" compare out.png out.png --level conformant --ties out.conformant.png
  [ "$status" -eq 0 ] || fail "the new conformant file does not belong to the new image: $out $err"
}

# A render past the memory budget (docs/memory.md) is refused at once, exit 1, nothing written:
# under a second of CPU (user and system; the wall clock of a busy machine says little).
memory_budget() {
  local backend cpu TIMEFORMAT='%3U %3S'
  for backend in reference gl; do
    new_case "--size 16384x16384 --samples 4 past the memory budget: $backend"
    want_prefix_only=1
    refused 1 "phonglab render: --size 16384x16384 --samples 4: the $backend backend would need " \
      "$phonglab" render --backend "$backend" --size 16384x16384 --samples 4 -o out.png
    want_prefix_only=0
    grep -q "; at most 4.3 GB" <<<"$err" || fail "the refusal does not give the budget: $err"
    cpu=$({ time "$phonglab" render --backend "$backend" --size 16384x16384 --samples 4 -o out.png >/dev/null 2>&1; } 2>&1)
    awk -v t="$cpu" 'BEGIN { split(t, f, " "); exit !(f[1] + f[2] < 1.0) }' || fail "the refusal took $cpu s of CPU"
  done
}

saving() {
  new_case "-o into a directory that does not exist"
  refused 2 "phonglab render: not saved: nodir/out.png: cannot create a temporary file beside it: No such file or directory" \
    "$phonglab" render --size 64x64 -o nodir/out.png
  new_case "-o a directory with files in it: the rename fails"
  mkdir adir
  printf 'kept' >adir/inside
  refused 2 "phonglab render: not saved: adir: cannot replace: Is a directory" \
    "$phonglab" render --size 64x64 -o adir
  new_case "-o under a regular file"
  printf 'plain' >afile
  refused 2 "phonglab render: not saved: afile/out.png: cannot create a temporary file beside it: Not a directory" \
    "$phonglab" render --size 64x64 -o afile/out.png
  # A file size limit makes write() fail (EFBIG) even for root; SIGXFSZ ignored, as the shell passes on.
  # A limit that runs out is not bad input: exit 1.
  new_case "the write fails midway"
  refused 1 "phonglab render: not saved: out.png: cannot write: File too large" \
    bash -c 'trap "" XFSZ; ulimit -f 1; MESA_SHADER_CACHE_DISABLE=true exec "$0" render --size 256x256 -o out.png' "$phonglab"
  new_case "compare: a heat map into a directory that does not exist"
  "$phonglab" render --backend reference --size 32x32 -o a.png >/dev/null
  refused 2 "phonglab compare: nodir/heat.png: cannot create a temporary file beside it: No such file or directory" \
    "$phonglab" compare a.png a.png --heatmap nodir/heat.png

  reference_set_saving
  memory_budget

  new_case "a save replaces the old file, with no temporary file left"
  run "$phonglab" render --size 64x64 -o out.png
  [ "$status" -eq 0 ] || fail "exit status $status: $err"
  [ "$(head -c 8 out.png | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "out.png is not a PNG"
  [ "$(ls -A)" = "out.png" ] || fail "files beside it: $(ls -A)"

  # A kill in the middle of the write: past the file size limit SIGXFSZ, left at its default, ends
  # the process inside write(). The torn bytes are in the temporary file, the old file is whole.
  # Mesa's shader cache is off for it: Mesa 25 appends to its cache's index file (over 1 MB once
  # warm), which would meet the limit first.
  new_case "killed in the middle of the write"
  run bash -c 'ulimit -f 1; MESA_SHADER_CACHE_DISABLE=true "$0" render --size 256x256 -o out.png; exit $?' "$phonglab"
  [ "$status" -eq $((128 + 25)) ] || fail "exit status $status, want 153 (SIGXFSZ); stderr: $err"
  cmp -s out.png "$work/known" || fail "out.png lost its bytes"
  local left=(out.png.??????)
  [ "${#left[@]}" -eq 1 ] && [ -e "${left[0]}" ] || fail "want one temporary file beside out.png: $(ls -A)"
  [ "$(stat -c %s "${left[0]}")" -eq 1024 ] || fail "the temporary file holds $(stat -c %s "${left[0]}") bytes, want 1024"
}

no_lights() {
  local scene
  for model in phong fixed-function; do
    new_case "no lights, $model"
    scene="{\"lights\": [], \"lighting\": {\"model\": \"$model\"}, \"background\": [0, 0, 0.5]}"
    printf '%s' "$scene" >scene.json
    for backend in gl reference; do
      run "$phonglab" render --scene scene.json --backend "$backend" --size 96x64 -o "$backend.png"
      [ "$status" -eq 0 ] || fail "$backend: exit status $status: $err"
      [ -s "$backend.png" ] || fail "$backend: no image"
    done
    run "$phonglab" compare gl.png reference.png
    [ "$status" -eq 0 ] || fail "the two backends differ: $out"
  done
}

# The reference's ties through the binary: render --backend reference writes R.ties.png and says
# so, compare --ties accepts either outcome there and says how many it used, and a ties file that is
# not this image's (a plain image, a stale one, a missing one) is bad input.
depth_ties() {
  new_case "depth ties: the scene where they decide the match"
  "$phonglab" scene --default | sed -e 's/"tessellation": "auto"/"tessellation": 56/' \
    -e 's/"normals": false/"normals": true/' >ties.json
  run "$phonglab" render --scene ties.json --size 301x199 -o gl.png
  [ "$status" -eq 0 ] || fail "gl: exit status $status: $err"
  run "$phonglab" render --scene ties.json --size 301x199 --backend reference -o reference.png
  [ "$status" -eq 0 ] || fail "reference: exit status $status: $err"
  [ -s reference.ties.png ] || fail "no reference.ties.png"
  grep -q "^depth ties and line ties .* reference.ties.png" <<<"$out" || fail "render did not name the ties file: $out"
  run "$phonglab" compare gl.png reference.png --ties reference.ties.png
  [ "$status" -eq 0 ] || fail "with the ties the two backends differ: $out"
  grep -q "^ties: .* marked in reference.ties.png, [0-9]* decided the other way" <<<"$out" ||
    fail "compare did not say how many ties it used: $out"
  run "$phonglab" compare reference.png gl.png --ties reference.ties.png
  [ "$status" -eq 0 ] || fail "the images swapped, the ties are not honoured: $out"
  cp reference.ties.png stale.ties.png
  run "$phonglab" render --size 301x199 --backend reference -o reference.png
  [ ! -e reference.ties.png ] || fail "a render without ties left the previous image's reference.ties.png"
  grep -q "^no ties: removed reference.ties.png" <<<"$out" || fail "render did not say it removed the ties: $out"
  run "$phonglab" render --size 301x199 --backend reference -o other.png
  dir="$case_dir"

  new_case "compare: an image given as its own ties file"
  cp "$dir/gl.png" "$dir/other.png" .
  refused 2 "phonglab compare: other.png: not a ties file (no \"phonglab-ties\" record); \`phonglab render --backend reference -o OUT.png\` writes the ties of OUT.png as OUT.ties.png" \
    "$phonglab" compare other.png gl.png --ties other.png
  new_case "compare: a stale ties file, from the image rendered before"
  cp "$dir/gl.png" "$dir/reference.png" "$dir/stale.ties.png" .
  refused 2 "phonglab compare: stale.ties.png belongs to neither image: to reference.png: it records another image's fingerprint (the image was rendered again, or is another one); to gl.png: it records another image's fingerprint (the image was rendered again, or is another one)" \
    "$phonglab" compare gl.png reference.png --ties stale.ties.png
  new_case "compare: a ties file of another size"
  cp "$dir/gl.png" "$dir/stale.ties.png" .
  "$phonglab" render --scene "$dir/ties.json" --size 96x64 -o small.png >/dev/null
  refused 2 "phonglab compare: stale.ties.png belongs to neither image: to small.png: it records a 301x199 image, this one is 96x64; to small.png: it records a 301x199 image, this one is 96x64" \
    "$phonglab" compare small.png small.png --ties stale.ties.png
  new_case "compare: a missing ties file"
  cp "$dir/gl.png" "$dir/reference.png" .
  refused 2 "phonglab compare: missing.png: cannot open: No such file or directory" \
    "$phonglab" compare gl.png reference.png --ties missing.png
}

# The two levels through the binary: the level from the images' records and why, --level forcing
# either, the ties file of the other level refused, and images that are not two renders of one
# scene (an opaque one, the exact one against a rasterized one) named as such, not called different.
levels() {
  new_case "levels: the level from the images, forced, and the other level's ties refused"
  run "$phonglab" render --size 96x64 -o gl.png
  [ "$status" -eq 0 ] || fail "gl: exit status $status: $err"
  run "$phonglab" render --size 96x64 --backend reference -o reference.png
  [ -s reference.conformant.png ] || fail "no reference.conformant.png: $out"
  grep -q "^conformant ties (any GL with at least 4 subpixel bits" <<<"$out" || fail "render did not name the conformant ties: $out"
  run "$phonglab" compare gl.png reference.png
  [ "$status" -eq 0 ] || fail "the two backends differ: $out"
  grep -q "^level:      exact (gl.png drawn by llvmpipe" <<<"$out" || grep -q "^level:      conformant (gl.png drawn by" <<<"$out" ||
    fail "compare did not say its level and why: $out"
  run "$phonglab" compare gl.png reference.png --level conformant --ties reference.conformant.png
  [ "$status" -eq 0 ] || fail "at the conformant level the two backends differ: $out"
  grep -q "^level:      conformant (forced by --level)" <<<"$out" || fail "compare did not say the level was forced: $out"
  # The refusal names only files that exist: this view has no exact-level ties, so no reference.ties.png.
  [ ! -e reference.ties.png ] || fail "render wrote reference.ties.png for a view without exact-level ties"
  refused 2 "phonglab compare: reference.conformant.png holds the conformant level's ties, and the match is at the exact level: there is no reference.ties.png (render writes it only where reference.png has ties at the exact level, and it had none): leave out --ties, or add --level conformant" \
    "$phonglab" compare gl.png reference.png --level exact --ties reference.conformant.png
  # With normal lines the view has ties at both levels: each refusal names the other file.
  printf '{"overlays": {"normals": true}}' >normals.json
  run "$phonglab" render --scene normals.json --size 301x199 --backend reference -o lines.png
  [ -s lines.ties.png ] && [ -s lines.conformant.png ] || fail "no ties files for the normal lines: $out"
  refused 2 "phonglab compare: lines.conformant.png holds the conformant level's ties, and the match is at the exact level: give lines.ties.png, or --level conformant" \
    "$phonglab" compare lines.png lines.png --level exact --ties lines.conformant.png
  refused 2 "phonglab compare: lines.ties.png holds the exact level's ties, and the match is at the conformant level: give lines.conformant.png, or --level exact" \
    "$phonglab" compare lines.png lines.png --level conformant --ties lines.ties.png
  run "$phonglab" compare gl.png reference.png --heatmap heat.png
  grep -q "^heat map:   heat.png, black 0 to yellow [0-9]*/255" <<<"$out" || fail "compare did not give the heat map's scale: $out"
  new_case "levels: images that are not two renders of one scene"
  run "$phonglab" render --size 96x64 -o gl.png
  run "$phonglab" render --size 96x64 --backend exact -o exact.png
  run "$phonglab" compare gl.png exact.png
  [ "$status" -eq 1 ] || fail "gl against exact: exit status $status, want 1: $out"
  grep -q "exact.png is the exact ray-cast surface" <<<"$out" && grep -q "^not comparable$" <<<"$out" ||
    fail "compare did not say the exact image is not comparable: $out"
  run "$phonglab" render --size 96x64 --backend reference -o reference.png
  # A viewer screenshot is opaque: a grey 96x64 PNG, alpha 255 everywhere, stands in for one.
  python3 -c 'import struct, sys, zlib
def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
rows = b"".join(b"\0" + bytes([90, 90, 90, 255]) * 96 for _ in range(64))
sys.stdout.buffer.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 96, 64, 8, 6, 0, 0, 0))
                        + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))' >opaque.png
  run "$phonglab" compare opaque.png reference.png
  [ "$status" -eq 1 ] || fail "an opaque image: exit status $status, want 1: $out"
  grep -q "opaque.png is opaque" <<<"$out" && grep -q "^not comparable$" <<<"$out" ||
    fail "compare did not say the opaque image is not comparable: $out"
}

case "$section" in
  levels) levels ;;
  depth-ties) depth_ties ;;
  bad-input) bad_input ;;
  command-line) command_line ;;
  gl-faults) gl_faults ;;
  saving) saving ;;
  no-lights) no_lights ;;
  *) echo "unknown section $section" && exit 2 ;;
esac
echo "$section: $cases cases, $failures failures"
[ "$failures" -eq 0 ]
