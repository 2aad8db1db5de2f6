#pragma once
// Whether the assimp reader process runs under its address-space cap in this build. A sanitizer
// build's reader runs without it (AddressSanitizer's shadow memory is terabytes of address
// space), so the tests whose files need the cap to fail cleanly skip them there.
#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define MMM_READER_UNCAPPED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MMM_READER_UNCAPPED 1
#endif
#endif

namespace mmm::test {
#ifdef MMM_READER_UNCAPPED
inline constexpr bool k_reader_memory_capped = false;
#else
inline constexpr bool k_reader_memory_capped = true;
#endif
}  // namespace mmm::test

/// Skips the test in a build whose reader has no memory cap.
#define MMM_SKIP_WITHOUT_MEMORY_CAP() \
    if (!::mmm::test::k_reader_memory_capped) GTEST_SKIP() << "the reader has no address-space cap under AddressSanitizer"
