# 32-bit x86 with Debian's g++-i686-linux-gnu, run under qemu-i386. The compiler's default
# floating point is x87, whose 80-bit intermediates break the pixel contract: the matrix passes
# -msse2 -mfpmath=sse for the leg that must hold, and nothing for the x87 leg that must fail.
set(MMM_CROSS_TRIPLE i686-linux-gnu)
set(MMM_CROSS_DEB_ARCH i386)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-i386)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
