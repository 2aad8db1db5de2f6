#!/usr/bin/env bash
# A fuzzing campaign: each named libFuzzer target (built with -DMMM_FUZZ=ON, clang, ASan + UBSan)
# runs for a fixed number of executions, starting from a scratch copy of its committed corpus,
# and one row per target goes into the results file: executions, wall time, executions per
# second, crashes, the commit fuzzed. A crash (or leak, timeout, out-of-memory) leaves its input
# in the artifact folder and makes the script exit 1; add the input to tests/fuzz/corpus/<kind>/
# so the corpus replay keeps it a test.
#
#   tests/fuzz/campaign.sh [--build DIR] [--work DIR] [--write FILE] TARGET=RUNS ...
#
#   --build DIR   the fuzz build tree, with bin/fuzz_* (default build/fuzz)
#   --work DIR    scratch corpora and artifacts (default: a new temporary folder)
#   --write FILE  append the rows there (tests/fuzz/campaign-results.md is the record)
#   --record      do not fuzz: judge the campaign already in --work (one stopped by hand) and write its row
#   TARGET=RUNS   e.g. md2=5000000 gltf=5000000 pcx=1000000 (fuzz_md2 on corpus/md2, ...)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$repo/build/fuzz
work=""
write=""
record=0
jobs=()
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift ;;
    --work) work=$2; shift ;;
    --write) write=$(realpath -m "$2"); shift ;;
    --record) record=1 ;;
    -h|--help) sed -n '2,16p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *=*) jobs+=("$1") ;;
    *) echo "campaign: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
[ ${#jobs[@]} -gt 0 ] || { echo "campaign: name at least one TARGET=RUNS" >&2; exit 2; }
[ -n "$work" ] || work=$(mktemp -d)
mkdir -p "$work"
commit=$(git -C "$repo" rev-parse --short HEAD)

# The longest input each target is given: enough for several frames / a few accessors, short
# enough that one execution stays cheap.
max_len() {
  case $1 in
    gltf|assimp) echo 16384 ;;
    collada_morph) echo 32768 ;;  # its seeds are real Collada files of 11 and 18 KB
    scene) echo 8192 ;;
    *) echo 4096 ;;
  esac
}

# A target's dictionary, when it has one (the scene format's keys and enum values).
dictionary() {
  [ -f "$repo/tests/fuzz/$1.dict" ] && echo "-dict=$repo/tests/fuzz/$1.dict"
  return 0
}

# A target's own libFuzzer options. fuzz_assimp reads with assimp in the fuzzing process, and
# assimp runs out of memory (or time) on some files where the reader mmm uses, a process of its
# own with caps, turns that into the file's error. So it fuzzes in fork mode (two children, each at
# the campaign's own priority), where a child that
# stops on an out-of-memory, a time-out or a crash is replaced and the campaign goes on; every
# crash artifact is replayed afterwards (triage below), and only those not inside libassimp's
# own allocation count as crashes. Its leaks (in libassimp, on some files it refuses) are not
# counted (nor at a child's exit: ASAN_OPTIONS=detect_leaks=0). The caps: 1 GiB of RSS, 20 s per
# input. (ASan's allocator_may_return_null would not
# help: its throwing operator new reports the failure instead of throwing std::bad_alloc.)
options() {
  case $1 in
    assimp) echo "-detect_leaks=0 -fork=2 -ignore_ooms=1 -ignore_timeouts=1 -ignore_crashes=1 -rss_limit_mb=1024 -timeout=20" ;;
  esac
  return 0
}

# fuzz_assimp writes each input to a file before assimp reads it (assimp reads files by name, as
# mmm's reader does), in a folder under TMPDIR: on a disk that writing and truncating costs several
# times the read itself, so a campaign puts it in memory (a folder of its own in /dev/shm, removed
# at the end: fork-mode children that stop on a crash, a time-out or their time limit leave their
# folders behind) unless TMPDIR says otherwise.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then
  TMPDIR=$(mktemp -d /dev/shm/mmm-campaign.XXXXXX)
  export TMPDIR
  trap 'rm -rf "$TMPDIR"' EXIT
fi

# Whether a target fuzzes in fork mode (its statistics and artifacts are read differently).
forked() { case " $(options "$1") " in *" -fork="*) return 0 ;; esac; return 1; }

