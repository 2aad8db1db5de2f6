#pragma once
// Big arrays in huge pages: the 2 MiB pages of Linux's transparent huge pages, where the system
// has them.
//
// Why: on the virtual machines mmm is measured on, the first touch of each small page costs more
// than computing what goes into it (a fault, and the hypervisor's own); a fresh huge page costs
// about what zeroing it does. A big array of small pages is most of
// the time of whatever fills it. These helpers never change a value: they only choose sizes,
// alignments and hints. Used by the loaders for the meshes they build and by the scene for the
// frames it morphs (raster and morph, which depend on nothing of mmm's, keep blocks of their
// own).
#include <algorithm>
#include <cstddef>

namespace mmm::core {

/// A huge page: the PMD size of x86-64 and AArch64 (4 KiB granule).
inline constexpr std::size_t k_huge_page_bytes = std::size_t{2} << 20;

/// True where the helpers below do anything (Linux with MADV_HUGEPAGE, not under
/// AddressSanitizer, which must see each block's bounds): elsewhere they only allocate.
bool huge_pages_available();

/// Hands the whole small pages inside [p, p + bytes) back to the system (MADV_DONTNEED): they
/// read as zeros if touched again. For memory that is never read again; nothing where
/// huge_pages_available() is false.
void discard_pages(const void* p, std::size_t bytes);

/// Marks the whole 2 MiB pages inside [p, p + bytes) for huge pages (MADV_HUGEPAGE), so that
/// filling a big array that was just reserved costs one fault per 2 MiB instead of one per
/// 4 KiB. A 2 MiB boundary that lies in the same 4 KiB page as p, or as the range's end, counts
/// as inside it: that page, hence the mapping up to the boundary, is the block's (see
/// huge_page_block_bytes). Only a hint: no effect on the bytes, on pages already mapped, where
/// huge pages are off, or under AddressSanitizer.
void advise_huge_pages(const void* p, std::size_t bytes);

/// advise_huge_pages for the capacity of `v` (call it right after reserve).
template <class Vector>
void advise_huge_pages(const Vector& v) {
    advise_huge_pages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

/// `bytes` (a multiple of `align`, a power of two of at least the page size) of fresh memory at
/// a multiple of `align`, mapped on its own where the system maps memory (else from
/// aligned_alloc); nullptr when it is not there. Released with unmap_aligned.
void* map_aligned(std::size_t bytes, std::size_t align);
void unmap_aligned(void* p, std::size_t bytes);

/// The size to allocate for at least `bytes` so that a big block fills its mapping exactly:
/// whole 2 MiB pages. glibc's malloc maps a block of B bytes (above its mmap threshold) as
/// B + 32 bytes rounded up to whole pages, and Linux (since 6.7) places a mapping of whole 2 MiB
/// pages at a 2 MiB boundary, so all of it, its first and last bytes included, can take huge
/// pages instead of up to 2 x 511 small ones at its ends, each a fault of its own. Elsewhere
/// (older kernels, other allocators) only a little more capacity, never touched, and the huge
/// pages inside the block as before. Blocks under 2 MiB: `bytes`.
std::size_t huge_page_block_bytes(std::size_t bytes);

/// v.reserve(n) rounded up by huge_page_block_bytes, and advise_huge_pages for all of it.
template <class Vector>
void reserve_in_huge_pages(Vector& v, std::size_t n) {
    using T = typename Vector::value_type;
    if (n > v.max_size()) return v.reserve(n);  // the vector's own length_error
    v.reserve(std::max(n, huge_page_block_bytes(n * sizeof(T)) / sizeof(T)));
    advise_huge_pages(v);
}

}  // namespace mmm::core
