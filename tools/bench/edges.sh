#!/usr/bin/env bash
# What a user waits for: whole mmm processes, timed from outside with /usr/bin/time, in paired
# runs against a peer process doing the same job (alternating, so both see the same machine),
# medians of the runs. The rows and their goals:
#
#   mmm --help, mmm info on a 2-triangle OBJ    at most 20 ms wall and 25 MiB peak
#   mmm render of a morphed sphere pair at 1024x1024, two bilinear textures, 2 threads, to PNG,
#     10k / 100k / 1M triangles                 vs llvmpipe (mmm-osmesa: the same scene drawn by
#                                               Mesa, 2 threads, also writing a PNG): at least
#                                               3x / 3x / 4x faster; and each one's draw and
#                                               encode alone (its render minus its render of the
#                                               same scene at 1x1, which loads, morphs and sets up
#                                               the same), as the shared load bounds the ratio
#   mmm info on a 1M-triangle v/vt/vn OBJ       vs tinyobjloader loading it once in its own
#                                               process (peer-tinyobj-load): at least 5x faster
#   mmm sequence of 120 frames of the 100k pair at 1024², PNG: the marginal frame
#     ((120 frames - 1 frame) / 119) within 1.3x of one frame's draw and encode inside a
#     render (the 100k render minus the same render at 1x1, which loads, morphs and writes
#     the same but draws nothing); fewer runs (at most 3), as each takes 120 frames
#
#   tools/bench/edges.sh [--build DIR] [--work DIR] [--runs N] [--write FILE]
#
#   --build DIR   the build tree with bin/mmm, bin/mmm-osmesa, bin/peer-tinyobj-load
#                 (default build/release)
#   --work DIR    generated inputs and outputs (default build/edges; make_edge_scenes.py fills it)
#   --runs N      paired runs per row (default 7)
#   --write FILE  also write the table there (tools/bench/edges-results.md is the file the
#                 README quotes)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bench=edges
# shellcheck source=whole_process.sh
. "$repo/tools/bench/whole_process.sh"
build=$repo/build/release
work=""
runs=7
write=""
while [ $# -gt 0 ]; do
  if bench_common_option "$@"; then shift "$bench_shift"; continue; fi
  case $1 in
    *) echo "edges: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bench_work_folder "$build/../edges"
mmm=$build/bin/mmm
osmesa=$build/bin/mmm-osmesa
tinyobj=$build/bin/peer-tinyobj-load
for tool in "$mmm" "$osmesa" "$tinyobj"; do
  [ -x "$tool" ] || { echo "edges: error: $tool is not built" >&2; exit 1; }
done
python3 "$repo/tools/bench/make_edge_scenes.py" "$mmm" "$work"
cd "$work"

median() { bench_median "$@"; }
paired() { bench_series "$runs" "$1" "$2"; }  # NAME_A NAME_B: a_cmd against b_cmd
single() { local -a b_cmd=(); bench_series "$runs" "$1"; }

rows=()
row_alone() {  # label name goal
  local wall rss faults; wall=$(median "$2" 1); rss=$(median "$2" 2); faults=$(median "$2" 3)
  rows+=("| $1 | $(awk -v w="$wall" 'BEGIN { printf "%.1f ms", w * 1000 }') | $(awk -v r="$rss" 'BEGIN { printf "%.1f MiB", r / 1024 }') | $faults | | | | | $3 |")
}
row_pair() {  # label name_mmm name_peer goal
  local w1 r1 f1 w2 r2 f2; w1=$(median "$2" 1); r1=$(median "$2" 2); f1=$(median "$2" 3)
  w2=$(median "$3" 1); r2=$(median "$3" 2); f2=$(median "$3" 3)
  rows+=("| $1 | $(awk -v w="$w1" 'BEGIN { printf "%.3f s", w }') | $(awk -v r="$r1" 'BEGIN { printf "%.0f MiB", r / 1024 }') | $f1 | $(awk -v w="$w2" 'BEGIN { printf "%.3f s", w }') | $(awk -v r="$r2" 'BEGIN { printf "%.0f MiB", r / 1024 }') | $f2 | **$(awk -v a="$w1" -v b="$w2" 'BEGIN { printf "%.2f×", b / a }')** | $4 |")
}

echo "edges: $runs paired runs per row in $work"
a_cmd=("$mmm" --help); single help
row_alone '`mmm --help`' help '≤ 20 ms, ≤ 25 MiB'
a_cmd=("$mmm" info small.obj); single info_small
row_alone '`mmm info` on a 2-triangle OBJ' info_small '≤ 20 ms, ≤ 25 MiB'
# A scene file drawn at 1x1: the same load, morph, set-up and PNG writing with nothing to draw.
scene_1x1() {  # K
  python3 - "scene_${1}k.json" "scene_${1}k_1x1.json" <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))
