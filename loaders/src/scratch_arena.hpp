#pragma once
// Internal: one parse's scratch memory, in huge pages where the system gives them.
//
// Why: a parse of a big OBJ builds a few megabytes of intermediate tables (the raw v / vt / vn
// lists, the unified-vertex table, the normal sums) and frees them when it returns. Fresh memory
// costs a page fault per 4 KiB page on first touch; on the VMs we measure on, that is about
// 11 us a page (mmap + touch of 64 MiB), so for pizza.obj's 3 MB of tables the faults cost more
// than the parse itself. One 2 MiB transparent huge page costs one fault, about 115 us, for 512
// small pages' worth (measured the same way). So the tables of a big parse are carved out of one
// mapping that asks for huge pages (madvise MADV_HUGEPAGE: Debian's default THP mode is
// "madvise"), and the whole mapping is returned at the end. Where huge pages are not available
// the mapping still works, with small pages, as malloc would.
//
// The arena only bump-allocates. A vector that outgrows its reserve gets a new block (from the
// arena while it has room, then from the normal heap) and its old block is simply abandoned,
// so the arena never holds more than the reserve guesses plus that growth. Nothing here changes
// any result: it decides only where bytes live.
#include <cstddef>
#include <memory>
#include <vector>

namespace mmm::loaders::detail {

class ScratchArena {
public:
    ScratchArena() = default;
    ScratchArena(const ScratchArena&) = delete;
    ScratchArena& operator=(const ScratchArena&) = delete;
    ~ScratchArena() { release(); }

    /// Below this many bytes of tables the heap is cheaper than a mapping of its own.
    static constexpr std::size_t k_min_bytes = std::size_t{1} << 20;

    /// Maps about `bytes` (rounded up to whole 2 MiB pages) when at least k_min_bytes; else, or
    /// when the mapping fails, the arena stays empty and every allocation goes to the heap.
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
    /// False where map() never maps (off Linux, or under AddressSanitizer, which should see the
    /// bounds of every table).
    static bool available();

private:
    void release();
    std::byte* base_ = nullptr;     // 2 MiB aligned
    std::size_t size_ = 0;
    std::size_t used_ = 0;
    std::byte* mapping_ = nullptr;  // what mmap returned (base_ rounded down), for munmap
    std::size_t mapping_size_ = 0;
};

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

}  // namespace mmm::loaders::detail
