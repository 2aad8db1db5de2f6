# Sourced by the whole-process benchmark scripts (edges.sh, scale.sh, loader_memory.sh): one run of
# a command timed from outside, runs alternating with a peer's, medians, and the lines that say
# where and when a results file was measured. The caller sets `work` (the folder the *.times files
# go to) and `bench` (its own name, for error messages) before sourcing.

# bench_measure NAME CMD...: one run; appends "wall_s max_rss_kib minor_faults cpu_s" to
# $work/NAME.times. The wall time is bash's microsecond clock around the run (/usr/bin/time's own
# %e counts whole hundredths of a second), so it includes starting /usr/bin/time, about a
# millisecond; the peak is /usr/bin/time's %M, the minor page faults its %R, the CPU time its user
# + system time of every thread. A failed run stops the script with the command's last words.
bench_measure() {
  local name=$1 start end; shift
  start=$EPOCHREALTIME
  /usr/bin/time -f '%M %R %U %S' -o "$work/.time" "$@" >/dev/null 2>"$work/$name.stderr" ||
    { echo "$bench: error: $name failed: $(tail -3 "$work/$name.stderr")" >&2; exit 1; }
  end=$EPOCHREALTIME
  echo "$(awk -v a="${start/,/.}" -v b="${end/,/.}" 'BEGIN { printf "%.6f", b - a }') $(awk '{ printf "%s %s %.2f", $1, $2, $3 + $4 }' "$work/.time")" >>"$work/$name.times"
}

# bench_median NAME COLUMN: the median of one column of $work/NAME.times (1 wall, 2 peak, 3 minor
# faults, 4 CPU); the mean of the middle two for an even count.
bench_median() {
  awk -v c="$2" '{ print $c }' "$work/$1.times" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# bench_series RUNS NAME...: the commands in the arrays a_cmd, b_cmd, c_cmd, d_cmd (as many as names
# given; an empty array is skipped) run in turn, RUNS times, after one unrecorded run of each
# that warms the page cache. Alternating puts every command on the same machine state.
bench_series() {
  local runs=$1 i k; shift
  local -a names=("$@") arrays=(a_cmd b_cmd c_cmd d_cmd)
  for ((k = 0; k < ${#names[@]}; ++k)); do rm -f "$work/${names[k]}.times"; done
  for ((i = -1; i < runs; ++i)); do
    for ((k = 0; k < ${#names[@]}; ++k)); do
      local -n cmd=${arrays[k]}
      [ ${#cmd[@]} -eq 0 ] || bench_measure "${names[k]}" "${cmd[@]}"
      unset -n cmd
    done
    if [ "$i" -lt 0 ]; then
      for ((k = 0; k < ${#names[@]}; ++k)); do rm -f "$work/${names[k]}.times"; done
    fi
  done
}

# The results file's provenance: the commit (with "+changes" for a dirty tree) and the machine.
bench_commit() {
  echo "$(git -C "$repo" rev-parse --short HEAD)$(git -C "$repo" diff --quiet HEAD -- . 2>/dev/null || echo '+changes')"
}
bench_machine() {
  echo "$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) cores"
}

bench_seconds() { awk -v w="$1" 'BEGIN { printf "%.3f s", w }'; }
bench_ms() { awk -v w="$1" 'BEGIN { printf "%.1f ms", w * 1000 }'; }
bench_mib() { awk -v r="$1" 'BEGIN { printf "%.0f MiB", r / 1024 }'; }
bench_ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f×", b / a }'; }  # how many times A is faster than B

# bench_common_option ARGS...: the options every script takes: --build DIR, --work DIR, --runs N,
# --write FILE, and -h/--help, which prints the script's opening comment and exits. Sets
# bench_shift to the number of words taken, or returns 1 for a word that is not one of them.
bench_common_option() {
  bench_shift=2
  case $1 in
    --build|--work|--runs|--write) [ $# -ge 2 ] || { echo "$bench: $1 needs a value" >&2; exit 2; } ;;
  esac
  case $1 in
    --build) build=$(cd "$2" && pwd) ;;
    --work) work=$2 ;;
    --runs) runs=$2 ;;
    --write) write=$(realpath -m "$2") ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    *) return 1 ;;
  esac
}

# bench_work_folder DEFAULT: makes the work folder (--work, else DEFAULT) and sets work to its
# absolute path; checks that /usr/bin/time is there.
bench_work_folder() {
  [ -n "$work" ] || work=$1
  mkdir -p "$work"
  work=$(cd "$work" && pwd)
  [ -x /usr/bin/time ] || { echo "$bench: error: /usr/bin/time is missing (Debian package time)" >&2; exit 1; }
}
