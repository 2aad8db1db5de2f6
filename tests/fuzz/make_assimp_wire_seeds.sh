#!/usr/bin/env bash
# Seeds for fuzz_assimp_wire: the replies of mmm-assimp-read to the meshes of tests/data/assimp,
# as read_assimp would ask for them (bounds wide enough for these files), written to
# tests/fuzz/corpus/assimp_wire/seed-<file>.reply.
#
#   tests/fuzz/make_assimp_wire_seeds.sh [BUILD_BIN]   (default build/release/bin)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
reader=${1:-$repo/build/release/bin}/mmm-assimp-read
out=$repo/tests/fuzz/corpus/assimp_wire
mkdir -p "$out"
for file in "$repo"/tests/data/assimp/cube_triangulate.dae "$repo"/tests/data/assimp/cube_with_diffuse_texture.3DS; do
  "$reader" --wire 2 --memory-bytes 4294967296 --cpu-seconds 20 --max-file-bytes 1048576 --max-vertices 4096 \
    --max-triangles 4096 --max-materials 64 --root "$(dirname "$file")" "$file" |
    cat >"$out/seed-$(basename "$file").reply"  # (through a pipe: the reader may write no file, RLIMIT_FSIZE 0)
done
ls -l "$out"