# Prints one word per artifact of a forked campaign: "assimp-oom" for a crash input that replays
# as an allocation failure whose caller is libassimp (ASan aborts where a normal build throws
# std::bad_alloc), "assimp-crash" for one whose first frame of a library or of mmm's code is in
# libassimp (its own ai_assert aborts, its bad reads: in the reader process a crash message),
# "oom" and "timeout" for libFuzzer's own, "crash" for anything else (mmm's code first).
triage() {
  local binary=$1 folder=$2 file report
  for file in "$folder"/*; do
    [ -f "$file" ] || continue
    case $(basename "$file") in
      oom-*) echo oom; continue ;;
      timeout-*|slow-unit-*) echo timeout; continue ;;
    esac
    report=$(ASAN_OPTIONS=detect_leaks=0 timeout 300 "$binary" -runs=1 $(options_for_replay) "$file" 2>&1 || true)
    # The first stack frame in libassimp or in one of mmm's sources (not the sanitizer, libc or
    # libFuzzer's own frames) says whose the crash is.
    first=$(grep -E '^ +#[0-9]+ ' <<<"$report" | grep -E 'libassimp|/loaders/|/tests/fuzz/' | head -1)
    if grep -Eq 'SUMMARY: AddressSanitizer: (out-of-memory|allocation-size-too-big)' <<<"$report" &&
       grep -q 'libassimp' <<<"$first"; then
      echo assimp-oom
    elif grep -q 'libassimp' <<<"$first"; then
      echo assimp-crash
    else
      echo crash
    fi
  done
}
options_for_replay() { echo "-detect_leaks=0 -rss_limit_mb=1024 -timeout=20"; }

# One libFuzzer statistic ("stat::NAME: VALUE") from a log.
stat() { sed -n "s/^stat::$2: *//p" "$1" | tail -1; }

status=0
rows=()
for job in "${jobs[@]}"; do
  kind=${job%%=*}
  runs=${job#*=}
  binary=$build/bin/fuzz_$kind
  [ -x "$binary" ] || { echo "campaign: $binary not built" >&2; exit 2; }
  corpus=$work/$kind
  artifacts=$work/$kind-artifacts/
  mkdir -p "$corpus" "$artifacts"
  log=$work/$kind.log
  start=$(date +%s)
  rc=0
  leaks=""
  forked "$kind" && leaks="detect_leaks=0"
  seeds=$repo/tests/fuzz/corpus/$kind
  if forked "$kind"; then
    # The committed inputs on which assimp runs out of memory or time, aborts or crashes (oom-*,
    # slow-*, abort-*, segv-*) stay tests of the reader process (the corpus replay); a campaign
    # would only lose a child on each.
    seeds=$work/$kind-seeds
    mkdir -p "$seeds"
    find "$repo/tests/fuzz/corpus/$kind" -maxdepth 1 -type f ! -name 'oom-*' ! -name 'slow-*' ! -name 'abort-*' ! -name 'segv-*' -exec cp {} "$seeds" \;
  fi
  [ "$record" -eq 1 ] || ASAN_OPTIONS=${ASAN_OPTIONS:-$leaks} "$binary" -runs="$runs" -max_len="$(max_len "$kind")" $(dictionary "$kind") $(options "$kind") -print_final_stats=1 \
    -artifact_prefix="$artifacts" "$corpus" "$seeds" >"$log" 2>&1 || rc=$?
  seconds=$(( $(date +%s) - start ))
  if [ "$record" -eq 1 ]; then  # the campaign's own span: its log's first write to its last
    seconds=$(( $(command stat -c %Y "$log") - $(command stat -c %W "$log") ))
  fi
  if forked "$kind"; then
    # Fork mode prints no stat:: lines; the parent says how many inputs its children ran (in its
    # last "#N:" line when it was stopped before the end).
    executions=$(sed -n 's/^INFO: fuzzed for \([0-9]*\) iterations.*/\1/p' "$log" | tail -1)
    [ -n "$executions" ] || executions=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -1)
    per_second=$(( ${executions:-0} / (seconds > 0 ? seconds : 1) ))
    verdicts=$(triage "$binary" "$artifacts")
    count() { grep -cx "$1" <<<"$verdicts" || true; }
    crashes=$(count crash)
    [ "$crashes" -eq 0 ] || status=1
    crashes="$crashes ($(count assimp-oom) out of memory in libassimp, $(count assimp-crash) crashes in libassimp, $(count oom) over the RSS cap, $(count timeout) timeouts)"
  else
    executions=$(stat "$log" number_of_executed_units)
    per_second=$(stat "$log" average_exec_per_sec)
    crashes=$(find "$artifacts" -type f | wc -l)
    [ "$rc" -eq 0 ] && [ "$crashes" -eq 0 ] || status=1
  fi
  row="| $(date -u +%F) | $commit | fuzz_$kind | ${executions:-?} | $seconds s | ${per_second:-?} | $crashes |"
  echo "$row (log: $log)"
  rows+=("$row")
done
if [ -n "$write" ]; then
  printf '%s\n' "${rows[@]}" >>"$write"
fi
exit $status
