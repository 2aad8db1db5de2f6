#!/usr/bin/env bash
# PNG writing: what mmm's writer costs against the alternatives it was chosen from, on every
# golden expected.png and on the three 1024 x 1024 renders of make_edge_scenes.py (10k, 100k and
# 1M triangles, the scenes of edges.sh). bench_png encodes each image's 8-bit pixels with
# libpng + zlib row by row (mmm's writer before), mmm's banded writer (encode_png, and
# PngRowWriter fed 64-row bands as `mmm render` feeds it) on 1 and 2 threads, zlib level 1/2/3
# with the filters none/SUB/UP/PAETH over the whole image, zlib's RLE strategy, and libdeflate
# levels 1-6 on the whole filtered image (libdeflate compresses whole buffers only; Debian's
# libdeflate-dev, tools/install-deps.sh's test group). Every output is decoded by libpng to the
# same pixels (bench_png), mmm's files are read back by OpenImageIO's idiff too, and the whole
# `mmm render` of each render scene is timed with /usr/bin/time, paired with a build from before
# when --before is given (medians of the pairs).
#
#   tools/bench/png.sh [--build DIR] [--before DIR] [--runs N] [--work DIR] [--write FILE]
#
#   --build DIR   the build tree with bin/mmm and bin/bench_png (default build/release)
#   --before DIR  a folder with another mmm binary (e.g. a copy of bin/ from before a change):
#                 each render is run with both, alternately
#   --runs N      whole-process runs per scene and binary (default 9)
#   --work DIR    inputs and outputs (default build/png-bench)
#   --write FILE  also write the tables there (tools/bench/png-results.md is the file the docs link)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$repo/build/release
before=""
runs=9
work=""
write=""
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --before) before=$(cd "$2" && pwd); shift ;;
    --runs) runs=$2; shift ;;
    --work) work=$2; shift ;;
    --write) write=$(realpath -m "$2"); shift ;;
    -h|--help) sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "png: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$work" ] || work=$build/../png-bench
mkdir -p "$work/out"
work=$(cd "$work" && pwd)
for tool in "$build/bin/mmm" "$build/bin/bench_png"; do
  [ -x "$tool" ] || { echo "png: error: $tool is not built" >&2; exit 1; }
done
[ -z "$before" ] || [ -x "$before/mmm" ] || { echo "png: error: $before/mmm is missing" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "png: error: /usr/bin/time is missing (Debian's time package)" >&2; exit 1; }
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
scenes=(10k 100k 1000k)
[ -f "$work/scene_1000k.json" ] || python3 "$repo/tools/bench/make_edge_scenes.py" "$build/bin/mmm" "$work" >/dev/null
for n in "${scenes[@]}"; do
  mkdir -p "$work/render_$n"
  (cd "$work" && "$build/bin/mmm" render --scene "scene_$n.json" -o "render_$n/expected.png" --png-compression 9 -q)
done
renders=()
for n in "${scenes[@]}"; do renders+=("$work/render_$n/expected.png"); done
"$build/bin/bench_png" "$work/out" "$repo"/golden/*/expected.png "${renders[@]}" >"$work/png.txt"

# Whole-process renders at the default level: median wall, user and system seconds and peak RSS.
timed_render() {  # binary scene output
  (cd "$work" && /usr/bin/time -f '%e %U %S %M' "$1" render --scene "$2" -o "$3" -q 2>&1 >/dev/null | tail -1)
}
: >"$work/render-times.txt"
for n in "${scenes[@]}"; do
  for ((run = 0; run < runs; run++)); do
    echo "$n after $(timed_render "$build/bin/mmm" "scene_$n.json" "out/mmm_$n.png")" >>"$work/render-times.txt"
    [ -z "$before" ] || echo "$n before $(timed_render "$before/mmm" "scene_$n.json" "out/before_$n.png")" >>"$work/render-times.txt"
  done
done

# OpenImageIO reads every file mmm wrote (encode_png's, and mmm render's own) to the reference's pixels.
oiio="not checked (idiff from openimageio-tools is missing)"
if command -v idiff >/dev/null; then
  bad=0
  checked=0
  check() {  # reference candidate
    checked=$((checked + 1))
    idiff -fail 0 -warn 0 "$1" "$2" >"$work/idiff.txt" 2>&1 || { echo "png: idiff differs: $2" >&2; bad=$((bad + 1)); }
  }
  for f in "$repo"/golden/*/expected.png; do check "$f" "$work/out/$(basename "$(dirname "$f")").png"; done
  for n in "${scenes[@]}"; do
    check "$work/render_$n/expected.png" "$work/out/render_$n.png"
    check "$work/render_$n/expected.png" "$work/out/mmm_$n.png"
  done
  oiio="$checked of $checked files mmm wrote (encode_png's, and \`mmm render\`'s) read by OpenImageIO's idiff to the reference's pixels"
  [ "$bad" = 0 ] || oiio="$bad of $checked files DIFFER when read by OpenImageIO's idiff"
