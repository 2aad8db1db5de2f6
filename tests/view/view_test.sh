#!/usr/bin/env bash
# Tests of `mmm view` as a user runs it, in a virtual X server (Xvfb) started here.
#   view_test.sh no-display MMM GOLDEN WORK    DISPLAY unset: the exact error, exit 1, nothing written;
#                                              a DISPLAY no server answers: SDL's error, exit 1
#   view_test.sh saved-frame MMM GOLDEN WORK   a script moves t, turns on a debug view, orbits and
#                                              saves: the PNG is `mmm render --scene` of the saved
#                                              scene byte for byte, and the X screen shows its pixels
#   view_test.sh quad-warning MMM GOLDEN WORK  an OBJ with quads: the triangulation warning is in
#                                              the messages panel
#   view_test.sh settings MMM GOLDEN WORK      every switch of the panel, a resize, pan, zoom and a
#                                              keyframe step: each saved PNG is its scene's render
#   view_test.sh bad-script MMM GOLDEN WORK    scripts with typos, keys and lights that do not exist,
#                                              files that cannot be written, a quote not closed,
#                                              pixels outside the picture:
#                                              FILE:LINE:COL errors with their codes, exit 1, checked
#                                              before the display is (it runs without one); a
#                                              quoted path with a space is accepted
#   view_test.sh inspect MMM GOLDEN WORK       inspect mode: the traces the viewer writes are
#                                              `mmm trace --json`'s byte for byte (covered,
#                                              background, after t moved, a debug view); the
#                                              outline and marker on the screen, gone with it off
#   view_test.sh inspect-click MMM GOLDEN WORK X_CLICK  clicks in inspect mode trace the image
#                                              pixel below the pointer (x_click, an Xlib client)
#   view_test.sh xdnd-drop MMM GOLDEN WORK XDND_DROP  an OBJ dropped onto the window by the XDND
#                                              protocol becomes the morph's B; the saved PNG is the
#                                              saved scene's render
#   view_test.sh keyframe-playback MMM GOLDEN WORK  frames over four key pairs, drawn after the
#                                              key files are moved away (read once), and keys with
#                                              materials of their own: each saved PNG is its
#                                              scene's render
#   view_test.sh model-playback MMM GOLDEN WORK  an MD2 model and glTF animations set to a frame,
#                                              stepped and saved: each saved PNG is its scene's render
#                                              and the flags form's (--animation A --frame N), the
#                                              in-betweens the goldens'; a glTF without --animation
#                                              plays its first, given or dropped; past the end stops
# Exit 77 (CTest's skip) when Xvfb or ImageMagick is missing, or mmm was built without its window.
set -euo pipefail
mode=$1 mmm=$2 golden=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*"; exit 77; }

if [ "$mode" = no-display ]; then
  set +e
  env -u DISPLAY -u WAYLAND_DISPLAY "$mmm" view --scene "$golden/cube_t050/scene.json" --save-as shot >out.txt 2>err.txt
  rc=$?
  set -e
  [ "$rc" = 1 ] || fail "exit code $rc, expected 1"
  [ "$(cat err.txt)" = "mmm view: error: no display (set DISPLAY, or use mmm render) [viewer-unavailable]" ] || fail "stderr: $(cat err.txt)"
  [ ! -s out.txt ] || fail "stdout not empty: $(cat out.txt)"
  [ -z "$(ls shot* 2>/dev/null)" ] || fail "files written: $(ls shot*)"
  # A display that is set but cannot be opened: SDL_Init fails, and that is said.
  set +e
  DISPLAY=:7391 "$mmm" view --scene "$golden/cube_t050/scene.json" --save-as shot >out.txt 2>err.txt
  rc=$?
  set -e
  if ! grep -q "built without SDL2" err.txt; then
    [ "$rc" = 1 ] || fail "unopenable display: exit code $rc, expected 1"
    case "$(cat err.txt)" in
      "mmm view: error: cannot open a window: "*" [viewer-unavailable]") ;;
      *) fail "unopenable display: stderr $(cat err.txt)" ;;
    esac
  fi
  [ -z "$(ls shot* 2>/dev/null)" ] || fail "files written: $(ls shot*)"
  echo "ok: no display"
  exit 0
