#!/usr/bin/env bash
# Frame times of `mmm view`, as README.md quotes them: each scene at 1024x768 on 2 threads,
# `bench 30` (30 frames, each orbited by 1 degree and shown) RUNS times in a private Xvfb with
# SDL's software renderer, and the median of the runs of mmm's drawing and of the whole frame.
#   view.sh MMM GOLDEN EDGES [RUNS]
# EDGES is the folder tools/bench/make_edge_scenes.py wrote (its scene_100k.json); RUNS is 5
# when not given. Needs Xvfb.
set -euo pipefail
mmm=$1 golden=$2 edges=$3 runs=${4:-5}
work=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp 3>"$work/display" </dev/null >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -n1 "$work/display")" SDL_RENDER_DRIVER=software
printf 'bench 30\nquit\n' >"$work/script"

median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

measure() {  # measure NAME SCENE
  : >"$work/mmm"
  : >"$work/shown"
  for _ in $(seq "$runs"); do
    line=$("$mmm" view --scene "$2" --size 1024x768 --threads 2 --script "$work/script" 2>/dev/null)
    # "mmm view: bench: 30 frames of 1024x768, M ms a frame (F fps), shown S ms a frame (G fps), threads 2"
    echo "$line" | sed -n 's/.*1024x768, \([0-9.]*\) ms.*/\1/p' >>"$work/mmm"
    echo "$line" | sed -n 's/.*shown \([0-9.]*\) ms.*/\1/p' >>"$work/shown"
  done
  local m s
  m=$(median <"$work/mmm")
  s=$(median <"$work/shown")
  awk -v name="$1" -v m="$m" -v s="$s" -v runs="$runs" -v all="$(tr '\n' ' ' <"$work/mmm")" 'BEGIN {
    printf "%-9s mmm %6.2f ms (%5.1f fps)  shown %6.2f ms (%5.1f fps)  medians of %d runs (mmm: %s)\n", name, m, 1000 / m, s, 1000 / s, runs, all }'
}

measure spot "$golden/spot_dissolve_half/scene.json"
measure sydney "$golden/sydney_10to60_frame3/scene.json"
measure pair100k "$edges/scene_100k.json"
