# s390x (IBM Z, big-endian) with Debian's g++-s390x-linux-gnu, run under qemu-s390x.
set(MMM_CROSS_TRIPLE s390x-linux-gnu)
set(MMM_CROSS_DEB_ARCH s390x)
set(CMAKE_SYSTEM_PROCESSOR s390x)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-s390x)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