fi

if [ "$mode" = bad-script ]; then
  # Without a display: the script is checked before the display is.
  view() { env -u DISPLAY -u WAYLAND_DISPLAY "$mmm" view --scene "$golden/cube_t050/scene.json" --script "$@"; }
  printf 'set t 0.5\n  orbit 10\nset blend 2\nfly away\n' >script.txt
  set +e
  view script.txt >out.txt 2>err.txt
  rc=$?
  set -e
  [ "$rc" = 1 ] || fail "exit code $rc, expected 1"
  expected="script.txt:2:3: error: expected 'orbit X Y' (numbers) [invalid-script]
script.txt:3:11: error: set blend: expected 0..1 or follow [invalid-script]
script.txt:4:1: error: unknown command 'fly' [invalid-script]"
  [ "$(cat err.txt)" = "$expected" ] || fail "stderr: $(cat err.txt)"
  [ ! -s out.txt ] || fail "stdout not empty: $(cat out.txt)"

  # What used to pass silently and then hang a harness waiting for the ready file.
  mkdir -p sub && touch ro.txt && chmod a-w ro.txt
  printf 'ready nodir/r.txt\ndump-messages .\nset light 99 on\nset light 0 off\nkey F13\nkey Escape\nwait-file nodir/x\n' >nonsense.txt
  printf 'dump-messages ro.txt\ndrop "a model.obj\nset "size" 64x64 # comment\ninspect 64 0\ninspect x 1\ninspect 1 2 nodir/t.json\n' >>nonsense.txt
  set +e
  view nonsense.txt >out.txt 2>err.txt
  rc=$?
  set -e
  [ "$rc" = 1 ] || fail "nonsense: exit code $rc, expected 1"
  expected="nonsense.txt:1:7: error: cannot write nodir/r.txt: No such file or directory [output-unwritable]
nonsense.txt:2:15: error: dump-messages .: is a directory [output-unwritable]
nonsense.txt:3:11: error: set light 99: the scene has 1 light (0 to 0) [invalid-script]
nonsense.txt:5:5: error: key F13: no such key (S, Space, Left, Right, I, Q, Escape) [invalid-script]
nonsense.txt:7:11: error: wait-file nodir/x: the folder nodir does not exist [invalid-script]
nonsense.txt:8:15: error: dump-messages ro.txt: read-only file (use --force to replace it) [output-unwritable]
nonsense.txt:9:6: error: a quote that is not closed [invalid-script]
nonsense.txt:11:9: error: inspect 64 0: outside the 64x64 picture [invalid-script]
nonsense.txt:12:1: error: expected 'inspect X Y [FILE]' (a pixel: column, row from the top) or 'inspect off' [invalid-script]
nonsense.txt:13:13: error: cannot write nodir/t.json: No such file or directory [output-unwritable]"
  [ "$(cat err.txt)" = "$expected" ] || fail "nonsense: stderr: $(cat err.txt)"

  # Quoted paths: a path with a space, a quote and a backslash in it, and '#' inside quotes.
  printf 'drop "my model.obj"\ndrop "say \\"hi\\" \\\\ #1.obj" # a comment\nready "sub/ready file.txt"\nquit\n' >quoted.txt
  set +e
  view quoted.txt >out.txt 2>err.txt
  rc=$?
  set -e
  # Every line is accepted, so the next check is the display's.
  [ "$rc" = 1 ] || fail "quoted: exit code $rc, expected 1 (no display)"
  [ "$(cat err.txt)" = "mmm view: error: no display (set DISPLAY, or use mmm render) [viewer-unavailable]" ] ||
    fail "quoted: stderr: $(cat err.txt)"
  echo "ok: bad script"
  exit 0
fi

command -v Xvfb >/dev/null || skip "Xvfb is not installed (apt-get install xvfb)"
command -v xwd >/dev/null || skip "xwd is not installed (apt-get install x11-apps)"
command -v convert >/dev/null && command -v compare >/dev/null || skip "ImageMagick is not installed"

