#!/usr/bin/env bash
# The in-process benchmarks (Google Benchmark, Release build), each run once with JSON output and
# written up as a results page beside this script, with the machine, the date, the commit and
# the load average before and after:
#   bench_raster   -> tools/bench/raster-results.md    render per frame, against Mesa when linked
#   bench_morph    -> tools/bench/morph-results.md     the morph kernel against memcpy
#   bench_loaders  -> tools/bench/loaders-results.md   parse_obj against tinyobjloader
#   bench_mesa_peer -> tools/bench/mesa-results.md     every conformance and golden scene drawn
#                      by mmm, softpipe and llvmpipe (built where OSMesa is; tests/conformance)
#   bench_floats   -> tools/bench/floats-results.md    the float fast path against from_chars
# These pages are the only place their figures live: docs link them, never copy them. Each
# benchmark's own JSON output is kept beside them, in tools/bench/results/micro-NAME.json.
#
# usage: tools/bench/micro.sh [--bin DIR] [--repetitions N] [raster] [morph] [loaders] [mesa] [floats]
#   --bin DIR        where the bench_* programs are (default build/release/bin; build them with
#                    `cmake --build build/release --target bench_raster bench_morph bench_loaders
#                    bench_mesa_peer bench_floats`)
#   --repetitions N  repetitions per benchmark, the page shows their medians (default 3)
#   names            which pages to write (default all five)
# bench_loaders and bench_floats read a real OBJ besides its generated grid: MMM_BENCH_OBJ, else pizza.obj of the
# shared model folder beside the repository (bench_loaders.cpp says where).
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
bin=$repo/build/release/bin
repetitions=3
kinds=()
while [ $# -gt 0 ]; do
  case $1 in
    --bin) bin=$2; shift 2 ;;
    --repetitions) repetitions=$2; shift 2 ;;
    raster|morph|loaders|mesa|floats) kinds+=("$1"); shift ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "micro.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#kinds[@]} -gt 0 ] || kinds=(raster morph loaders mesa floats)

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
cores=$(nproc)
commit=$(git -C "$repo" rev-parse --short HEAD)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [ -z "${MMM_BENCH_OBJ:-}" ]; then
  for models in "$repo/../shared/models" "$repo/../../shared/models"; do
    pizza=$models/odedstein-meshes/pizza/pizza.obj
    if [ -f "$pizza" ]; then export MMM_BENCH_OBJ=$pizza; break; fi
  done
fi

load() { cut -d' ' -f1-3 /proc/loadavg; }

for kind in "${kinds[@]}"; do
  program=$bin/bench_$kind
  [ "$kind" = mesa ] && program=$bin/bench_mesa_peer
  [ -x "$program" ] || { echo "micro.sh: $program is not built" >&2; exit 1; }
  args=(--benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true)
  command="$(basename "$program") ${args[*]}"
  echo "== $command"
  before=$(load)
  date=$(date -u '+%Y-%m-%d %H:%M UTC')
  "$program" "${args[@]}" --benchmark_out="$work/$kind.json" --benchmark_out_format=json \
    >"$work/$kind.txt"
  after=$(load)
  mkdir -p "$repo/tools/bench/results"
  python3 "$repo/tools/bench/micro_results.py" "$kind" "$work/$kind.json" \
    "$repo/tools/bench/$kind-results.md" --commit "$commit" --cpu "$cpu" --cores "$cores" \
    --load-before "$before" --load-after "$after" --command "$command" --date "$date" \
    --save-json "$repo/tools/bench/results/micro-$kind.json"
  echo "   wrote tools/bench/$kind-results.md"
done
