# The common part of the determinism matrix's Linux cross legs: Debian's cross g++ for
# MMM_CROSS_TRIPLE, linked statically so qemu-user runs the programs without a target sysroot.
# The leg's file sets MMM_CROSS_TRIPLE, MMM_CROSS_DEB_ARCH (Debian's name for the architecture,
# whose libpng and zlib tools/install-deps.sh unpacks under MMM_CROSS_ROOT, default
# /opt/mmm-cross), CMAKE_SYSTEM_PROCESSOR and CMAKE_CROSSCOMPILING_EMULATOR, then includes this.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${MMM_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${MMM_CROSS_TRIPLE}-g++)
set(mmm_cross_root /opt/mmm-cross)
if(DEFINED ENV{MMM_CROSS_ROOT})
  set(mmm_cross_root $ENV{MMM_CROSS_ROOT})
endif()
set(CMAKE_FIND_ROOT_PATH /usr/${MMM_CROSS_TRIPLE} ${mmm_cross_root}/${MMM_CROSS_DEB_ARCH})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_EXE_LINKER_FLAGS_INIT -static)
