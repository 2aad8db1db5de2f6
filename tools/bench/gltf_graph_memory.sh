#!/usr/bin/env bash
# Peak memory of `mmm info` on generated glTF files whose JSON is mostly nodes, measured with
# /usr/bin/time (maximum resident set size), against the size of the file: the bound of
# Limits::max_gltf_graph_bytes_per_json_byte (loaders/README.md, "Limits and memory").
#
#   tools/bench/gltf_graph_memory.sh [--build DIR] [--work DIR] [--write FILE] [--label TEXT]
#
#   --write FILE  append the table to FILE under a heading with the date, the commit and TEXT
#
# Rows: N nodes of the form {"name":"node0000001","translation":[1.5,2.5,3.5]} (a flat scene,
# one triangle mesh), N = 10^4, 10^5, 10^6; and N = 10^6 empty nodes {}. Each row gives the file
# size, mmm's exit status and its peak RSS, and the ratio of the two.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$repo/build/release
work=""
write=""
label=""
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --work) work=$2; shift ;;
    --write) write=$(realpath -m "$2"); shift ;;
    --label) label=$2; shift ;;
    -h|--help) sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "gltf_graph_memory: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$work" ] || work=$build/../gltf-graph-memory
mkdir -p "$work"
generate() {  # generate N KIND FILE
  python3 - "$1" "$2" "$3" <<'PY'
import base64, struct, sys
n, kind, out = int(sys.argv[1]), sys.argv[2], sys.argv[3]
tri = base64.b64encode(struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)).decode()
with open(out, 'w') as f:
    f.write('{"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,%s"}],'
            '"bufferViews":[{"buffer":0,"byteLength":36}],'
            '"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],'
            '"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}' % tri)
    for i in range(1, n):
        f.write(',{}' if kind == 'empty' else ',{"name":"node%07d","translation":[1.5,2.5,3.5]}' % i)
    f.write('],"scenes":[{"nodes":[0]}],"scene":0}\n')
PY
}
table="| nodes | node form | file bytes | mmm info exit | peak RSS (KiB) | RSS / file |
|---|---|---|---|---|---|"
for row in "10000 named" "100000 named" "1000000 named" "1000000 empty"; do
  set -- $row
  file=$work/nodes_$1_$2.gltf
  [ -f "$file" ] || generate "$1" "$2" "$file"
  bytes=$(stat -c %s "$file")
  set +e
  /usr/bin/time -f "%M" -o "$work/time.txt" "$build/bin/mmm" info "$file" > /dev/null 2> "$work/stderr.txt"
  status=$?
  set -e
  rss=$(tail -1 "$work/time.txt")
  ratio=$(python3 -c "print(f'{$rss * 1024 / $bytes:.1f}')")
  table+="
| $1 | $2 | $bytes | $status | $rss | $ratio |"
done
echo "$table"
if [ -n "$write" ]; then
  { echo "## peak RSS of mmm info, $(date -u +%Y-%m-%d), $(git -C "$repo" rev-parse --short HEAD)${label:+: $label}"; echo; echo "$table"; echo; } >> "$write"
fi
