# One interface target carries the warning and floating-point flags every mmm target uses.
#
# Determinism: the reference paths must produce the same float bits on every compiler and CPU.
# -ffp-contract=off forbids fusing a*b+c into an FMA (GCC contracts by default on AArch64 and
# with -march=native on x86-64); fast-math is never enabled; -fno-math-errno keeps sqrt inline
# but does not change any result.
add_library(mmm_build_flags INTERFACE)
add_library(mmm::build_flags ALIAS mmm_build_flags)
target_compile_options(mmm_build_flags INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<BUILD_INTERFACE:-ffp-contract=off -fno-fast-math>
  $<$<BOOL:${MMM_WARNINGS_AS_ERRORS}>:$<BUILD_INTERFACE:-Werror>>)
if(MMM_SANITIZE)
  target_compile_options(mmm_build_flags INTERFACE
    $<BUILD_INTERFACE:-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined>)
  target_link_options(mmm_build_flags INTERFACE
    $<BUILD_INTERFACE:-fsanitize=address,undefined>)
endif()
install(TARGETS mmm_build_flags EXPORT mmmTargets)
