#!/usr/bin/env bash
# The viewer's picture in docs/viewer.md, made again: `mmm view` on the man-to-woman morph golden
# (golden/smpl_man_to_woman) at t = 0.5, inspect mode on with one pixel of her arm traced, in a
# virtual X server (Xvfb) of its own; the window is cut out of a screenshot of the X screen.
# The panel's frame and load times are this machine's at that moment.
#
#   tools/view/screenshot.sh [--build DIR] [-o FILE]
#
#   --build DIR   the build tree with bin/mmm (default build/release)
#   -o FILE       the PNG written (default tools/mmm/doc/viewer.png)
#
# Needs Xvfb, xwd (x11-apps), xwininfo (x11-utils) and ImageMagick's convert.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$repo/build/release
output=$repo/tools/mmm/doc/viewer.png
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    -o) output=$(realpath -m "$2"); shift ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    *) echo "screenshot: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
mmm=$build/bin/mmm
[ -x "$mmm" ] || { echo "screenshot: error: $mmm is not built" >&2; exit 1; }
for tool in Xvfb xwd xwininfo convert; do
  command -v "$tool" >/dev/null || { echo "screenshot: error: $tool is not installed" >&2; exit 1; }
done
work=$(mktemp -d)
xvfb=
viewer=
cleanup() {
  [ -z "$viewer" ] || kill "$viewer" 2>/dev/null || true
  [ -z "$xvfb" ] || kill "$xvfb" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

Xvfb -displayfd 3 -screen 0 2560x1440x24 -nolisten tcp 3>"$work/display.txt" </dev/null >"$work/xvfb.log" 2>&1 &
xvfb=$!
for _ in $(seq 100); do [ -s "$work/display.txt" ] && break; sleep 0.1; done
[ -s "$work/display.txt" ] || { echo "screenshot: error: Xvfb did not start: $(cat "$work/xvfb.log")" >&2; exit 1; }
export DISPLAY=":$(head -n1 "$work/display.txt")"
export SDL_RENDER_DRIVER=software  # the picture is then the frame's exact bytes

cat >"$work/script.txt" <<SCRIPT
set size 640x560
set t 0.5
orbit 25 5
key I
inspect 300 260
wait-frames 3
ready $work/ready.txt
wait-file $work/go
quit
SCRIPT
# Run from the golden's folder, so that the messages panel names the files as the scene does.
(cd "$repo/golden/smpl_man_to_woman" && exec "$mmm" view --scene scene.json --script "$work/script.txt" --save-as "$work/shot") \
  >"$work/out.txt" 2>"$work/err.txt" &
viewer=$!
for _ in $(seq 600); do [ -s "$work/ready.txt" ] || ! kill -0 "$viewer" 2>/dev/null && break; sleep 0.1; done
[ -s "$work/ready.txt" ] || { echo "screenshot: error: the viewer never got ready: $(cat "$work/err.txt")" >&2; exit 1; }
geometry=$(xwininfo -root -tree | sed -n 's/.*"mmm view": .* \([0-9]*x[0-9]*+[0-9]*+[0-9]*\) .*/\1/p' | head -1)
[ -n "$geometry" ] || { echo "screenshot: error: no mmm view window on the screen" >&2; exit 1; }
xwd -root -silent >"$work/screen.xwd"
touch "$work/go"
wait "$viewer"
viewer=
convert "xwd:$work/screen.xwd" -crop "$geometry" +repage -alpha off "$work/viewer.png"
mv "$work/viewer.png" "$output"
echo "screenshot: wrote $output ($geometry of the screen)"
