# 64-bit POWER, little-endian, with Debian's g++-powerpc64le-linux-gnu, run under qemu-ppc64le.
set(MMM_CROSS_TRIPLE powerpc64le-linux-gnu)
set(MMM_CROSS_DEB_ARCH ppc64el)
set(CMAKE_SYSTEM_PROCESSOR ppc64le)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-ppc64le)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
