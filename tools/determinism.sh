#!/usr/bin/env bash
# The determinism matrix: the same scene dumps must give the same pixel, depth and morph bits
# with every compiler, optimisation level, thread count, instruction set and CPU, and the same
# bits as the normal release build that recorded them.
#
#   tools/determinism.sh [options]
#
#   --work DIR              builds, dumps and logs (default: build-det-matrix in the repo)
#   --dump-tool PATH        a built mmm-det-dump; with --reference-driver, skips building the
#   --reference-driver PATH host (release) tools in DIR/host
#   --no-aarch64            skip the AArch64 leg (CI does: see README.md)
#   --aarch64-max-side N    render the AArch64 leg's scenes at most N pixels wide (default 0 =
#                           full size); the references are then recorded at that size too
#   --threads "1 2 7"       thread counts of every leg
#   --jobs N                parallel compile jobs (default 2)
#   --only "LEG..."         run only these legs (names as in the table)
#   --break-with-fma        build a driver with -O3 -march=native -ffp-contract=fast (FMA
#                           contraction on) next to its twin without it, and report the scenes
#                           whose bits changed; exit 0 if the matrix caught it, 1 if not
#
# Legs: gcc-O0, gcc-O3-native, clang-O2, aarch64-gcc-O2 (cross g++-aarch64-linux-gnu, static,
# run under qemu-aarch64). Every leg runs once per morph-kernel instruction set that its driver
# and this CPU can run (mmm-det-driver --isas; each forced with MMM_MAX_ISA), so every build of
# the hot loops is compared, not only the one the machine picks. Each leg is tests/determinism/matrix (mmm::morph + mmm::raster +
# mmm-det-driver only) configured in its own folder, so reruns are incremental.
# Exit code: 0 every run gave the reference bits, 1 something differed or failed, 2 usage.
set -uo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=$repo/build-det-matrix
dump_tool=""
reference_driver=""
with_aarch64=1
aarch64_max_side=0
threads=(1 2 7)
jobs=2
break_with_fma=0
only=""

usage() { sed -n '2,26p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --work) work=$2; shift ;;
    --dump-tool) dump_tool=$2; shift ;;
    --reference-driver) reference_driver=$2; shift ;;
    --no-aarch64) with_aarch64=0 ;;
    --aarch64-max-side) aarch64_max_side=$2; shift ;;
    --threads) read -r -a threads <<<"$2"; shift ;;
    --jobs) jobs=$2; shift ;;
    --only) only=" $2 "; shift ;;
    --break-with-fma) break_with_fma=1 ;;
    -h|--help) usage ;;
    *) echo "determinism: unknown option $1" >&2; usage ;;
  esac
  shift
done
mkdir -p "$work" || exit 2
work=$(cd "$work" && pwd)
log=$work/log
mkdir -p "$log"

now() { echo "${EPOCHREALTIME/,/.}"; }
seconds_since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
die() { echo "determinism: error: $*" >&2; exit 1; }

# ---- 1. the host tools: the normal release build of mmm-det-dump and mmm-det-driver --------
if [ -z "$dump_tool" ] || [ -z "$reference_driver" ]; then
  echo "== host release build ($work/host)"
  cmake -S "$repo" -B "$work/host" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMMM_BUILD_BENCH=OFF \
    >"$log/host-configure.txt" 2>&1 || die "host configure failed, see $log/host-configure.txt"
  cmake --build "$work/host" -j "$jobs" --target mmm-det-dump mmm-det-driver \
    >"$log/host-build.txt" 2>&1 || die "host build failed, see $log/host-build.txt"
  dump_tool=$work/host/bin/mmm-det-dump
  reference_driver=$work/host/bin/mmm-det-driver
fi