scene["size"] = [1, 1]
json.dump(scene, open(sys.argv[2], "w"), indent=1)
EOF
}
draw_rows=()
row_draw() {  # label K: what each spends on drawing and encoding (its render minus its 1x1 render)
  local mmm_draw peer_draw
  mmm_draw=$(awk -v a="$(median "render_${2}k" 1)" -v b="$(median "render_${2}k_1x1" 1)" 'BEGIN { printf "%.6f", a - b }')
  peer_draw=$(awk -v a="$(median "llvmpipe_${2}k" 1)" -v b="$(median "llvmpipe_${2}k_1x1" 1)" 'BEGIN { printf "%.6f", a - b }')
  draw_rows+=("| $1 | $(bench_ms "$(median "render_${2}k_1x1" 1)") | $(bench_ms "$(median "llvmpipe_${2}k_1x1" 1)") | $(bench_ms "$mmm_draw") | $(bench_ms "$peer_draw") | **$(bench_ratio "$mmm_draw" "$peer_draw")** |")
}
for k in 10 100 1000; do
  label="${k}k"; [ "$k" = 1000 ] && label="1M"
  scene_1x1 "$k"
  a_cmd=("$mmm" render --scene "scene_${k}k.json" -o "out_${k}k.png" -q)
  b_cmd=(env GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$osmesa" "scene_${k}k.json" -o "peer_${k}k.png")
  c_cmd=("$mmm" render --scene "scene_${k}k_1x1.json" -o "out_${k}k_1x1.png" -q)
  d_cmd=(env GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$osmesa" "scene_${k}k_1x1.json" -o "peer_${k}k_1x1.png")
  bench_series "$runs" "render_${k}k" "llvmpipe_${k}k" "render_${k}k_1x1" "llvmpipe_${k}k_1x1"
  c_cmd=(); d_cmd=()
  goal='≥ 3×'; [ "$k" = 1000 ] && goal='≥ 4×'
  row_pair "render, $label triangles, 1024², 2 textures, 2 threads, PNG" "render_${k}k" "llvmpipe_${k}k" "$goal"
  row_draw "$label triangles" "$k"
done
# The sequence: 120 frames against 1, and the render's load-and-write share (the 1x1 render).
seq_runs=$(( runs < 3 ? runs : 3 ))
full_runs=$runs; runs=$seq_runs
a_cmd=("$mmm" sequence pair_100k_a.obj pair_100k_b.obj --scene scene_100k.json --frames 120 -o seq_120 -q --clean); single sequence_120
a_cmd=("$mmm" sequence pair_100k_a.obj pair_100k_b.obj --scene scene_100k.json --frames 1 -o seq_1 -q --clean); single sequence_1
runs=$full_runs
row_sequence() {  # the sequence row: frames/s, the marginal frame against the render's frame
  local w120 w1 r120 f120 render tiny marginal frame
  w120=$(median sequence_120 1); r120=$(median sequence_120 2); f120=$(median sequence_120 3)
  w1=$(median sequence_1 1); render=$(median render_100k 1); tiny=$(median render_100k_1x1 1)
  marginal=$(awk -v a="$w120" -v b="$w1" 'BEGIN { printf "%.6f", (a - b) / 119 }')
  frame=$(awk -v a="$render" -v b="$tiny" 'BEGIN { printf "%.6f", a - b }')
  rows+=("| \`mmm sequence\`, 120 frames of the 100k pair, 1024², PNG ($seq_runs runs): $(awk -v w="$w120" 'BEGIN { printf "%.1f", 120 / w }') frames/s | $(awk -v w="$w120" 'BEGIN { printf "%.3f s", w }') | $(awk -v r="$r120" 'BEGIN { printf "%.0f MiB", r / 1024 }') | $f120 | one render's draw + encode (render − 1×1 render): $(awk -v w="$frame" 'BEGIN { printf "%.1f ms", w * 1000 }') | | | marginal frame $(awk -v w="$marginal" 'BEGIN { printf "%.1f ms", w * 1000 }'): **$(awk -v a="$marginal" -v b="$frame" 'BEGIN { printf "%.2f×", a / b }')** | ≤ 1.3× |")
}
row_sequence
a_cmd=("$mmm" info grid_1m.obj); b_cmd=("$tinyobj" grid_1m.obj)
paired info_1m tinyobj_1m
row_pair '`mmm info`, 1M-triangle v/vt/vn OBJ (104 MB) vs tinyobjloader' info_1m tinyobj_1m '≥ 5×'

{
  echo "Measured by \`tools/bench/edges.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(bench_commit),"
  echo "$(bench_machine), load average $(cut -d' ' -f1-3 /proc/loadavg);"
  echo "medians of $runs paired runs, wall clock, peak RSS and minor page faults of the whole process (\`/usr/bin/time\`)."
  echo
  echo "| whole process | mmm | mmm peak | mmm minor faults | peer | peer peak | peer minor faults | mmm faster by | goal |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "Both renderers read, morph and set up the scene with the same mmm::scene code (mmm-osmesa differs"
  echo "only in who rasterizes), so the whole-process ratio is bounded by that shared part: the 1×1 renders"
  echo "below do all of it (the peer also makes its Mesa context and compiles its shaders) and draw nothing."
  echo "What each spends drawing and encoding the 1024² image is its render minus its 1×1 render (medians"
  echo "of the same paired runs)."
  echo
  echo "| scene | mmm at 1×1 | peer at 1×1 | mmm draw + encode | peer draw + encode | mmm faster by |"
  echo "|---|---:|---:|---:|---:|---:|"
  printf '%s\n' "${draw_rows[@]}"
} >"$work/edges-results.md"
cat "$work/edges-results.md"
[ -z "$write" ] || cp "$work/edges-results.md" "$write"
