// morph / morph_into on whole frames: endpoints are copies, normals renormalised, the UV switch,
// colors, and bit-identical results for any thread count.
#include <gtest/gtest.h>

#include <cfloat>

#include "test_support.hpp"

namespace mmm::morph {
namespace {

using test::bits;
using test::fnv1a;
using test::Random;

/// A random frame with every attribute; normals deliberately not unit length, so that the
/// endpoint copies (not renormalised) are told apart from the interior (renormalised).
Frame random_frame(std::size_t vertices, std::uint64_t seed) {
    Random random(seed);
    Frame f;
    for (std::size_t i = 0; i < vertices; ++i) {
        auto u = [&] { return random.uniform(-10.0, 10.0); };
        f.positions.push_back({u(), u(), u()});
        f.normals.push_back({u(), u(), u()});
        f.texcoords.push_back({random.unit(), random.unit()});
        f.colors.push_back({random.unit(), random.unit(), random.unit(), random.unit()});
    }
    for (std::uint32_t i = 0; i + 2 < vertices; ++i) f.indices.insert(f.indices.end(), {i, i + 1, i + 2});
    return f;
}

bool same_bits(const Frame& x, const Frame& y) {
    return flatten_attributes(x).size() == flatten_attributes(y).size() && fnv1a(x) == fnv1a(y) &&
           x.indices == y.indices;
}

TEST(Morph, EndpointsAreTheInputFramesBitForBit) {
    const Frame a = random_frame(500, 1), b = random_frame(500, 2);
    EXPECT_TRUE(same_bits(morph(a, b, 0.0f), a));
    Frame at_one = morph(a, b, 1.0f);
    at_one.indices = b.indices;  // indices always come from a (they are equal when compatible)
    EXPECT_TRUE(same_bits(at_one, b));
    EXPECT_FALSE(same_bits(morph(a, b, 0.5f), a));
}

TEST(Morph, EveryFloatIsLerpExactExceptRenormalisedNormals) {
    const Frame a = random_frame(300, 3), b = random_frame(300, 4);
    const Frame m = morph(a, b, 0.3f, {.renormalize_normals = false});
    const std::vector<float> fa = flatten_attributes(a), fb = flatten_attributes(b),
                             fm = flatten_attributes(m);
    ASSERT_EQ(fm.size(), fa.size());
    for (std::size_t i = 0; i < fa.size(); ++i)
        ASSERT_EQ(bits(fm[i]), bits(lerp_exact(fa[i], fb[i], 0.3f))) << i;
}

TEST(Morph, NormalsAreRenormalisedWithFloatSqrtAndDivision) {
    const Frame a = random_frame(300, 5), b = random_frame(300, 6);
    const Frame m = morph(a, b, 0.7f);
    for (std::size_t i = 0; i < a.normals.size(); ++i) {
        const float x = lerp_exact(a.normals[i].x, b.normals[i].x, 0.7f);
        const float y = lerp_exact(a.normals[i].y, b.normals[i].y, 0.7f);
        const float z = lerp_exact(a.normals[i].z, b.normals[i].z, 0.7f);
        const float length = std::sqrt(x * x + y * y + z * z);
        ASSERT_EQ(bits(m.normals[i].x), bits(x / length)) << i;
        ASSERT_EQ(bits(m.normals[i].y), bits(y / length)) << i;
        ASSERT_EQ(bits(m.normals[i].z), bits(z / length)) << i;
    }
}

TEST(Renormalize, ZeroUnderflowingAndNonFiniteVectorsAreKept) {
    std::vector<glm::vec3> normals = {{0, 0, 0}, {-0.0f, 0, 0}, {1e-30f, 0, 0}, {FLT_MAX, FLT_MAX, 0},
                                      {3, 0, 4}, {0, -2, 0}};
    renormalize(normals);
    EXPECT_EQ(bits(normals[0].x), bits(0.0f));
    EXPECT_EQ(bits(normals[1].x), bits(-0.0f));
    EXPECT_EQ(normals[2].x, 1e-30f);   // its square underflows to 0: no direction to recover
    EXPECT_EQ(normals[3].x, FLT_MAX);  // its square overflows: left alone, not turned into 0
    EXPECT_EQ(normals[4], glm::vec3(0.6f, 0.0f, 0.8f));
    EXPECT_EQ(normals[5], glm::vec3(0.0f, -1.0f, 0.0f));
}

TEST(Morph, OppositeNormalsMeetInTheZeroVectorWhichStaysZero) {
    Frame a, b;
    a.positions = b.positions = {{0, 0, 0}};
    a.normals = {{0, 0, 1}};
    b.normals = {{0, 0, -1}};
    EXPECT_EQ(morph(a, b, 0.5f).normals[0], glm::vec3(0.0f));
    EXPECT_EQ(morph(a, b, 0.25f).normals[0], glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(Morph, TexcoordSwitchKeepsAsUVsAtEveryT) {
    const Frame a = random_frame(100, 7), b = random_frame(100, 8);
    for (float t : {0.0f, 0.4f, 1.0f}) {
        const Frame m = morph(a, b, t, {.morph_texcoords = false});
        EXPECT_EQ(fnv1a(std::vector<float>(&m.texcoords[0].x, &m.texcoords[0].x + 200)),
                  fnv1a(std::vector<float>(&a.texcoords[0].x, &a.texcoords[0].x + 200)))
            << t;
    }
    EXPECT_EQ(morph(a, b, 1.0f).texcoords, b.texcoords);
}

TEST(Morph, ColorsAreLerped) {
    Frame a, b;
    a.positions = b.positions = {{0, 0, 0}};
    a.colors = {{1, 0, 0, 1}};
    b.colors = {{0, 0, 1, 0.5f}};
    EXPECT_EQ(morph(a, b, 0.5f).colors[0], glm::vec4(0.5f, 0.0f, 0.5f, 0.75f));
}

TEST(Morph, ResultIsBitIdenticalForOneTwoAndSevenThreads) {
    const Frame a = random_frame(100'003, 9), b = random_frame(100'003, 10);
    const std::uint64_t one = fnv1a(morph(a, b, 0.37f, {.threads = 1}));
    EXPECT_EQ(fnv1a(morph(a, b, 0.37f, {.threads = 2})), one);
    EXPECT_EQ(fnv1a(morph(a, b, 0.37f, {.threads = 7})), one);
    EXPECT_EQ(fnv1a(morph(a, b, 0.37f, {.threads = 0})), one);
    EXPECT_EQ(fnv1a(morph(a, b, 0.37f, {.threads = 1000})), one);
}

TEST(Morph, MorphIntoReusesTheOutputAndGivesTheSameBits) {
    const Frame a = random_frame(1000, 11), b = random_frame(1000, 12);
    Frame out;
    morph_into(a, b, 0.2f, {}, out);
    const glm::vec3* storage = out.positions.data();
    morph_into(a, b, 0.6f, {}, out);
    EXPECT_EQ(out.positions.data(), storage);  // no reallocation between frames
    EXPECT_TRUE(same_bits(out, morph(a, b, 0.6f)));
}

TEST(Morph, MorphIntoShrinksAnOutputThatHadMoreAttributes) {
    Frame a = random_frame(10, 13), b = random_frame(10, 14);
    a.colors.clear();
    b.colors.clear();
    Frame out = random_frame(50, 15);
    morph_into(a, b, 0.5f, {}, out);
    EXPECT_EQ(out.positions.size(), 10u);
    EXPECT_TRUE(out.colors.empty());
}

}  // namespace
}  // namespace mmm::morph
