#!/usr/bin/env bash
# How a render scales with the picture, as a user sees it: whole `mmm render` processes of the
# 100k-triangle scene of edges.sh (a morphed sphere pair, two bilinear textures, 2 threads, to
# PNG) at 1024², 4096², 8192² and 16384², timed from outside with /usr/bin/time: wall clock
# (median of paired runs, alternating with the peer so both see the same machine), peak RSS and
# minor page faults (the medians of the same runs). The peer is llvmpipe (mmm-osmesa: the same
# scene drawn by Mesa on 2 threads, also writing a PNG), run where it fits the machine: it holds
# the frame several times over (Mesa's buffers, the read-back, the float image it writes from),
# so --peer-max-side bounds it. The goals:
#
#   peak RSS ≤ 32 MiB at 10k triangles, 1024²
#   peak RSS ≤ 6 bytes a pixel + the inputs at 8192² (≤ 450 MiB for 100k triangles)
#   16384² in ≤ 1.6 GiB
#   llvmpipe / mmm ≥ 3× at 4096² and 8192²
#
#   tools/bench/scale.sh [--build DIR] [--work DIR] [--runs N] [--big-runs N]
#                        [--peer-max-side N] [--write FILE]
#
#   --build DIR          the build tree with bin/mmm and bin/mmm-osmesa (default build/release)
#   --work DIR           generated inputs and outputs (default build/scale)
#   --runs N             paired runs at 1024² and 4096² (default 5)
#   --big-runs N         paired runs at 8192² and 16384² (default 1)
#   --peer-max-side N    the largest side the peer is run at (default 8192)
#   --write FILE         also write the table there (tools/bench/scale-results.md is the file
#                        docs/performance.md links)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bench=scale
# shellcheck source=whole_process.sh
. "$repo/tools/bench/whole_process.sh"
build=$repo/build/release
work=""
runs=5
big_runs=1
peer_max=8192
write=""
while [ $# -gt 0 ]; do
  if bench_common_option "$@"; then shift "$bench_shift"; continue; fi
  case $1 in
    --big-runs) big_runs=$2; shift ;;
    --peer-max-side) peer_max=$2; shift ;;
    *) echo "scale: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bench_work_folder "$build/../scale"
mmm=$build/bin/mmm
osmesa=$build/bin/mmm-osmesa
[ -x "$mmm" ] || { echo "scale: error: $mmm is not built" >&2; exit 1; }
have_peer=1
[ -x "$osmesa" ] || { echo "scale: $osmesa is not built: mmm alone" >&2; have_peer=0; }
python3 "$repo/tools/bench/make_edge_scenes.py" "$mmm" "$work"
cd "$work"

# One scene file per size: edges.sh's scene with another size and output.
scene_at() {  # SIDE TRIANGLES_K -> prints the scene file's name
  local name="scene_${2}k_$1.json"
  python3 - "scene_${2}k.json" "$name" "$1" <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))
side = int(sys.argv[3])
scene["size"] = [side, side]
scene["output"] = f"out_{side}.png"
json.dump(scene, open(sys.argv[2], "w"), indent=1)
EOF
  echo "$name"
}

median() { bench_median "$@"; }
# series NAME_A NAME_B N: N runs of a_cmd alternating with b_cmd (none when b_cmd is empty),
# after one unrecorded run of each that warms the page cache.
series() { bench_series "$3" "$1" "$2"; }

mib() { bench_mib "$@"; }
rows=()
row() {  # LABEL SIDE RUNS NAME_MMM NAME_PEER GOAL
  local w1 r1 f1 pixels peer="| | | |" ratio=""
  w1=$(median "$4" 1); r1=$(median "$4" 2); f1=$(median "$4" 3)
  pixels=$(( $2 * $2 ))
  if [ -f "$work/$5.times" ]; then
    local w2 r2 f2
    w2=$(median "$5" 1); r2=$(median "$5" 2); f2=$(median "$5" 3)
    peer="| $(awk -v w="$w2" 'BEGIN { printf "%.3f s", w }') | $(mib "$r2") | $f2 |"
    ratio="**$(awk -v a="$w1" -v b="$w2" 'BEGIN { printf "%.2f×", b / a }')**"
  fi
  rows+=("| $1 | $3 | $(awk -v w="$w1" 'BEGIN { printf "%.3f s", w }') | $(mib "$r1") | $(awk -v r="$r1" -v p="$pixels" 'BEGIN { printf "%.2f", r * 1024 / p }') | $f1 $peer $ratio | $6 |")
}

echo "scale: in $work"
# 10k triangles at 1024², for the smallest goal (mmm alone).
scene=$(scene_at 1024 10)
a_cmd=("$mmm" render --scene "$scene" -o out_10k_1024.png -q); b_cmd=()
series render_10k_1024 none "$runs"
row "10k triangles, 1024²" 1024 "$runs" render_10k_1024 none '≤ 32 MiB'
for side in 1024 4096 8192 16384; do
  n=$runs; [ "$side" -ge 8192 ] && n=$big_runs
  scene=$(scene_at "$side" 100)
  a_cmd=("$mmm" render --scene "$scene" -o "out_$side.png" -q)
  b_cmd=()
  if [ "$have_peer" = 1 ] && [ "$side" -le "$peer_max" ]; then
    b_cmd=(env GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=2 "$osmesa" "$scene" -o "peer_$side.png")
  fi
  rm -f "$work/llvmpipe_$side.times"
  series "render_$side" "llvmpipe_$side" "$n"
  case $side in
    4096|8192) goal='≥ 3× faster'; [ "$side" = 8192 ] && goal="$goal, ≤ 450 MiB" ;;
    16384) goal='≤ 1.6 GiB' ;;
    *) goal='' ;;
  esac
  row "100k triangles, ${side}²" "$side" "$n" "render_$side" "llvmpipe_$side" "$goal"
  echo "scale: ${side}² done"
done

{
  echo "Measured by \`tools/bench/scale.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(bench_commit),"
  echo "$(bench_machine), $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo), load average $(cut -d' ' -f1-3 /proc/loadavg);"
  echo "\`mmm render\` of edges.sh's scene (2 textures, 2 threads, PNG) at each size; medians of the runs, wall clock,"
  echo "peak RSS and minor page faults of the whole process (\`/usr/bin/time\`). The peer is llvmpipe (mmm-osmesa,"
  echo "2 threads), run up to ${peer_max}² (empty where not run)."
  echo
  echo "| scene, size | runs | mmm | mmm peak | bytes a pixel | mmm minor faults | llvmpipe | llvmpipe peak | llvmpipe minor faults | llvmpipe / mmm | goal |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"
  printf '%s\n' "${rows[@]}"
} >"$work/scale-results.md"
cat "$work/scale-results.md"
[ -z "$write" ] || cp "$work/scale-results.md" "$write"