# Our own X server; -displayfd picks a free display number and tells it.
# Its output goes to files, so no pipe of CTest's stays open in it.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>display.txt </dev/null >xvfb.log 2>&1 &
xvfb=$!
viewer=
# Whatever ends the test (a failure, CTest's timeout) ends the viewer and the X server too.
cleanup() {
  set +e
  [ -z "$viewer" ] || kill "$viewer" 2>/dev/null
  kill "$xvfb" 2>/dev/null
}
trap cleanup EXIT
trap 'exit 1' TERM INT
for _ in $(seq 100); do [ -s display.txt ] && break; sleep 0.1; done
[ -s display.txt ] || skip "Xvfb did not start: $(cat xvfb.log)"
export DISPLAY=":$(head -n1 display.txt)"
# SDL's software renderer: a 1:1 texture copy is then exact on any machine.
export SDL_RENDER_DRIVER=software

if [ "$mode" = saved-frame ]; then
  cat >script.txt <<'SCRIPT'
set t 0.25
debug normals
orbit 30 10
key S
ready ready.txt
wait-file go
quit
SCRIPT
  "$mmm" view --scene "$golden/cube_t050/scene.json" --script script.txt --save-as shot >out.txt 2>err.txt &
  viewer=$!
  for _ in $(seq 600); do [ -s ready.txt ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
  if grep -q "built without SDL2" err.txt; then skip "mmm was built without its window"; fi
  [ -s ready.txt ] || fail "the viewer never got ready: $(cat err.txt)"
  xwd -root -silent >screen.xwd
  touch go
  wait "$viewer" || fail "mmm view exited with $?: $(cat err.txt)"
  [ "$(cat out.txt)" = "mmm view: saved shot-0001.png and shot-0001.json" ] || fail "stdout: $(cat out.txt)"
  grep -q '"debug_view": "normals"' shot-0001.json || fail "the scene file has not the debug view"
  grep -q '"t": 0.25' shot-0001.json || fail "the scene file has not t = 0.25"
  "$mmm" render --scene shot-0001.json -o again.png -q
  cmp shot-0001.png again.png || fail "mmm render --scene shot-0001.json draws other bytes"
  cmp -s shot-0001.png "$golden/cube_t050/expected.png" && fail "the script changed nothing"
  read -r word x y w h <ready.txt
  [ "$word $w $h" = "image 256 256" ] || fail "ready.txt: $(cat ready.txt)"
  convert xwd:screen.xwd -crop "${w}x${h}+${x}+${y}" +repage -alpha off screen.png
  convert shot-0001.png -alpha off saved.png
  differing=$(compare -metric AE screen.png saved.png null: 2>&1 || true)
  [ "$differing" = 0 ] || fail "$differing pixels of the screen differ from the saved frame"
  echo "ok: saved frame = mmm render --scene, and on screen at $x,$y"
  exit 0
fi

if [ "$mode" = quad-warning ]; then
  printf 'dump-messages messages.txt\nquit\n' >script.txt
  # cube.obj is six quads.
  "$mmm" view "$golden/assets/generated/cube.obj" --script script.txt >out.txt 2>err.txt ||
    { grep -q "built without SDL2" err.txt && skip "mmm was built without its window"; fail "mmm view: $(cat err.txt)"; }
  expected="$golden/assets/generated/cube.obj:76:1: warning: 6 face(s) with more than 3 vertices were triangulated by ear clipping (first here) [polygon-triangulated]"
  [ "$(cat messages.txt)" = "$expected" ] || fail "messages panel: $(cat messages.txt)"
  echo "ok: the triangulation warning is in the messages panel"
  exit 0
fi
if [ "$mode" = settings ]; then
  cat >script.txt <<'SCRIPT'
set filter trilinear
set wrap mirrored_repeat
key S
set light 0 off
set two-sided on
set separate-specular on
set cull on
set size 200x150
pan 0.1 0.05
zoom 0.8
set blend 0.7
key S
set lighting off
set light 0 on
set filter nearest
set wrap clamp_to_edge
debug wireframe
key S
quit
SCRIPT
  "$mmm" view --scene "$golden/spot_dissolve_half/scene.json" --script script.txt --save-as spot >out.txt 2>err.txt ||
    { grep -q "built without SDL2" err.txt && skip "mmm was built without its window"; fail "mmm view: $(cat err.txt)"; }
  printf 'step 10\nkey S\nset frame 13\norbit -20 5\nkey S\nquit\n' >keys.txt
  "$mmm" view --scene "$golden/sydney_10to60_frame1/scene.json" --script keys.txt --save-as keys >>out.txt 2>err.txt ||
    fail "mmm view (keyframes): $(cat err.txt)"
  [ "$(grep -c saved out.txt)" = 5 ] || fail "stdout: $(cat out.txt)"
  for shot in spot-0001 spot-0002 spot-0003 keys-0001 keys-0002; do
    "$mmm" render --scene "$shot.json" -o "$shot-render.png" -q
    cmp "$shot.png" "$shot-render.png" || fail "$shot: mmm render --scene draws other bytes"
  done
  [ "$(convert spot-0002.png -format '%wx%h' info:)" = 200x150 ] || fail "set size did not resize the frame"
  grep -q '"frame": 11' keys-0001.json || fail "step 10 from frame 1 is not frame 11"
  grep -q '"frame": 13' keys-0002.json || fail "set frame 13 is not in the scene"
  cmp -s spot-0001.png spot-0002.png && fail "the switches changed nothing"
  echo "ok: 5 saved frames equal their scenes' renders"
  exit 0
fi
if [ "$mode" = keyframe-playback ]; then
  # Four keys (Sydney's two run frames, twice) and a scene playing them at 60 FPS from 10.
  syd="$golden/assets/md2-irrlicht"
  keyframe_scene() {  # keyframe_scene FOLDER: FOLDER/scene.json over FOLDER's k0.obj .. k3.obj
    cat >"$1/scene.json" <<JSON
{"keyframes": {"meshes": ["k0.obj", "k1.obj", "k2.obj", "k3.obj"], "source_fps": 10, "display_fps": 60, "frame": 3},
 "camera": {"frame_from": [1, 0.3, 0.6]}, "size": [160, 120]}
JSON
  }
  mkdir keys hidden
  cp "$syd/sydney.mtl" "$syd/sydney.png" keys/
  cp "$syd/sydney_f040_run001.obj" keys/k0.obj
  cp "$syd/sydney_f041_run002.obj" keys/k1.obj
  cp "$syd/sydney_f040_run001.obj" keys/k2.obj
  cp "$syd/sydney_f041_run002.obj" keys/k3.obj
  keyframe_scene keys
  # Frame 3 is key 0 -> 1 at t = 1/2, 10 is 1 -> 2 at 2/3, 16 is 2 -> 3 at 2/3, 18 the last key.
  printf 'key S\nready ready.txt\nwait-file go\nset frame 10\nkey S\nstep 6\nkey S\nset frame 18\nkey S\nquit\n' >script.txt
  "$mmm" view --scene keys/scene.json --script script.txt --save-as shot >out.txt 2>err.txt &
  viewer=$!
  for _ in $(seq 600); do [ -s ready.txt ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
  if grep -q "built without SDL2" err.txt; then skip "mmm was built without its window"; fi
  [ -s ready.txt ] || fail "the viewer never got ready: $(cat err.txt)"
  # The keys were all read for the first frame: the other pairs are drawn with the files gone.
  mv keys/k*.obj hidden/
  touch go
  wait "$viewer" || fail "mmm view exited with $?: $(cat err.txt)"
  mv hidden/k*.obj keys/
  [ "$(grep -c saved out.txt)" = 4 ] || fail "stdout: $(cat out.txt) stderr: $(cat err.txt)"
  for n in 1 2 3 4; do
    shot=shot-000$n
    frame=$(case $n in 1) echo 3 ;; 2) echo 10 ;; 3) echo 16 ;; 4) echo 18 ;; esac)
    grep -q "\"frame\": $frame," $shot.json || fail "$shot.json is not frame $frame"
    "$mmm" render --scene $shot.json -o $shot-render.png -q
    cmp $shot.png $shot-render.png || fail "$shot (frame $frame): mmm render --scene draws other bytes"
  done
  for a in 1 2 3; do
    for b in 2 3 4; do
      [ $a -lt $b ] && cmp -s shot-000$a.png shot-000$b.png && fail "shots $a and $b are the same picture"
    done
  done
  # Keys naming materials of their own (k1 and k3 another texture): each frame is still its
  # scene's render, whose texture0 is its first key's map_Kd and texture1 its second's.
  mkdir own
  cp keys/* own/
  printf 'newmtl skin\nKd 1 1 1\nmap_Kd stripes.png\n' >own/stripes.mtl
  cp "$golden/assets/generated/stripes.png" own/
  for k in 1 3; do sed -i 's/^mtllib sydney.mtl/mtllib stripes.mtl/' own/k$k.obj; done
  keyframe_scene own
  printf 'key S\nset frame 10\nkey S\nset frame 16\nkey S\nquit\n' >own.txt
  "$mmm" view --scene own/scene.json --script own.txt --save-as own >out.txt 2>err.txt || fail "mmm view (own materials): $(cat err.txt)"
  [ "$(grep -c saved out.txt)" = 3 ] || fail "stdout: $(cat out.txt) stderr: $(cat err.txt)"
  for shot in own-0001 own-0002 own-0003; do
    "$mmm" render --scene $shot.json -o $shot-render.png -q
    cmp $shot.png $shot-render.png || fail "$shot: mmm render --scene draws other bytes"
  done
  cmp -s own-0001.png shot-0001.png && fail "the stripes texture changed nothing"
  echo "ok: 4 frames over 4 key pairs from keys read once, 3 with keys of their own materials, each its scene's render"
  exit 0
fi
if [ "$mode" = model-playback ]; then
  syd="$golden/assets/md2-irrlicht/sydney.md2" tree="$golden/assets/gltf-hierarchy/hierarchy.gltf"
  run_view() {  # run_view SAVE_AS SCRIPT_TEXT ARGS...: the viewer runs the script and quits
    local save=$1 script=$2
    shift 2
    printf "$script" >"$save.txt"
    "$mmm" view "$@" --script "$save.txt" --save-as "$save" >"$save.out" 2>err.txt ||
      { grep -q "built without SDL2" err.txt && skip "mmm was built without its window"; fail "mmm view $*: $(cat err.txt)"; }
  }
  same() {  # same A.png B.png WHAT
    cmp "$1" "$2" || fail "$3: $1 and $2 differ"
  }
  is_frame() {  # is_frame SHOT N
    grep -Eq "\"frame\": $2(,|\$)" "$1.json" || fail "$1.json is not frame $2: $(grep '"frame"' "$1.json")"
  }
  # MD2: frames 3 and 7 of run (one frame a key), then 6, all as the flags form draws them.
  run_view md2 'set size 160x120\nset frame 3\nkey S\nstep 4\nkey S\nkey Left\nkey S\nquit\n' "$syd" --animation run
  for shot in 1:3 2:7 3:6; do
    n=${shot%%:*} frame=${shot#*:}
    is_frame md2-000$n $frame
    "$mmm" render --scene md2-000$n.json -o md2-$n-scene.png -q 2>/dev/null
    same md2-000$n.png md2-$n-scene.png "md2 frame $frame: mmm render --scene"
    "$mmm" render "$syd" --animation run --frame $frame --size 160x120 -o md2-$n-flags.png -q 2>/dev/null
    same md2-000$n.png md2-$n-flags.png "md2 frame $frame: mmm render A.md2 --frame"
  done
  cmp -s md2-0001.png md2-0002.png && fail "md2: frames 3 and 7 are the same picture"
  # An in-between at 60 FPS: the golden's frame 3 (key 0 -> 1 at t = 1/2), stepped to from 0.
  run_view md2i 'set frame 0\nstep 3\nkey S\nquit\n' --scene "$golden/sydney_10to60_frame3_md2/scene.json"
  is_frame md2i-0001 3
  "$mmm" render --scene "$golden/sydney_10to60_frame3_md2/scene.json" -o md2i-golden.png -q 2>/dev/null
  same md2i-0001.png md2i-golden.png "md2 in-between: the golden scene's render"
  # glTF given without --animation: its first, Sway (0 to 2 s: frames 0 to 120 at 60 FPS).
  run_view gltf 'set size 160x120\nset frame 90\nkey S\nstep -30\nkey S\nset frame 100000\nkey S\nstep 1\nkey S\nquit\n' "$tree"
  for shot in 1:90 2:60 3:120 4:120; do
    n=${shot%%:*} frame=${shot#*:}
    is_frame gltf-000$n $frame
    grep -q '"animation": "Sway"' gltf-000$n.json || fail "gltf-000$n.json does not play Sway"
    "$mmm" render --scene gltf-000$n.json -o gltf-$n-scene.png -q
    same gltf-000$n.png gltf-$n-scene.png "gltf frame $frame: mmm render --scene"
    "$mmm" render "$tree" --animation Sway --frame $frame --size 160x120 -o gltf-$n-flags.png -q
    same gltf-000$n.png gltf-$n-flags.png "gltf frame $frame: mmm render A.gltf --frame"
  done
  cmp -s gltf-0001.png gltf-0002.png && fail "gltf: frames 90 and 60 are the same picture"
  # The goldens' frames, stepped to from a --frame given to mmm view.
  run_view sway 'step 45\nkey S\nquit\n' --scene "$golden/gltf_hierarchy_sway_f90/scene.json" --frame 45
  "$mmm" render --scene "$golden/gltf_hierarchy_sway_f90/scene.json" -o sway-golden.png -q
  same sway-0001.png sway-golden.png "gltf_hierarchy_sway_f90"
  run_view pulse 'key Right\nkey Right\nkey S\nquit\n' --scene "$golden/gltf_stress_pulse_f97/scene.json" --frame 95
  is_frame pulse-0001 97
  "$mmm" render --scene "$golden/gltf_stress_pulse_f97/scene.json" -o pulse-golden.png -q
  same pulse-0001.png pulse-golden.png "gltf_stress_pulse_f97"
  # Dropped onto the window showing an OBJ: the glTF plays its first animation too.
  run_view drop "drop $tree\nset frame 30\nkey S\nquit\n" "$golden/assets/generated/cube.obj"
  is_frame drop-0001 30
  grep -q '"animation": "Sway"' drop-0001.json || fail "the dropped glTF does not play Sway"
  "$mmm" render --scene drop-0001.json -o drop-scene.png -q
  same drop-0001.png drop-scene.png "dropped gltf: mmm render --scene"
  echo "ok: MD2 and glTF frames set, stepped and saved are mmm render's, by scene and by flags"
  exit 0
fi
if [ "$mode" = inspect ]; then
  command -v python3 >/dev/null || skip "python3 is not installed"
  # Inspect mode on a textured, lit golden scene: the traces the viewer writes are `mmm trace
  # --json` of the same scene, pixel and frame byte for byte (a covered pixel, the background,
  # the pinned pixel after t moved, a debug view), and the screen shows the visible triangle's
  # outline at its corners and the square around the pixel, which are gone with inspect off.
  scene="$golden/cube_t050/scene.json"
  cat >script.txt <<'SCRIPT'
inspect 3 3 background.json
inspect 128 128 covered.json
set t 0.25
dump-trace moved.json
ready inspecting.txt
wait-file go1
inspect off
ready plain.txt
wait-file go2
debug normals
inspect 128 128 normals.json
quit
SCRIPT
  "$mmm" view --scene "$scene" --script script.txt >out.txt 2>err.txt &
  viewer=$!
  shot() {  # shot READY GO: waits for READY, takes the X screen as READY.rgb (its width in READY.width), lets the viewer go on
    for _ in $(seq 600); do [ -s "$1" ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
    if grep -q "built without SDL2" err.txt; then skip "mmm was built without its window"; fi
    [ -s "$1" ] || fail "the viewer never wrote $1: $(cat err.txt)"
    xwd -root -silent >screen.xwd
    convert xwd:screen.xwd -format '%w' info: >"$1.width"
    convert xwd:screen.xwd -depth 8 "rgb:$1.rgb"
    touch "$2"
  }
  shot inspecting.txt go1
  shot plain.txt go2
  wait "$viewer" || fail "mmm view exited with $?: $(cat err.txt)"
  trace() { "$mmm" trace --scene "$scene" --json "$@" 2>/dev/null; }
  trace --pixel 3,3 >background.ref
  trace --pixel 128,128 >covered.ref
  trace --pixel 128,128 --t 0.25 >moved.ref
  trace --pixel 128,128 --t 0.25 --debug-view normals >normals.ref
  for name in background covered moved normals; do
    cmp "$name.json" "$name.ref" || fail "$name.json is not mmm trace --json of the same pixel and frame"
  done
  grep -q '"winner": null' background.json || fail "pixel 3,3 is not the background"
  grep -q '"filter": "bilinear"' covered.json || fail "pixel 128,128 is not a textured pixel"
  cmp -s covered.json moved.json && fail "moving t did not trace the pinned pixel again"
  # The screen: magenta at the outline's corners and a yellow square two pixels around the
  # pinned one, on the picture only in inspect mode; the pinned pixel itself is the frame's.
  python3 - moved.json inspecting.txt plain.txt <<'PY' || fail "the outline on the screen"
import json, sys
def screen(ready):
    _, x, y, w, h = open(ready).read().split()
    width = int(open(ready + '.width').read())
    pixels = open(ready + '.rgb', 'rb').read()
    return (lambda px, py: tuple(pixels[3 * (py * width + px):3 * (py * width + px) + 3])), int(x), int(y), int(w), int(h)
trace = json.load(open(sys.argv[1]))
corners = trace['candidates'][trace['winner']]['corners']
shown, x, y, w, h = screen(sys.argv[2])
plain, px, py, _, _ = screen(sys.argv[3])
assert (px, py) == (x, y), 'the picture moved'
magenta, yellow = (255, 0, 255), (255, 255, 0)
checked = 0
for c in corners:
    cx, cy = c['x'] >> 8, c['y'] >> 8
    if 0 <= cx < w and 0 <= cy < h and max(abs(cx - 128), abs(cy - 128)) > 3:
        assert shown(x + cx, y + cy) == magenta, f'corner {cx},{cy}: {shown(x + cx, y + cy)}'
        checked += 1
assert checked >= 2, f'only {checked} corners on the picture'
for dx, dy in [(-2, -2), (2, -2), (-2, 2), (2, 2), (0, -2), (2, 0)]:
    assert shown(x + 128 + dx, y + 128 + dy) == yellow, f'marker at {dx},{dy}'
assert shown(x + 128, y + 128) == tuple(trace['rgba8'][:3]), 'the pinned pixel is not the traced colour'
on_picture = [plain(x + i, y + j) for j in range(h) for i in range(w)]
assert magenta not in on_picture and yellow not in on_picture, 'an overlay colour with inspect off'
assert sum(shown(x + i, y + j) == magenta for j in range(h) for i in range(w)) > 100, 'no outline'
print(f'ok: {checked} corners outlined')
PY
  # A trace asked for with no pixel pinned is the script's error, found when it runs.
  printf 'dump-trace t.json\nquit\n' >nopin.txt
  set +e
  "$mmm" view --scene "$scene" --script nopin.txt >out.txt 2>err.txt
  rc=$?
  set -e
  [ "$rc" = 1 ] || fail "dump-trace with no pin: exit code $rc, expected 1"
  [ "$(grep -v warning err.txt)" = "nopin.txt:1:1: error: dump-trace: no pixel is pinned (inspect X Y, or a click in inspect mode) [invalid-script]" ] ||
    fail "dump-trace with no pin: stderr $(cat err.txt)"
  [ ! -e t.json ] || fail "dump-trace with no pin wrote t.json"
  echo "ok: the viewer's traces are mmm trace's, and the outline is on the screen in inspect mode only"
  exit 0
fi
if [ "$mode" = inspect-click ]; then
  # Clicks on the window in inspect mode (x_click: the pointer moved there, button 1 pressed and
  # released): the window point becomes the image pixel below it, up to the last one; a click
  # beside the picture (on the trace column) pins nothing new.
  x_click=$5 scene="$golden/cube_t050/scene.json"
  cat >script.txt <<'SCRIPT'
key I
ready ready.txt
wait-file clicked1
wait-frames 2
dump-trace first.json
wait-file clicked2
wait-frames 2
dump-trace last.json
wait-file clicked3
wait-frames 2
dump-trace beside.json
quit
SCRIPT
  "$mmm" view --scene "$scene" --script script.txt >out.txt 2>err.txt &
  viewer=$!
  for _ in $(seq 600); do [ -s ready.txt ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
  if grep -q "built without SDL2" err.txt; then skip "mmm was built without its window"; fi
  [ -s ready.txt ] || fail "the viewer never got ready: $(cat err.txt)"
  read -r word x y w h <ready.txt
  n=0
  # One click at a time: the next when the viewer has written the trace of the last.
  for point in "100 90 first" "255 255 last" "256 10 beside"; do  # 256 is right of the 256-wide picture
    read -r px py name <<<"$point"
    n=$((n + 1))
    "$x_click" $((x + px)) $((y + py)) || fail "the click at $px,$py did not go through"
    touch "clicked$n"
    for _ in $(seq 600); do [ -s "$name.json" ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
  done
  wait "$viewer" || fail "mmm view exited with $?: $(cat err.txt)"
  "$mmm" trace --scene "$scene" --pixel 100,90 --json 2>/dev/null >first.ref
  "$mmm" trace --scene "$scene" --pixel 255,255 --json 2>/dev/null >last.ref
  cmp first.json first.ref || fail "the click at window $((x + 100)),$((y + 90)) did not trace pixel 100,90"
  cmp last.json last.ref || fail "the click on the last pixel did not trace pixel 255,255"
  cmp beside.json last.ref || fail "a click beside the picture moved the pin"
  echo "ok: clicks trace the pixel below them"
  exit 0
fi
if [ "$mode" = xdnd-drop ]; then
  # A file manager's drag and drop, by the XDND protocol (xdnd_drop, an Xlib client): the OBJ
  # dropped onto the window showing cube.obj becomes the B of its morph.
  xdnd_drop=$5
  cp "$golden/assets/generated/cube_twisted.obj" "dropped twisted.obj"
  cp "$golden/assets/generated/cube.mtl" .
  printf 'ready ready.txt\nwait-file dropped\nset t 0.5\nkey S\nquit\n' >script.txt
  "$mmm" view "$golden/assets/generated/cube.obj" --script script.txt --save-as shot >out.txt 2>err.txt &
  viewer=$!
  for _ in $(seq 600); do [ -s ready.txt ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
  if grep -q "built without SDL2" err.txt; then skip "mmm was built without its window"; fi
  [ -s ready.txt ] || fail "the viewer never got ready: $(cat err.txt)"
  read -r word x y w h <ready.txt
  uri="file://$PWD/dropped twisted.obj"
  "$xdnd_drop" "mmm view" $((x + w / 2)) $((y + h / 2)) "${uri// /%20}" || fail "the drop did not go through"
  touch dropped
  wait "$viewer" || fail "mmm view exited with $?: $(cat err.txt)"
  [ "$(cat out.txt)" = "mmm view: saved shot-0001.png and shot-0001.json" ] || fail "stdout: $(cat out.txt)"
  grep -q '"mesh_b": "dropped twisted.obj"' shot-0001.json || fail "the dropped file is not mesh_b: $(cat shot-0001.json)"
  "$mmm" render --scene shot-0001.json -o again.png -q
  cmp shot-0001.png again.png || fail "mmm render --scene shot-0001.json draws other bytes"
  "$mmm" render "$golden/assets/generated/cube.obj" -o cube.png -q
  cmp -s shot-0001.png cube.png && fail "the picture is cube.obj's alone"
  echo "ok: the OBJ dropped by XDND is the morph's B, and the saved frame is its scene's render"
  exit 0
fi
fail "unknown mode $mode"
