#!/usr/bin/env bash
# The PNG writer at the default level: libpng + zlib row by row (SUB filter on every row, what mmm
# wrote before) against the banded writer (imageio/src/png_bands.cpp: bands deflated
# independently, joined into one zlib stream) on 1 and 2 threads, on every golden expected.png and
# on a 1024 x 1024 render (the 100k-triangle sphere pair of make_edge_scenes.py). Encode MB/s are
# of the 8-bit RGBA samples, the best of 5 encodes (bench_png). Every banded file is also read
# back by OpenImageIO's idiff against the original, which must find no differing pixel.
#
#   tools/bench/png.sh [--build DIR] [--work DIR] [--write FILE]
#
#   --build DIR   the build tree with bin/mmm and bin/bench_png (default build/release)
#   --work DIR    inputs and outputs (default build/png-bench)
#   --write FILE  also write the table there (tools/bench/png-results.md is the file the docs link)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$repo/build/release
work=""
write=""
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --work) work=$2; shift ;;
    --write) write=$(realpath -m "$2"); shift ;;
    -h|--help) sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "png: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$work" ] || work=$build/../png-bench
mkdir -p "$work/banded"
work=$(cd "$work" && pwd)
for tool in "$build/bin/mmm" "$build/bin/bench_png"; do
  [ -x "$tool" ] || { echo "png: error: $tool is not built" >&2; exit 1; }
done
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
[ -f "$work/scene_100k.json" ] || python3 "$repo/tools/bench/make_edge_scenes.py" "$build/bin/mmm" "$work" >/dev/null
mkdir -p "$work/render_1024"
(cd "$work" && "$build/bin/mmm" render --scene scene_100k.json -o render_1024/expected.png --png-compression 9 -q)
"$build/bin/bench_png" "$work/banded" "$repo"/golden/*/expected.png "$work/render_1024/expected.png" >"$work/png.txt"

# OpenImageIO reads every banded file to the same pixels as the original.
oiio="not checked (idiff from openimageio-tools is missing)"
if command -v idiff >/dev/null; then
  bad=0
  while read -r name _; do
    original=$repo/golden/${name%.png}/expected.png
    [ "$name" = render_1024.png ] && original=$work/render_1024/expected.png
    idiff -fail 0 -warn 0 "$original" "$work/banded/$name" >"$work/idiff.txt" 2>&1 || { echo "png: idiff differs: $name" >&2; bad=$((bad + 1)); }
  done <"$work/png.txt"
  oiio="$(wc -l <"$work/png.txt") of $(wc -l <"$work/png.txt") banded files read by OpenImageIO's idiff to the original's pixels"
  [ "$bad" = 0 ] || oiio="$bad files DIFFER when read by OpenImageIO's idiff"
fi
{
  echo "# Results: PNG writing at the default level, zlib row by row against banded deflate"
  echo
  echo "Written by \`tools/bench/png.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$repo" rev-parse --short HEAD)$(git -C "$repo" diff --quiet HEAD -- . 2>/dev/null || echo '+changes'),"
  echo "$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) cores, load average $load_before before and $(cut -d' ' -f1-3 /proc/loadavg) after the run."
  echo "Encode speed in MB of 8-bit RGBA samples per second, the best of 5 encodes per file; $oiio."
  echo "Do not copy these figures elsewhere; link this file."
  echo
  echo "| image | size | zlib row by row: bytes | MB/s | banded: bytes | 1 thread MB/s | 2 threads MB/s | bytes, banded over zlib |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|"
  awk '{ printf "| %s | %dx%d | %d | %.0f | %d | %.0f | %.0f | %+.2f%% |\n", $1, $2, $3, $5, $9 / $4, $8, $9 / $6, $9 / $7, 100 * ($8 / $5 - 1) }' "$work/png.txt" | grep render_1024 || true
  awk '{ z += $5; b += $8; tz += $4; t1 += $6; t2 += $7; mb += $9; n++ }
       END { printf "| all %d golden references and the render | | %d | %.0f | %d | %.0f | %.0f | %+.2f%% |\n", n - 1, z, mb / tz, b, mb / t1, mb / t2, 100 * (b / z - 1) }' "$work/png.txt"
  echo
  echo "<details><summary>every file</summary>"
  echo
  echo "| image | size | zlib bytes | zlib MB/s | banded bytes | 1 thread MB/s | 2 threads MB/s |"
  echo "|---|---|---:|---:|---:|---:|---:|"
  awk '{ printf "| %s | %dx%d | %d | %.0f | %d | %.0f | %.0f |\n", $1, $2, $3, $5, $9 / $4, $8, $9 / $6, $9 / $7 }' "$work/png.txt"
  echo
  echo "</details>"
} >"$work/png-results.md"
cat "$work/png-results.md" | head -14
[ -z "$write" ] || cp "$work/png-results.md" "$write"
