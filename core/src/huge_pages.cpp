// Big arrays in huge pages (huge_pages.hpp).
#include "mmm/core/huge_pages.hpp"

#include <cstdint>
#include <cstdlib>

// Under AddressSanitizer the heap serves everything, so ASan still sees every block's bounds.
#if defined(__SANITIZE_ADDRESS__)
#define MMM_HUGE_PAGES 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MMM_HUGE_PAGES 0
#endif
#endif
#if !defined(MMM_HUGE_PAGES) && defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#if defined(MADV_HUGEPAGE)
#define MMM_HUGE_PAGES 1
#endif
#endif
#if !defined(MMM_HUGE_PAGES)
#define MMM_HUGE_PAGES 0
#endif

namespace mmm::core {

#if MMM_HUGE_PAGES
namespace {
constexpr std::size_t k_huge_page = k_huge_page_bytes;
}
#endif

bool huge_pages_available() { return MMM_HUGE_PAGES != 0; }

void discard_pages(const void* p, std::size_t bytes) {
#if MMM_HUGE_PAGES
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
    if (p == nullptr || end <= begin) return;
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
#else
    (void)p, (void)bytes;
#endif
}

void advise_huge_pages(const void* p, std::size_t bytes) {
#if MMM_HUGE_PAGES
    constexpr std::uintptr_t k_small_page = 4096;
    const auto first = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t last = first + bytes;
    const std::uintptr_t below = first & ~(k_huge_page - 1);
    const std::uintptr_t above = (last + k_huge_page - 1) & ~(k_huge_page - 1);
    // The boundaries within the block's first and last pages, else the ones inside it.
    const std::uintptr_t begin = first - below < k_small_page ? below : below + k_huge_page;
    const std::uintptr_t end = above - last < k_small_page ? above : above - k_huge_page;
    if (p == nullptr || end <= begin) return;
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    // malloc wrote its header into the page before p, so that 2 MiB page already holds a small
    // page and would stay small: MADV_COLLAPSE (Linux 6.1) makes it one huge page now, the
    // header copied. Where the call is unknown, only that first 2 MiB stays small.
    constexpr int k_collapse = 25;  // MADV_COLLAPSE
    if (begin < first && end - begin >= k_huge_page) madvise(reinterpret_cast<void*>(begin), k_huge_page, k_collapse);
#else
    (void)p, (void)bytes;
#endif
}

void* map_aligned(std::size_t bytes, std::size_t align) {
#if MMM_HUGE_PAGES
    // Mapped with `align` bytes to spare, then the unaligned ends are unmapped.
    if (std::uint64_t{bytes} > (std::uint64_t{1} << 40)) return nullptr;
    void* mapped = mmap(nullptr, bytes + align, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED) return nullptr;
    const auto first = reinterpret_cast<std::uintptr_t>(mapped);
    const std::uintptr_t begin = (first + align - 1) & ~(align - 1);
    if (begin > first) munmap(mapped, begin - first);
    if (const std::size_t after = first + align - begin; after > 0) munmap(reinterpret_cast<void*>(begin + bytes), after);
    return reinterpret_cast<void*>(begin);
#else
    return std::aligned_alloc(align, bytes);
#endif
}

void unmap_aligned(void* p, std::size_t bytes) {
    if (p == nullptr) return;
#if MMM_HUGE_PAGES
    munmap(p, bytes);
#else
    (void)bytes;
    std::free(p);
#endif
}

std::size_t huge_page_block_bytes(std::size_t bytes) {
#if MMM_HUGE_PAGES
    constexpr std::size_t k_malloc_overhead = 32;  // glibc: the block's header, rounded
    if (bytes < k_huge_page || std::uint64_t{bytes} > (std::uint64_t{1} << 40)) return bytes;
    const std::size_t pages = (bytes + k_malloc_overhead + k_huge_page - 1) / k_huge_page;
    return pages * k_huge_page - k_malloc_overhead;
#else
    return bytes;
#endif
}

}  // namespace mmm::core
