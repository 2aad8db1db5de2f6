#!/usr/bin/env bash
# Frame times of `mmm view`: each scene at 1024x768 on 2 threads, `bench 30` (30 frames, each
# orbited by 1 degree and shown) RUNS times in a private Xvfb with SDL's software renderer, and
# the median of the runs of mmm's drawing and of the whole frame shown. The goals: Spot and
# Sydney at least 60 frames a second of mmm's drawing, the 100k-triangle pair at least 20.
#
#   tools/bench/view.sh [--build DIR] [--baseline DIR] [--edges DIR] [--runs N] [--write FILE]
#
#   --build DIR   the build tree with bin/mmm and bin/mmm-view (default build/release)
#   --baseline DIR  another build tree (say, of an earlier commit) measured in the same runs,
#                 alternating with --build's, so that machine load hits both alike; the table
#                 gets its median and the ratio of the two
#   --edges DIR   the folder tools/bench/make_edge_scenes.py wrote (its scene_100k.json;
#                 default build/edges, which tools/bench/edges.sh fills)
#   --runs N      runs per scene (default 5)
#   --write FILE  also write the table there (tools/bench/view-results.md is the file the
#                 README quotes)
# Needs Xvfb.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$repo/build/release
edges=""
baseline=""
runs=5
write=""
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --baseline) baseline=$(cd "$2" && pwd); shift ;;
    --edges) edges=$(cd "$2" && pwd); shift ;;
    --runs) runs=$2; shift ;;
    --write) write=$(realpath -m "$2"); shift ;;
    -h|--help) sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "view.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$edges" ] || edges=$build/../edges
mmm=$build/bin/mmm
golden=$repo/golden
[ -f "$edges/scene_100k.json" ] || python3 "$repo/tools/bench/make_edge_scenes.py" "$mmm" "$edges" >/dev/null

work=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp 3>"$work/display" </dev/null >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -n1 "$work/display")" SDL_RENDER_DRIVER=software
printf 'bench 30\nquit\n' >"$work/script"

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

drawing_ms() {  # drawing_ms MMM SCENE: one run's mean time of mmm's drawing, then of the whole frame
  local line
  line=$("$1" view --scene "$2" --size 1024x768 --threads 2 --script "$work/script" 2>/dev/null)
  # "mmm view: bench: 30 frames of 1024x768, M ms a frame (F fps), shown S ms a frame (G fps), threads 2"
  echo "$line" | sed -n 's/.*1024x768, \([0-9.]*\) ms.*shown \([0-9.]*\) ms.*/\1 \2/p'
}

row() {  # row NAME SCENE GOAL_FPS
  : >"$work/mmm"
  : >"$work/shown"
  : >"$work/base"
  for _ in $(seq "$runs"); do
    [ -z "$baseline" ] || drawing_ms "$baseline/bin/mmm" "$2" | cut -d' ' -f1 >>"$work/base"
    read -r m s < <(drawing_ms "$mmm" "$2")
    echo "$m" >>"$work/mmm"
    echo "$s" >>"$work/shown"
  done
  local m s b=""
  m=$(median <"$work/mmm")
  s=$(median <"$work/shown")
  [ -z "$baseline" ] || b=$(median <"$work/base")
  awk -v name="$1" -v m="$m" -v s="$s" -v b="$b" -v goal="$3" -v all="$(sort -n "$work/mmm" | tr '\n' ' ')" 'BEGIN {
    printf "| %s | %.1f ms | **%.0f fps** | %.1f ms (%.0f fps) | ≥ %d fps | %s|", name, m, 1000 / m, s, 1000 / s, goal, all
    if (b != "") printf " %.1f ms | %.2f |", b, m / b
    printf "\n" }'
}

{
  echo "Measured by \`tools/bench/view.sh\` on $(date -u '+%F %H:%M') UTC, commit $(git -C "$repo" rev-parse --short HEAD),"
  echo "$(sed -n 's/^model name[^:]*: *//p' /proc/cpuinfo | head -1 | awk '{print $1, $2}'), $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg);"
  echo "\`mmm view --scene S --size 1024x768 --threads 2\` with \`bench 30\` in Xvfb (SDL's software renderer), medians of $runs runs."
  echo
  if [ -z "$baseline" ]; then
    echo "| scene | mmm's drawing | that is | whole frame shown | goal (mmm's drawing) | the runs, ms |"
    echo "|---|---:|---:|---:|---|---|"
  else
    echo "Each run of this build alternates with one of the baseline, $(git -C "$baseline/../.." rev-parse --short HEAD 2>/dev/null || echo "$baseline")."
    echo
    echo "| scene | mmm's drawing | that is | whole frame shown | goal (mmm's drawing) | the runs, ms | baseline's drawing | this / baseline |"
    echo "|---|---:|---:|---:|---|---|---:|---:|"
  fi
  row "Spot (\`golden/spot_dissolve_half\`, 5.8k triangles, two textures)" "$golden/spot_dissolve_half/scene.json" 60
  row "Sydney (\`golden/sydney_10to60_frame3\`, keyframes at 60 FPS)" "$golden/sydney_10to60_frame3/scene.json" 60
  row "100k-triangle pair (\`make_edge_scenes.py\`)" "$edges/scene_100k.json" 20
} >"$work/view-results.md"
cat "$work/view-results.md"
[ -z "$write" ] || cp "$work/view-results.md" "$write"
