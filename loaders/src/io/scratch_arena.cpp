// The scratch arena's block (see scratch_arena.hpp for why).
#include "io/scratch_arena.hpp"

#include <cstdint>
#include <cstdlib>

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
#include <unistd.h>
#if defined(MADV_HUGEPAGE)
#define MMM_SCRATCH_ARENA 1
#endif
#endif
#if !defined(MMM_SCRATCH_ARENA)
#define MMM_SCRATCH_ARENA 0
#endif

namespace mmm::loaders::detail {

#if MMM_SCRATCH_ARENA
namespace {
constexpr std::size_t k_huge_page = std::size_t{2} << 20;  // x86-64 and AArch64 (4 KiB granule) PMD size
}
#endif

void ScratchArena::map(std::size_t bytes) {
    release();
#if MMM_SCRATCH_ARENA
    if (bytes < k_min_bytes || std::uint64_t{bytes} > (std::uint64_t{1} << 40)) return;  // the caps are sizes of tables, not of input
    const std::size_t size = (bytes + k_huge_page - 1) & ~(k_huge_page - 1);
    // A mapping of its own at a 2 MiB boundary (the kernel can only use a huge page for an
    // aligned 2 MiB range), not a malloc block: freeing a big block raises malloc's mmap
    // threshold to its size, and the output arrays of the next parse would then come from the
    // heap, at no 2 MiB boundary, in small pages (huge_page_block_bytes).
    base_ = static_cast<std::byte*>(map_aligned(size, k_huge_page));
    if (base_ == nullptr) return;
    size_ = size;
    used_ = 0;
    // A hint for the pages not mapped yet: fault them in as huge pages. Without THP the call
    // fails and small pages serve as well.
    madvise(base_, size_, MADV_HUGEPAGE);
#else
    (void)bytes;  // elsewhere the heap serves every allocation
#endif
}

void ScratchArena::discard(const void* p, std::size_t bytes) {
#if MMM_SCRATCH_ARENA
    if (p == nullptr || !owns(p)) return;
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
    if (end <= begin) return;
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
#else
    (void)p, (void)bytes;
#endif
}

bool ScratchArena::available() { return MMM_SCRATCH_ARENA != 0; }

void ScratchArena::release() {
    unmap_aligned(base_, size_);
    base_ = nullptr;
    size_ = used_ = 0;
}

}  // namespace mmm::loaders::detail
