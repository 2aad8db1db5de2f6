// Big arrays in whole huge pages: sizes and hints only, never a value.
#include "mmm/core/huge_pages.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

namespace mmm::core {
namespace {

constexpr std::size_t k_huge = std::size_t{2} << 20;

TEST(HugePages, BlockBytesFillWholeHugePagesWithMallocsHeader) {
    EXPECT_EQ(huge_page_block_bytes(0), 0u);
    EXPECT_EQ(huge_page_block_bytes(k_huge - 1), k_huge - 1);  // small blocks stay as asked
#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
    // glibc maps B bytes as B + 32 rounded up to pages: k whole 2 MiB pages for B = k 2 MiB - 32.
    EXPECT_EQ(huge_page_block_bytes(k_huge), 2 * k_huge - 32);
    EXPECT_EQ(huge_page_block_bytes(2 * k_huge - 32), 2 * k_huge - 32);
    EXPECT_EQ(huge_page_block_bytes(2 * k_huge - 31), 3 * k_huge - 32);
    EXPECT_EQ(huge_page_block_bytes(6015168), 3 * k_huge - 32);  // the 1M grid's positions
#endif
    for (std::size_t bytes : {std::size_t{1}, k_huge, 3 * k_huge + 5, std::size_t{123456789}})
        EXPECT_GE(huge_page_block_bytes(bytes), bytes);
}

TEST(HugePages, ReservedVectorsHoldWhatIsPutInThem) {
    for (std::size_t n : {std::size_t{0}, std::size_t{10}, std::size_t{700000}, std::size_t{1501264}}) {
        std::vector<std::uint32_t> v{7, 8, 9};
        reserve_in_huge_pages(v, n);
        EXPECT_GE(v.capacity(), n);
        ASSERT_EQ(v.size(), 3u);  // reserving keeps what was there
        EXPECT_EQ(v[2], 9u);
        v.resize(n);
        std::iota(v.begin(), v.end(), 1u);
        for (std::size_t i = 0; i < n; i += 4099) ASSERT_EQ(v[i], i + 1);
        if (n > 0) {
            EXPECT_EQ(v.back(), n);
        }
    }
}

TEST(HugePages, AlignedMappingsAreAlignedWritableAndGiveBack) {
    for (std::size_t pages : {1u, 3u}) {
        auto* p = static_cast<unsigned char*>(map_aligned(pages * k_huge, k_huge));
        ASSERT_NE(p, nullptr);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % k_huge, 0u);
        p[0] = 1;
        p[pages * k_huge - 1] = 2;  // both ends belong to it
        EXPECT_EQ(p[0] + p[pages * k_huge - 1], 3);
        unmap_aligned(p, pages * k_huge);
    }
    unmap_aligned(nullptr, 0);  // nothing to give back
}

TEST(HugePages, AdviceNeverChangesBytes) {
    std::vector<unsigned char> bytes(5 * k_huge + 123);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 7);
    advise_huge_pages(bytes.data() + 1, bytes.size() - 1);
    advise_huge_pages(bytes);
    advise_huge_pages(nullptr, 100);
    for (std::size_t i = 0; i < bytes.size(); i += 997) ASSERT_EQ(bytes[i], static_cast<unsigned char>(i * 7));
}

TEST(HugePages, DiscardedPagesAreTheWholePagesInsideTheRangeOnly) {
    if (!huge_pages_available()) GTEST_SKIP() << "no page hints in this build (ASan or not Linux)";
    constexpr std::size_t k_page = 4096;
    auto* p = static_cast<unsigned char*>(map_aligned(k_huge, k_huge));
    ASSERT_NE(p, nullptr);
    for (std::size_t i = 0; i < 4 * k_page; ++i) p[i] = 7;
    discard_pages(p + 100, 3 * k_page);  // the whole pages inside: [1, 3) of the four
    EXPECT_EQ(p[k_page - 1], 7);
    EXPECT_EQ(p[k_page], 0);
    EXPECT_EQ(p[3 * k_page - 1], 0);
    EXPECT_EQ(p[3 * k_page], 7);
    unmap_aligned(p, k_huge);
}

}  // namespace
}  // namespace mmm::core
