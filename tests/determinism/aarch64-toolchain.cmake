# 64-bit ARM with Debian's g++-aarch64-linux-gnu, run under qemu-aarch64.
set(MMM_CROSS_TRIPLE aarch64-linux-gnu)
set(MMM_CROSS_DEB_ARCH arm64)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/toolchains/linux-cross.cmake)
