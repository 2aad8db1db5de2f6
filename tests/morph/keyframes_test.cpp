// sample_keys: exact integer arithmetic for integral rates, loop and clamp at the ends.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "test_support.hpp"

namespace mmm::morph {
namespace {

TEST(SampleKeys, TenToSixtyFpsHitsAKeyEverySixthFrameWithTSixths) {
    constexpr std::size_t k_keys = 9;
    for (std::int64_t frame = 0; frame < 6 * 40; ++frame) {
        const KeySample s = sample_keys(frame, k_keys, 10.0, 60.0, EndMode::loop);
        EXPECT_EQ(s.key, static_cast<std::size_t>(frame / 6) % k_keys) << frame;
        EXPECT_EQ(s.next, (s.key + 1) % k_keys) << frame;
        EXPECT_EQ(s.t, static_cast<float>(frame % 6) / 6.0f) << frame;  // one rounding of k/6
        EXPECT_EQ(s.t == 0.0f, frame % 6 == 0) << frame;                // a key exactly, and only there
    }
}

TEST(SampleKeys, LoopWrapsTheLastKeyBackToTheFirstAndNegativeFramesToo) {
    const KeySample end = sample_keys(6 * 8 + 3, 9, 10.0, 60.0, EndMode::loop);
    EXPECT_EQ(end.key, 8u);
    EXPECT_EQ(end.next, 0u);
    EXPECT_EQ(end.t, 0.5f);
    const KeySample wrapped = sample_keys(6 * 9, 9, 10.0, 60.0, EndMode::loop);
    EXPECT_EQ(wrapped.key, 0u);
    EXPECT_EQ(wrapped.t, 0.0f);
    const KeySample before = sample_keys(-1, 9, 10.0, 60.0, EndMode::loop);
    EXPECT_EQ(before.key, 8u);
    EXPECT_EQ(before.next, 0u);
    EXPECT_EQ(before.t, 5.0f / 6.0f);
}

TEST(SampleKeys, ClampHoldsTheFirstAndLastKey) {
    const KeySample before = sample_keys(-5, 9, 10.0, 60.0, EndMode::clamp);
    EXPECT_EQ(before.key, 0u);
    EXPECT_EQ(before.next, 1u);
    EXPECT_EQ(before.t, 0.0f);
    const KeySample inside = sample_keys(6 * 7 + 2, 9, 10.0, 60.0, EndMode::clamp);
    EXPECT_EQ(inside.key, 7u);
    EXPECT_EQ(inside.next, 8u);
    EXPECT_EQ(inside.t, 2.0f / 6.0f);
    for (std::int64_t frame : {std::int64_t{6 * 8}, std::int64_t{6 * 8 + 1}, std::int64_t{1} << 40}) {
        const KeySample after = sample_keys(frame, 9, 10.0, 60.0, EndMode::clamp);
        EXPECT_EQ(after.key, 8u) << frame;
        EXPECT_EQ(after.next, 8u) << frame;
        EXPECT_EQ(after.t, 0.0f) << frame;
    }
}

TEST(SampleKeys, DownsamplingSkipsKeys) {
    const KeySample s = sample_keys(3, 100, 60.0, 10.0, EndMode::clamp);
    EXPECT_EQ(s.key, 18u);
    EXPECT_EQ(s.t, 0.0f);
}

TEST(SampleKeys, ReducedFractionsAndCorrectRoundingOfT) {
    // 24 → 60: key time = 2f/5, exactly 0.4 steps per frame.
    EXPECT_EQ(sample_keys(4, 10, 24.0, 60.0, EndMode::loop).t, 0.6f);
    EXPECT_EQ(sample_keys(4, 10, 24.0, 60.0, EndMode::loop).key, 1u);
    // 7 → 1000003 (prime): t = 7/1000003 must be the float nearest to it.
    EXPECT_EQ(sample_keys(1, 3, 7.0, 1000003.0, EndMode::loop).t, static_cast<float>(7.0 / 1000003.0));
    // The largest t below a key, 2147483646/2147483647, rounds to 1 in float; t stays below 1.
    const KeySample s = sample_keys(2147483646, 3, 1.0, 2147483647.0, EndMode::loop);
    EXPECT_EQ(s.key, 0u);
    EXPECT_LT(s.t, 1.0f);
    EXPECT_EQ(s.t, 1.0f - 0x1p-24f);
}

TEST(SampleKeys, HugeFramesDoNotOverflow) {
    const std::int64_t frame = INT64_MAX;  // 2^63 - 1 = 6·1537228672809129301 + 1
    const KeySample s = sample_keys(frame, 7, 10.0, 60.0, EndMode::loop);
    EXPECT_EQ(s.key, static_cast<std::size_t>((INT64_MAX / 6) % 7));
    EXPECT_EQ(s.t, 1.0f / 6.0f);
}

TEST(SampleKeys, KeyTimesBeyondInt64LoopAndClampExactly) {
    // 60 → 10 FPS: key time = 6 · frame, past the int64 range for the largest frames. The loop
    // needs only the key time modulo the count: 2^63 ≡ 3 (mod 5), so (2^63 - 1) · 6 ≡ 2 and
    // -2^63 · 6 ≡ -18 ≡ 2 (mod 5).
    EXPECT_EQ(sample_keys(INT64_MAX, 5, 60.0, 10.0, EndMode::loop).key, 2u);
    EXPECT_EQ(sample_keys(INT64_MIN, 5, 60.0, 10.0, EndMode::loop).key, 2u);
    EXPECT_EQ(sample_keys(INT64_MIN, 5, 60.0, 10.0, EndMode::loop).t, 0.0f);
    EXPECT_EQ(sample_keys(INT64_MAX, 5, 60.0, 10.0, EndMode::clamp).key, 4u);
    EXPECT_EQ(sample_keys(INT64_MIN, 5, 60.0, 10.0, EndMode::clamp).key, 0u);
    // 7 → 3 FPS: the key time 7f/3 needs 65 bits. Its expected key comes from frame = 3a + 1,
    // key time = 7a + 7/3, whole part 7a + 2.
    const std::int64_t a = INT64_MAX / 3;  // frame = 3a + 1
    const std::uint64_t expected = ((static_cast<std::uint64_t>(a) % 5) * 7 + (1 * 7) / 3) % 5;
    const KeySample s = sample_keys(INT64_MAX, 5, 7.0, 3.0, EndMode::loop);
    EXPECT_EQ(s.key, expected);
    EXPECT_EQ(s.t, 1.0f / 3.0f);  // (1 · 7) mod 3 = 1 third of the way to the next key
}

TEST(SampleKeys, FractionalRatesUseDoublesAndSnapToKeys) {
    // 29.97 → 59.94: exactly two display frames per key.
    for (std::int64_t frame = 0; frame < 1000; ++frame) {
        const KeySample s = sample_keys(frame, 1000, 29.97, 59.94, EndMode::clamp);
        EXPECT_EQ(s.key, static_cast<std::size_t>(frame / 2)) << frame;
        EXPECT_EQ(s.t, frame % 2 == 0 ? 0.0f : 0.5f) << frame;
    }
    const KeySample s = sample_keys(10, 4, 12.5, 60.0, EndMode::loop);  // key time 125/60 = 2.0833…
    EXPECT_EQ(s.key, 2u);
    EXPECT_EQ(s.t, static_cast<float>(125.0 / 60.0 - 2.0));
}

TEST(SampleKeys, FractionalRatesLoopNegativeFramesAndGiveUpBeyondTwoToThe62Keys) {
    const KeySample before = sample_keys(-1, 4, 12.5, 25.0, EndMode::loop);  // key time -0.5
    EXPECT_EQ(before.key, 3u);
    EXPECT_EQ(before.next, 0u);
    EXPECT_EQ(before.t, 0.5f);
    // Key time ≈ 2.8e23: a double has no fraction left there; documented fallback {0, 0, 0}.
    const KeySample far = sample_keys(INT64_MAX, 5, 29.97, 0.001, EndMode::loop);
    EXPECT_EQ(far.key, 0u);
    EXPECT_EQ(far.t, 0.0f);
}

TEST(SampleKeys, InvalidArgumentsGiveTheFirstKey) {
    for (const KeySample s :
         {sample_keys(5, 0, 10.0, 60.0, EndMode::loop), sample_keys(5, 4, 0.0, 60.0, EndMode::loop),
          sample_keys(5, 4, 10.0, -1.0, EndMode::loop),
          sample_keys(5, 4, 10.0, std::numeric_limits<double>::quiet_NaN(), EndMode::loop),
          sample_keys(5, 4, std::numeric_limits<double>::infinity(), 60.0, EndMode::loop)}) {
        EXPECT_EQ(s.key, 0u);
        EXPECT_EQ(s.next, 0u);
        EXPECT_EQ(s.t, 0.0f);
    }
}

TEST(SampleKeys, SingleKeyAlwaysShowsIt) {
    for (EndMode end : {EndMode::loop, EndMode::clamp}) {
        const KeySample s = sample_keys(13, 1, 10.0, 60.0, end);
        EXPECT_EQ(s.key, 0u);
        EXPECT_EQ(s.next, 0u);
    }
}

// Real keyframes: Sydney's six-frame run cycle (MD2, authored at 10 FPS) played at 60 FPS,
// looping. Every 6th display frame must be a key bit for bit; the whole 72-frame playback (two
// loops) is pinned by one hash over all its floats.
TEST(SampleKeys, SydneyRunCycleAtSixtyFps) {
    std::vector<Frame> keys;
    for (const char* name : {"sydney_f040_run001.obj", "sydney_f041_run002.obj", "sydney_f042_run003.obj",
                             "sydney_f043_run004.obj", "sydney_f044_run005.obj", "sydney_f045_run006.obj"}) {
        keys.push_back(test::read_test_obj(std::string("md2-sydney/") + name, false));
    }
    ASSERT_EQ(keys[0].vertex_count(), 342u);
    ASSERT_EQ(keys[0].indices.size(), 3u * 679u);
    for (std::size_t k = 1; k < keys.size(); ++k) {
        EXPECT_EQ(check_compatible(keys[0], keys[k], "run001", "run00" + std::to_string(k + 1)), "");
    }
    std::vector<float> playback;
    Frame frame;
    for (std::int64_t f = 0; f < 72; ++f) {
        const KeySample s = sample_keys(f, keys.size(), 10.0, 60.0, EndMode::loop);
        morph_into(keys[s.key], keys[s.next], s.t, {}, frame);
        if (f % 6 == 0) {
            EXPECT_EQ(test::fnv1a(frame), test::fnv1a(keys[(f / 6) % 6])) << f;
        }
        const std::vector<float> floats = flatten_attributes(frame);
        playback.insert(playback.end(), floats.begin(), floats.end());
    }
    const std::uint64_t hash = test::fnv1a(playback);
    std::printf("Sydney run cycle, 72 frames at 60 FPS: %016" PRIx64 "\n", hash);
    EXPECT_EQ(hash, 0x42b2518e089819bdull);
}

}  // namespace
}  // namespace mmm::morph
