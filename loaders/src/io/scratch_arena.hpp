#pragma once
// Internal: one parse's scratch memory, in huge pages where the system gives them.
//
// Why: a parse of a big OBJ builds a few megabytes of intermediate tables (the raw v / vt / vn
// lists, the unified-vertex table, the normal sums) and frees them when it returns. Fresh memory
// costs a page fault per 4 KiB page on first touch, and on the virtual machines mmm is measured
// on those faults cost more than the parse of the tables itself; one 2 MiB transparent huge page
// costs one fault for 512 small pages' worth. So the tables of a big parse are carved out of one
// mapping of whole 2 MiB pages at a 2 MiB boundary, marked for huge pages (madvise
// MADV_HUGEPAGE; Debian's default THP mode is "madvise"). Where huge pages are not available the
// mapping still works, with small pages, as plain vectors would. The arena is not a malloc block:
// malloc would hand a long-running process memory that is already mapped (no faults, no zeroing),
// but freeing a big block raises malloc's mmap threshold to the block's size, so that every big
// array after it comes from the heap at no 2 MiB boundary, in small pages at its ends
// (huge_page_block_bytes), which on those machines costs far more than the kernel's zeroing of a
// fresh huge page. The faults per parse are measured by bench_loaders
// (tools/bench/loaders-results.md).

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "mmm/core/huge_pages.hpp"

namespace mmm::loaders::detail {

class ScratchArena {
public:
    ScratchArena() = default;
    ScratchArena(const ScratchArena&) = delete;
    ScratchArena& operator=(const ScratchArena&) = delete;
    ~ScratchArena() { release(); }

    /// Below this many bytes of tables plain vectors are as good.
    static constexpr std::size_t k_min_bytes = std::size_t{1} << 20;

    /// Takes about `bytes` (rounded up to whole 2 MiB pages) when at least k_min_bytes; else, or
    /// when malloc fails, the arena stays empty and every allocation goes to the heap.
    void map(std::size_t bytes);

    /// `bytes` aligned to `align` from the arena, or nullptr when it has no room.
    void* allocate(std::size_t bytes, std::size_t align) {
        const std::size_t begin = (used_ + align - 1) & ~(align - 1);
        if (base_ == nullptr || begin > size_ || bytes > size_ - begin) return nullptr;
        used_ = begin + bytes;
        return base_ + begin;
    }
    bool owns(const void* p) const {
        const auto* b = static_cast<const std::byte*>(p);
        return base_ != nullptr && b >= base_ && b < base_ + size_;
    }
    std::size_t size() const { return size_; }
    /// Hands the whole pages inside [p, p + bytes), which must lie in the arena and never be read
    /// again, back to the system (MADV_DONTNEED), so that a table that is done no longer counts
    /// in the peak while the output is built. Only the pages go: the arena never hands the range
    /// out again. Nothing happens for memory the arena does not own.
    void discard(const void* p, std::size_t bytes);
    /// False where map() never maps (off Linux, or under AddressSanitizer, which should see the
    /// bounds of every table).
    static bool available();

private:
    void release();
    std::byte* base_ = nullptr;  // 2 MiB aligned (map_aligned)
    std::size_t size_ = 0;
    std::size_t used_ = 0;
};

using core::advise_huge_pages;
using core::map_aligned;
using core::reserve_in_huge_pages;
using core::unmap_aligned;

/// A std::allocator that takes from a ScratchArena first. Allocators of the same arena are
/// equal, so vectors of one builder can swap and move.
template <class T>
struct ArenaAllocator {
    using value_type = T;
    ScratchArena* arena = nullptr;

    ArenaAllocator() = default;
    explicit ArenaAllocator(ScratchArena* a) : arena(a) {}
    template <class U>
    ArenaAllocator(const ArenaAllocator<U>& other) : arena(other.arena) {}  // NOLINT: rebinding is implicit

    T* allocate(std::size_t n) {
        if (arena != nullptr && n <= static_cast<std::size_t>(-1) / sizeof(T)) {
            if (void* p = arena->allocate(n * sizeof(T), alignof(T))) return static_cast<T*>(p);
        }
        return std::allocator<T>().allocate(n);
    }
    void deallocate(T* p, std::size_t n) {
        if (arena != nullptr && arena->owns(p)) return;  // returned with the whole arena
        std::allocator<T>().deallocate(p, n);
    }
    template <class U>
    bool operator==(const ArenaAllocator<U>& other) const {
        return arena == other.arena;
    }
};

template <class T>
using ScratchVector = std::vector<T, ArenaAllocator<T>>;

/// Empties `v` and gives its memory back at once: the arena's pages (ScratchArena::discard) or
/// the heap block. For a table that is not read again while the rest of the parse goes on.
template <class T>
void release(ScratchVector<T>& v) {
    if (v.get_allocator().arena != nullptr) v.get_allocator().arena->discard(v.data(), v.capacity() * sizeof(T));
    ScratchVector<T>(v.get_allocator()).swap(v);
}

}  // namespace mmm::loaders::detail
