#!/usr/bin/env bash
# The OBJ loader's whole-process time and memory, as a user meets them: `mmm info` on the
# 1M-triangle v/vt/vn grid (make_edge_scenes.py) against fast_obj loading the same file once in
# its own process (peer-fast-obj-load), timed from outside with /usr/bin/time in paired,
# alternating runs, medians of the runs: wall clock, CPU time (user + system), peak RSS, minor
# page faults. mmm parses on every core (its default; fast_obj reads on one thread); a third row,
# `mmm info --threads 1`, is the one-thread parse in the same runs.
# Goals: mmm at least 2x faster than fast_obj, at most 64 MiB peak.
#
#   tools/bench/loader_memory.sh [--build DIR] [--work DIR] [--runs N] [--write FILE]
#
#   --build DIR   the build tree with bin/mmm and bin/peer-fast-obj-load (default build/release;
#                 the peer needs -DMMM_FAST_OBJ_DIR=..., see tools/bench/CMakeLists.txt)
#   --work DIR    generated inputs (default build/edges; make_edge_scenes.py fills it)
#   --runs N      paired runs (default 9)
#   --write FILE  also write the table there (tools/bench/loader-memory-results.md is the file
#                 the docs link)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bench=loader_memory
# shellcheck source=whole_process.sh
. "$repo/tools/bench/whole_process.sh"
build=$repo/build/release
work=""
runs=9
write=""
while [ $# -gt 0 ]; do
  if bench_common_option "$@"; then shift "$bench_shift"; continue; fi
  case $1 in
    *) echo "loader_memory: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bench_work_folder "$build/../edges"
mmm=$build/bin/mmm
peer=$build/bin/peer-fast-obj-load
for tool in "$mmm" "$peer"; do
  [ -x "$tool" ] || { echo "loader_memory: error: $tool is not built (the peer needs -DMMM_FAST_OBJ_DIR)" >&2; exit 1; }
done
[ -f "$work/grid_1m.obj" ] || python3 "$repo/tools/bench/make_edge_scenes.py" "$mmm" "$work"
cd "$work"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

median() { bench_median "$@"; }
a_cmd=("$mmm" info grid_1m.obj); b_cmd=("$peer" grid_1m.obj); c_cmd=("$mmm" info --threads 1 grid_1m.obj)
bench_series "$runs" info_1m fast_obj_1m info_1m_t1
row() {  # label name
  printf '| %s | %s | %s | %s | %s |\n' "$1" "$(awk -v w="$(median "$2" 1)" 'BEGIN { printf "%.3f s", w }')" \
    "$(awk -v c="$(median "$2" 4)" 'BEGIN { printf "%.2f s", c }')" \
    "$(awk -v r="$(median "$2" 2)" 'BEGIN { printf "%.1f MiB", r / 1024 }')" "$(median "$2" 3)"
}
{
  echo "# Results: \`mmm info\` on a 1M-triangle OBJ against fast_obj (whole processes)"
  echo
  echo "Written by \`tools/bench/loader_memory.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(bench_commit),"
  echo "$(bench_machine), load average $load_before before and $(cut -d' ' -f1-3 /proc/loadavg) after the run."
  echo "Medians of $runs paired, alternating runs (\`/usr/bin/time\`: wall clock, CPU time of all threads, peak RSS, minor page faults) on"
  echo "\`grid_1m.obj\` ($(stat -c %s grid_1m.obj) bytes, $(grep -c '^f ' grid_1m.obj) faces, from \`make_edge_scenes.py\`), after one unmeasured run each."
  echo "mmm parses on all $(nproc) cores (its default: the text in chunks, joined in file order); fast_obj reads on one thread."
  echo "Goals: mmm at least 2× faster than fast_obj, at most 64 MiB peak. Do not copy these figures elsewhere; link this file."
  echo
  echo "| whole process | wall | CPU | peak RSS | minor faults |"
  echo "|---|---:|---:|---:|---:|"
  row '`mmm info grid_1m.obj`' info_1m
  row 'fast_obj (`peer-fast-obj-load grid_1m.obj`)' fast_obj_1m
  row '`mmm info --threads 1 grid_1m.obj`' info_1m_t1
  echo
  echo "mmm faster by $(awk -v a="$(median info_1m 1)" -v b="$(median fast_obj_1m 1)" 'BEGIN { printf "%.2f×", b / a }') (wall, medians)."
} >"$work/loader-memory-results.md"
cat "$work/loader-memory-results.md"
[ -z "$write" ] || cp "$work/loader-memory-results.md" "$write"
