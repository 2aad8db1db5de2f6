// The scratch arena's mapping (see scratch_arena.hpp for why).
#include "scratch_arena.hpp"

#include <cstdint>

// Under AddressSanitizer the heap serves everything, so ASan still sees every table's bounds.
#if defined(__SANITIZE_ADDRESS__)
#define MMM_SCRATCH_ARENA 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MMM_SCRATCH_ARENA 0
#endif
#endif
#if !defined(MMM_SCRATCH_ARENA) && defined(__linux__)
#include <sys/mman.h>
#if defined(MADV_HUGEPAGE)
#define MMM_SCRATCH_ARENA 1
#endif
#endif
#if !defined(MMM_SCRATCH_ARENA)
#define MMM_SCRATCH_ARENA 0
#endif

namespace mmm::loaders::detail {

namespace {
constexpr std::size_t k_huge_page = std::size_t{2} << 20;  // x86-64 and AArch64 (4 KiB granule) PMD size
}

void ScratchArena::map(std::size_t bytes) {
    release();
#if MMM_SCRATCH_ARENA
    if (bytes < k_min_bytes || bytes > (std::size_t{1} << 40)) return;  // the caps are sizes of tables, not of input
    const std::size_t size = (bytes + k_huge_page - 1) & ~(k_huge_page - 1);
    // One huge page of slack, so a 2 MiB aligned range of `size` bytes lies inside the mapping:
    // the kernel can only use a huge page for an aligned 2 MiB range.
    const std::size_t mapping_size = size + k_huge_page;
    void* p = mmap(nullptr, mapping_size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) return;
    mapping_ = static_cast<std::byte*>(p);
    mapping_size_ = mapping_size;
    const auto address = reinterpret_cast<std::uintptr_t>(p);
    base_ = mapping_ + (((address + k_huge_page - 1) & ~(k_huge_page - 1)) - address);
    size_ = size;
    used_ = 0;
    madvise(base_, size_, MADV_HUGEPAGE);  // a hint: without THP the small pages serve as well
#else
    (void)bytes;  // elsewhere the heap serves every allocation
#endif
}

bool ScratchArena::available() { return MMM_SCRATCH_ARENA != 0; }

void ScratchArena::release() {
#if MMM_SCRATCH_ARENA
    if (mapping_ != nullptr) munmap(mapping_, mapping_size_);
#endif
    mapping_ = base_ = nullptr;
    mapping_size_ = size_ = used_ = 0;
}

}  // namespace mmm::loaders::detail
