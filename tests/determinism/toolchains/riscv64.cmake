# 64-bit RISC-V with Debian's g++-riscv64-linux-gnu, run under qemu-riscv64. Debian 12 has no
# riscv64 libpng or zlib, so this leg replays dumps only (docs/determinism.md).
set(MMM_CROSS_TRIPLE riscv64-linux-gnu)
set(MMM_CROSS_DEB_ARCH riscv64)
set(CMAKE_SYSTEM_PROCESSOR riscv64)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-riscv64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)
