#!/usr/bin/env bash
# The compiler matrix: builds mmm with each compiler and standard library it supports, warnings as
# errors, and checks what each build made. GCC 12, the reference, is CI's own build (.ci/run).
#
#   tools/compilers.sh [options] [CONFIG...]
#
#   CONFIG        clang         Clang 14 + libstdc++: the whole tree, then the tests CI runs
#                               for it (ctest -LE "determinism|conformance")
#                 clang16       Clang 16 + libstdc++: the same
#                 clang-libcxx  Clang 14 + libc++: the libraries, mmm, mmm-view and the Python
#                               module (no EXR, OpenImageIO module, tests, benchmarks: README,
#                               "Compilers"); checked by running them: no libstdc++ mapped,
#                               `mmm golden check` on every scene without an EXR reference
#                               (exact; only scenes with JPEG textures, which need the
#                               module, may be refused), a render through the Python module
#                 (default: all three)
#   --jobs N      parallel compile jobs (default: CMake's)
#   --no-tests    build only (every configuration), run nothing
#
# Each configuration is the CMake preset of its name, built in build/CONFIG (incremental on a
# rerun). Prints a table: configuration, compiler, result, build and check seconds.
# Exit code: 0 every configuration built and passed its checks, 1 one did not, 2 usage.
set -uo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=()
run_checks=1
configs=()

usage() { sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=(-j "$2"); shift ;;
    --no-tests) run_checks=0 ;;
    -h|--help) usage ;;
    clang|clang16|clang-libcxx) configs+=("$1") ;;
    *) echo "compilers: unknown argument $1" >&2; usage ;;
  esac
  shift
done
[ ${#configs[@]} -gt 0 ] || configs=(clang clang16 clang-libcxx)
cd "$repo" || exit 2
log_dir=$repo/build/compilers-logs
mkdir -p "$log_dir"

# The tests of a libstdc++ Clang build: all but the determinism matrix (which builds its own
# legs, a Clang one among them) and the Mesa cross-check (it checks the pipeline against OSMesa,
# not the compiler, and is the slowest suite after the matrix).
ctest_exclude="determinism|conformance"

# The checks of the libc++ build, which has no tests: its programs must run on libc++ alone
# and draw the golden scenes bit for bit.
check_libcxx() {
  local bin=$1/bin work
  work=$(mktemp -d) || return 1
  trap 'rm -rf "$work"' RETURN
  "$bin/mmm" --version || return 1
  local program libraries
  for program in "$bin/mmm" "$bin/mmm-view" "$1"/python/mmm/_mmm*.so; do
    libraries=$(ldd "$program") || return 1
    if ! grep -q 'libc++\.so' <<<"$libraries"; then echo "compilers: $program is not linked to libc++"; return 1; fi
    if grep -q 'libstdc++' <<<"$libraries"; then echo "compilers: $program maps libstdc++"; return 1; fi
    echo "libc++: $program maps libc++, not libstdc++"
  done
  local scenes=()
  for scene in golden/*/scene.json; do
    scene=${scene%/scene.json}
    [ -e "$scene/expected.exr" ] || scenes+=("${scene#golden/}")
  done
  # Exit 1 is "some scene failed": allowed only for scenes whose textures need the module
  # (JPEG), which this build refuses with format-unavailable; any other failure is a failure.
  local golden status=0
  golden=$(cd "$work" && "$bin/mmm" golden check --golden-dir "$repo/golden" "${scenes[@]}" 2>&1) || status=$?
  printf '%s\n' "$golden"
  local other_failures
  other_failures=$(grep ' FAIL ' <<<"$golden" | grep -v '\[format-unavailable\]')
  if [ $status -gt 1 ] || [ -n "$other_failures" ]; then return 1; fi
  echo "golden: $(grep -c ' ok$' <<<"$golden") scenes drawn bit for bit," \
       "$(grep -c ' FAIL ' <<<"$golden") refused for want of the OpenImageIO module"
  # Without OpenEXR an EXR output is refused, saying why, and nothing is written.
  local exr_error
  if exr_error=$("$bin/mmm" render --scene "$repo/golden/cube_t050/scene.json" -o "$work/out.exr" 2>&1) ||
     ! grep -q 'built without OpenEXR' <<<"$exr_error" || [ -e "$work/out.exr" ]; then
    echo "compilers: an EXR output was not refused as it should be: $exr_error"; return 1
  fi
  echo "exr: $exr_error"
  local python
  python=$(sed -n 's/^_Python_EXECUTABLE:INTERNAL=//p' "$1/CMakeCache.txt")  # the one the module is built for
  PYTHONPATH=$1/python "${python:-python3}" -c "
import mmm, numpy, sys
scene = sys.argv[1] + '/golden/cube_t050/'
same = numpy.array_equal(mmm.render(scene + 'scene.json'), mmm.read_image(scene + 'expected.png'))
print('python: cube_t050', 'matches its reference' if same else 'DIFFERS from its reference')
sys.exit(0 if same else 1)
" "$repo" || return 1
}

results=()
failed=0
for config in "${configs[@]}"; do
  build_dir=$repo/build/$config
  log=$log_dir/$config.log
  echo "compilers: $config (log: $log)"
  start=$(date +%s)
  status=built
  if ! { cmake --preset "$config" -DMMM_WARNINGS_AS_ERRORS=ON &&
         cmake --build --preset "$config" "${jobs[@]}"; } >"$log" 2>&1; then
    status="BUILD FAILED"
  fi
  built=$(date +%s)
  if [ "$status" = built ] && [ $run_checks = 1 ]; then
    if [ "$config" = clang-libcxx ]; then
      check_libcxx "$build_dir" >>"$log" 2>&1 && status=passed || status="CHECK FAILED"
    else
      ctest --preset "$config" -LE "$ctest_exclude" >>"$log" 2>&1 && status=passed || status="TESTS FAILED"
    fi
  fi
  done_at=$(date +%s)
  compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build_dir/CMakeCache.txt" 2>/dev/null)
  version=$("${compiler:-false}" --version 2>/dev/null | head -1)
  case $status in built|passed) ;; *) failed=1; tail -30 "$log" ;; esac
  results+=("$(printf '%-13s %-40s %-13s %6s %6s' "$config" "${version:-?}" "$status" \
    $((built - start)) $((done_at - built)))")
done

printf '\n%-13s %-40s %-13s %6s %6s\n' configuration compiler result build check
printf '%s\n' "${results[@]}"
exit $failed