# ---- 2. the dumps: every golden scene and the built-in scenes ------------------------------
goldens=()
for f in "$repo"/golden/*/scene.json; do [ -f "$f" ] && goldens+=("$f"); done
make_dumps() {  # folder, max side
  rm -rf "$1" && mkdir -p "$1"
  "$dump_tool" --out "$1" --data "$repo/tests/data/determinism" --max-side "$2" "${goldens[@]}" \
    >"$1.list" 2>"$1.errors.txt" || die "mmm-det-dump failed: $(head -5 "$1.errors.txt")"
}
echo "== dumps: ${#goldens[@]} golden scenes + built-in scenes"
start=$(now)
full_dumps=$work/dumps/full
make_dumps "$full_dumps" 0
dump_count=$(wc -l <"$full_dumps.list")
echo "   $dump_count dumps in $(seconds_since "$start") s ($(du -sh "$full_dumps" | cut -f1))"
small_dumps=$full_dumps
if [ "$with_aarch64" = 1 ] && [ "$break_with_fma" = 0 ] && [ "$aarch64_max_side" != 0 ]; then
  small_dumps=$work/dumps/max$aarch64_max_side
  make_dumps "$small_dumps" "$aarch64_max_side"
fi

# ---- 3. the legs ---------------------------------------------------------------------------
# A leg is: name, C++ compiler (or "toolchain:FILE"), optimisation flags, flags appended after
# the project's own, the program that runs the driver ("" = natively), the dump folder.
legs=()
if [ "$break_with_fma" = 1 ]; then
  if [ "$(uname -m)" = x86_64 ] && ! grep -qw fma /proc/cpuinfo; then
    echo "FMA build: skipped (this CPU has no FMA instructions, -march=native cannot fuse)"
    exit 0
  fi
  # The FMA build and its twin without FMA (the matrix's own gcc-O3-native leg, already built
  # when CTest ran determinism.matrix first): only what the twin gets right counts as caught.
  legs+=("gcc-O3-native|g++|-O3 -march=native|||$full_dumps")
  legs+=("gcc-O3-native-fma|g++|-O3 -march=native|-ffp-contract=fast||$full_dumps")
else
  legs+=("gcc-O0|g++|-O0|||$full_dumps")
  legs+=("gcc-O3-native|g++|-O3 -march=native|||$full_dumps")
  legs+=("clang-O2|clang++|-O2|||$full_dumps")
  if [ "$with_aarch64" = 1 ]; then
    legs+=("aarch64-gcc-O2|toolchain:$repo/tests/determinism/aarch64-toolchain.cmake|-O2||qemu-aarch64|$small_dumps")
  fi
fi

build_leg() {  # name compiler flags extra: builds WORK/NAME/bin/mmm-det-driver
  local name=$1 compiler=$2 flags=$3 extra=$4 dir=$work/$1
  local compiler_args=(-DCMAKE_CXX_COMPILER="$compiler")
  [[ $compiler == toolchain:* ]] && compiler_args=(-DCMAKE_TOOLCHAIN_FILE="${compiler#toolchain:}")
  cmake -S "$repo/tests/determinism/matrix" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE= \
    "${compiler_args[@]}" -DCMAKE_CXX_FLAGS="$flags" -DMMM_DET_EXTRA_FLAGS="$extra" \
    >"$log/$name-configure.txt" 2>&1 || return 1
  cmake --build "$dir" -j "$jobs" --target mmm-det-driver >"$log/$name-build.txt" 2>&1 || return 1
}

# Runs the driver on every dump; the cell is "pass TIME", "FAIL TIME" (some scene differs from
# its reference) or "ERROR" (crash, unreadable dump, missing lines).
declare -A cell
failed_scenes=()
run_leg() {  # name runner driver dumps threads [isa]
  local name=$1 runner=$2 driver=$3 dumps=$4 t=$5 isa=${6:-} out=$log/${1//\//-}-threads$5.txt start rc lines
  start=$(now)
  # shellcheck disable=SC2086
  MMM_MAX_ISA=$isa $runner "$driver" --threads "$t" "$dumps"/*.mmmdump >"$out" 2>"$out.stderr"
  rc=$?
  local elapsed; elapsed=$(seconds_since "$start")
  lines=$(grep -c -E ' (same|DIFFERS\(.*\)|no-reference)$' "$out")
  if [ "$lines" != "$dump_count" ] || [ $rc -gt 1 ]; then
    cell[$name,$t]="ERROR(rc=$rc)"
    failed_scenes+=("$name threads=$t: driver exit $rc, $lines of $dump_count scenes: $(head -c 300 "$out.stderr")")
  elif [ $rc = 1 ] || grep -q ' no-reference$' "$out"; then
    cell[$name,$t]="FAIL ${elapsed}s"
    while read -r scene verdict; do failed_scenes+=("$name threads=$t: $scene $verdict"); done \
      < <(awk '$NF != "same" { print $1, $NF }' "$out")
  else
    cell[$name,$t]="pass ${elapsed}s"
  fi
}

echo "== reference: release build, threads 1"
run_leg reference "" "$reference_driver" "$full_dumps" 1
[[ ${cell[reference,1]} == pass* ]] || {
  printf '%s\n' "${failed_scenes[@]}" >&2
  die "the release build does not reproduce its own dumps: the dump misses something (see $log)"
}
cp "$log/reference-threads1.txt" "$work/reference-hashes.txt"

if [ -n "$only" ]; then
  selected=()
  for leg in "${legs[@]}"; do [[ $only == *" ${leg%%|*} "* ]] && selected+=("$leg"); done
  legs=("${selected[@]}")
  [ ${#legs[@]} -gt 0 ] || die "--only names no leg"
fi

declare -A build_time
rows=()  # "leg|row name" per line of the table: a leg once per instruction set it ran with
for leg in "${legs[@]}"; do
  IFS='|' read -r name compiler flags extra runner dumps <<<"$leg"
  echo "== $name: building"
  start=$(now)
  if ! build_leg "$name" "$compiler" "$flags" "$extra"; then
    build_time[$name]="FAILED"
    failed_scenes+=("$name: build failed, see $log/$name-build.txt")
    for t in "${threads[@]}"; do cell[$name,$t]="-"; done
    rows+=("$name|$name")
    continue
  fi
  build_time[$name]="$(seconds_since "$start")s"
  driver=$work/$name/bin/mmm-det-driver
  # shellcheck disable=SC2086
  read -r -a isas < <($runner "$driver" --isas)
  if [ ${#isas[@]} -eq 0 ]; then
    failed_scenes+=("$name: mmm-det-driver --isas printed nothing")
    for t in "${threads[@]}"; do cell[$name,$t]="-"; done
    rows+=("$name|$name")
    continue
  fi
  for isa in "${isas[@]}"; do
    row="$name/$isa"
    rows+=("$name|$row")
    for t in "${threads[@]}"; do
      echo "   $name: running with $t thread(s), $isa kernels"
      run_leg "$row" "$runner" "$driver" "$dumps" "$t" "$isa"
    done
  done
done

# ---- 4. the table --------------------------------------------------------------------------
echo
echo "determinism matrix: $dump_count scenes (reference: $(wc -l <"$work/reference-hashes.txt") from the release build, ${cell[reference,1]})"
printf '%-28s %-9s' "configuration/kernels" "build"
for t in "${threads[@]}"; do printf ' %-16s' "$t thread(s)"; done
echo
for r in "${rows[@]}"; do
  IFS='|' read -r name row <<<"$r"
  printf '%-28s %-9s' "$row" "${build_time[$name]}"
  for t in "${threads[@]}"; do printf ' %-16s' "${cell[$row,$t]}"; done
  echo
done
if [ "$break_with_fma" = 1 ]; then
  # The twin must pass; then every scene the FMA build changed, once, with the union of the
  # buffers that changed over the thread counts. The last line is what CTest looks for.
  if printf '%s\n' "${failed_scenes[@]}" | grep -q '^gcc-O3-native/'; then
    echo; printf '  %s\n' "${failed_scenes[@]}" | grep '^  gcc-O3-native/'
    echo "FMA build: no verdict, its twin without FMA already differs"
    exit 1
  fi
  echo
  echo "scenes the FMA build changed (buffers over all thread counts):"
  printf '%s\n' "${failed_scenes[@]}" | awk '
    $1 ~ /^gcc-O3-native-fma\// && $4 ~ /^DIFFERS/ {
      scene = $3; list = $4; gsub(/DIFFERS\(|\)/, "", list)
      n = split(list, parts, ","); for (i = 1; i <= n; ++i) seen[scene, parts[i]] = 1
      scenes[scene] = 1
    }
    END {
      for (scene in scenes) {
        line = ""
        split("rgba8 color depth morph sweep", order, " ")
        for (i = 1; i <= 5; ++i) if (seen[scene, order[i]]) line = line (line == "" ? "" : ",") order[i]
        print "  " scene " " line
      }
    }' | sort
  changed=$(printf '%s\n' "${failed_scenes[@]}" | awk '$1 ~ /^gcc-O3-native-fma\// && $4 ~ /^DIFFERS/ { print $3 }' | sort -u | wc -l)
  others=$(printf '%s\n' "${failed_scenes[@]}" | grep -vc 'DIFFERS')
  [ "$others" -gt 0 ] && { echo; printf '  %s\n' "${failed_scenes[@]}" | grep -v DIFFERS; }
  echo
  echo "FMA build: $changed of $dump_count scenes changed"
  [ "$changed" -gt 0 ] && [ "$others" -eq 0 ] && exit 0
  exit 1
fi
if [ ${#failed_scenes[@]} -gt 0 ]; then
  echo
  echo "differences and failures:"
  printf '  %s\n' "${failed_scenes[@]}"
fi
[ ${#failed_scenes[@]} -eq 0 ] && exit 0
exit 1
