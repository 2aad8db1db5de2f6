// Textures stored as the file has them (raster.hpp, Texture): an 8-bit texture reads, samples and
// builds its mip chain with the very float bits of the same texture stored as floats v / 255.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "mmm/raster/raster.hpp"
#include "texture.hpp"

namespace mmm::raster {
namespace {

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

/// 16 x 16 texels holding every 8-bit value once per channel (channel c of texel k is k + 67c
/// mod 256), as the bytes and as the floats v / 255 that read_image decodes them to.
struct Pair {
    Texture eight_bit;
    Texture as_floats;
};

Pair every_value()
{
    Pair p;
    p.eight_bit.width = p.as_floats.width = 16;
    p.eight_bit.height = p.as_floats.height = 16;
    for (int k = 0; k < 256; ++k) {
        glm::vec4 texel;
        for (int c = 0; c < 4; ++c) {
            const auto v = static_cast<std::uint8_t>((k + 67 * c) % 256);
            p.eight_bit.rgba8.push_back(v);
            texel[c] = static_cast<float>(v) / 255.0f;
        }
        p.as_floats.texels.push_back(texel);
    }
    return p;
}

void expect_same_bits(const glm::vec4& a, const glm::vec4& b, const char* what, int at)
{
    for (int c = 0; c < 4; ++c) EXPECT_EQ(bits(a[c]), bits(b[c])) << what << " " << at << ", channel " << c;
}

TEST(TextureStorage, EveryEightBitValueReadsAsItsFloat)
{
    const Pair p = every_value();
    ASSERT_EQ(p.eight_bit.texel_count(), 256u);
    for (std::size_t k = 0; k < 256; ++k)
        expect_same_bits(p.eight_bit.texel(k), p.as_floats.texel(k), "texel", static_cast<int>(k));
}

TEST(TextureStorage, BothStoragesSampleAndMipmapTheSameBits)
{
    Pair p = every_value();
    prepare_mipmaps(p.eight_bit);
    prepare_mipmaps(p.as_floats);
    ASSERT_EQ(p.eight_bit.mips.size(), p.as_floats.mips.size());
    for (std::size_t m = 0; m < p.eight_bit.mips.size(); ++m) {
        const Texture& a = p.eight_bit.mips[m];
        const Texture& b = p.as_floats.mips[m];
        ASSERT_EQ(a.texels.size(), b.texels.size());
        EXPECT_EQ(std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(glm::vec4)), 0) << "level " << m + 1;
    }
    int at = 0;
    for (const Filter filter : {Filter::nearest, Filter::bilinear, Filter::trilinear}) {
        const Sampler sampler{filter, Wrap::repeat, Wrap::mirrored_repeat};
        for (int i = 0; i < 400; ++i, ++at) {
            const glm::vec2 st{static_cast<float>(i) * 0.0137f - 1.3f, static_cast<float>(i % 37) * 0.071f - 0.4f};
            const float lambda = static_cast<float>(i % 11) * 0.45f - 1.0f;
            expect_same_bits(detail::sample(p.eight_bit, sampler, st, lambda), detail::sample(p.as_floats, sampler, st, lambda),
                             "sample", at);
        }
    }
    const Sampler bilinear{};
    const detail::TexelPair mixed = detail::sample_bilinear_pair(p.eight_bit, bilinear, {0.3f, 0.7f}, p.as_floats, bilinear, {0.3f, 0.7f});
    expect_same_bits(detail::to_vec4(mixed.texel0), detail::to_vec4(mixed.texel1), "pair", 0);
}

TEST(TextureStorage, TextureFromRgbaKeepsEightBitValuesAsBytesAndOthersAsFloats)
{
    std::vector<float> rgba;
    for (int v = 0; v < 256; ++v) rgba.push_back(static_cast<float>(v) / 255.0f);
    const Texture bytes = texture_from_rgba(8, 8, rgba);
    EXPECT_TRUE(bytes.texels.empty());
    ASSERT_EQ(bytes.rgba8.size(), 256u);
    for (int v = 0; v < 256; ++v) EXPECT_EQ(bytes.rgba8[static_cast<std::size_t>(v)], v);
    for (std::size_t k = 0; k < 64; ++k)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(bits(bytes.texel(k)[c]), bits(rgba[4 * k + static_cast<std::size_t>(c)]));
    // One value off the v / 255 grid (by one ulp), a negative zero, a value above 1: floats, as given.
    for (const float odd : {std::nextafter(128.0f / 255.0f, 1.0f), -0.0f, 1.5f}) {
        std::vector<float> other = rgba;
        other[77] = odd;
        const Texture floats = texture_from_rgba(8, 8, other);
        EXPECT_TRUE(floats.rgba8.empty());
        ASSERT_EQ(floats.texels.size(), 64u);
        EXPECT_EQ(bits(floats.texel(19)[1]), bits(odd));
        EXPECT_EQ(bits(floats.texel(0)[1]), bits(rgba[1]));
    }
}

}  // namespace
}  // namespace mmm::raster
