// The scratch arena's block (see scratch_arena.hpp for why).
#include "io/scratch_arena.hpp"

#include <cstdint>

namespace mmm::loaders::detail {

void ScratchArena::map(std::size_t bytes) {
    release();
    // Under AddressSanitizer (and off Linux) the heap serves everything, so ASan still sees every
    // table's bounds.
    if (!available()) return;
    if (bytes < k_min_bytes || std::uint64_t{bytes} > (std::uint64_t{1} << 40)) return;  // the caps are sizes of tables, not of input
    const std::size_t size = (bytes + core::k_huge_page_bytes - 1) & ~(core::k_huge_page_bytes - 1);
    // A mapping of its own at a 2 MiB boundary (the kernel can only use a huge page for an
    // aligned 2 MiB range), not a malloc block: freeing a big block raises malloc's mmap
    // threshold to its size, and the output arrays of the next parse would then come from the
    // heap, at no 2 MiB boundary, in small pages (huge_page_block_bytes).
    base_ = static_cast<std::byte*>(map_aligned(size, core::k_huge_page_bytes));
    if (base_ == nullptr) return;
    size_ = size;
    used_ = 0;
    // A hint for the pages not mapped yet: fault them in as huge pages. Without THP the call
    // fails and small pages serve as well.
    advise_huge_pages(base_, size_);
}

void ScratchArena::discard(const void* p, std::size_t bytes) {
    if (owns(p)) core::discard_pages(p, bytes);
}

bool ScratchArena::available() { return core::huge_pages_available(); }

void ScratchArena::release() {
    unmap_aligned(base_, size_);
    base_ = nullptr;
    size_ = used_ = 0;
}

}  // namespace mmm::loaders::detail
