// The frame's large blocks (pipeline.hpp, allocate_frame_block): aligned to a huge page and
// advised to be backed by huge pages where the system has them.
#include <cstdlib>
#include <new>

#include "pipeline.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mmm::raster::detail {

namespace {

constexpr std::size_t k_huge_page = std::size_t{2} << 20;  // x86-64 and AArch64 (4 KiB granule)
/// Below this a block stays on malloc's small pages: a huge page for a few hundred KiB would
/// only add memory.
constexpr std::size_t k_huge_block_min = 2 * k_huge_page;

}  // namespace

void* allocate_frame_block(std::size_t bytes)
{
    if (bytes < k_huge_block_min) {
        void* block = std::malloc(bytes == 0 ? 1 : bytes);
        if (block == nullptr) throw std::bad_alloc();
        return block;
    }
    const std::size_t rounded = (bytes + k_huge_page - 1) & ~(k_huge_page - 1);
    void* block = std::aligned_alloc(k_huge_page, rounded);
    if (block == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // A hint for the pages not touched yet; it fails harmlessly where THP is off.
    (void)madvise(block, rounded, MADV_HUGEPAGE);
#endif
    return block;
}

void release_frame_block(void* block) noexcept
{
    std::free(block);
}

}  // namespace mmm::raster::detail
