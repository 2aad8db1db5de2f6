# The compiler matrix (tools/compilers.sh): Clang 16 with libstdc++ and Clang 14 with libc++,
# each built with warnings as errors in its preset's folder (build/clang16, build/clang-libcxx
# of the source tree, so a rerun is incremental) and checked. Clang 14 with libstdc++ is CI's
# (.ci/run). Off by default: the two builds take much longer than the rest of CTest
# (`-DMMM_COMPILERS_TEST=ON`, then `ctest -L compilers`).
option(MMM_COMPILERS_TEST "Add the compilers.matrix test (builds the clang16 and clang-libcxx presets)" OFF)
if(MMM_COMPILERS_TEST)
  add_test(NAME compilers.matrix COMMAND bash ${PROJECT_SOURCE_DIR}/tools/compilers.sh clang16 clang-libcxx)
  set_tests_properties(compilers.matrix PROPERTIES LABELS compilers TIMEOUT 7200 RUN_SERIAL ON)
endif()