fi

method_table() {  # the methods' rows: the goldens summed, then each render
  awk -v scenes="${scenes[*]}" '
    { key = $4; if (!(key in seen)) { seen[key] = 1; order[++m] = key }
      if ($1 ~ /^render_/) { r = $1; sub(/^render_/, "", r); sub(/\.png$/, "", r)
        rb[key, r] = $5; rw[key, r] = $8 / $6; rc[key, r] = $8 / $7 }
      else { gb[key] += $5; gw[key] += $6; gc[key] += $7; gm[key] += $8; if (key == order[1]) n++ } }
    END {
      ns = split(scenes, s, " ")
      printf "| method | %d goldens: bytes | CPU MB/s | wall MB/s |", n
      for (i = 1; i <= ns; i++) printf " %s render: bytes | CPU MB/s | wall MB/s |", s[i]
      printf "\n|---|---:|---:|---:|"
      for (i = 1; i <= ns; i++) printf "---:|---:|---:|"
      printf "\n"
      for (k = 1; k <= m; k++) {
        key = order[k]
        printf "| %s | %d | %.0f | %.0f |", key, gb[key], gm[key] / gc[key], gm[key] / gw[key]
        for (i = 1; i <= ns; i++) printf " %d | %.0f | %.0f |", rb[key, s[i]], rc[key, s[i]], rw[key, s[i]]
        printf "\n"
      }
    }' "$work/png.txt"
}

render_table() {
  awk '
    function median(list,   a, c, i, j, t) {
      c = split(list, a, " ")
      for (i = 2; i <= c; i++) { t = a[i]; for (j = i - 1; j > 0 && a[j] + 0 > t + 0; j--) a[j + 1] = a[j]; a[j + 1] = t }
      return c % 2 ? a[(c + 1) / 2] : (a[c / 2] + a[c / 2 + 1]) / 2
    }
    { key = $1 " " $2; if (!(key in seen)) { seen[key] = 1; order[++m] = key }
      wall[key] = wall[key] " " $3; user[key] = user[key] " " $4; sys[key] = sys[key] " " $5; rss[key] = rss[key] " " $6; runs[key]++ }
    END {
      print "| scene | mmm | runs | wall s | user s | system s | peak RSS MiB |"
      print "|---|---|---:|---:|---:|---:|---:|"
      for (k = 1; k <= m; k++) {
        key = order[k]; split(key, p, " ")
        printf "| %s | %s | %d | %.3f | %.3f | %.3f | %.1f |\n", p[1], p[2], runs[key], median(wall[key]), median(user[key]), median(sys[key]), median(rss[key]) / 1024
      }
    }' "$work/render-times.txt"
}

{
  echo "# Results: PNG writing, mmm's banded writer against zlib and libdeflate"
  echo
  echo "Written by \`tools/bench/png.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$repo" rev-parse --short HEAD)$(git -C "$repo" diff --quiet HEAD -- . 2>/dev/null || echo '+changes'),"
  echo "$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) cores, load average $load_before before and $(cut -d' ' -f1-3 /proc/loadavg) after the run."
  echo "MB are the 8-bit RGBA samples; CPU MB/s divide them by the best CPU time of 7 encodes (the process's, every thread's),"
  echo "wall MB/s by the best wall time (on a loaded machine, wall times count the time other processes had the core);"
  echo "every output decoded by libpng to the same pixels; $oiio."
  echo "Do not copy these figures elsewhere; link this file."
  echo
  echo "## Encoders"
  echo
  echo "mmm-1t and mmm-2t: encode_png (write_image), bands deflated on 1 and 2 threads; stream-1t and stream-2t: PngRowWriter"
  echo "fed 64-row bands (\`mmm render\`'s way) into /dev/null, the same bytes; libpng-L2-sub: libpng row by row, mmm's writer"
  echo "before the bands; zlib-* and libdeflate-*: the whole image filtered, then one compression call (level, filter, -rle: Z_RLE)."
  echo
  method_table
  echo
  echo "## Whole \`mmm render\` at the default level (medians)"
  echo
  if [ -n "$before" ]; then
    echo "\"after\" is the build measured above, \"before\" the binary given with --before; the two were run alternately, $runs times each."
  else
    echo "$runs runs of the build measured above."
  fi
  echo
  render_table | sed "s|$repo/||g"
} >"$work/png-results.md"
sed -i "s|$repo/||g; s|$work|the work folder|g" "$work/png-results.md"
cat "$work/png-results.md"
[ -z "$write" ] || cp "$work/png-results.md" "$write"
