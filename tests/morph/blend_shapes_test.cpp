// blend_shapes: glTF morph-target sums in a fixed order, in double, rounded once.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mmm::morph {
namespace {

using test::bits;
using test::fnv1a;
using test::Random;

Frame random_frame(std::size_t vertices, std::uint64_t seed) {
    Random random(seed);
    Frame f;
    auto u = [&] { return random.uniform(-10.0, 10.0); };
    for (std::size_t i = 0; i < vertices; ++i) {
        f.positions.push_back({u(), u(), u()});
        f.normals.push_back({u(), u(), u()});
        f.texcoords.push_back({u(), u()});
        f.colors.push_back({u(), u(), u(), u()});
    }
    return f;
}

std::vector<Frame> random_targets(std::size_t count, std::size_t vertices) {
    std::vector<Frame> targets;
    for (std::size_t i = 0; i < count; ++i) targets.push_back(random_frame(vertices, 100 + i));
    return targets;
}

/// The documented sum, written out independently: double(base) + Σ w·(double(target) − double(base)).
float reference_sum(float base, const std::vector<float>& targets, const std::vector<float>& weights) {
    double sum = base;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        if (weights[i] != 0.0f)
            sum += static_cast<double>(weights[i]) *
                   (static_cast<double>(targets[i]) - static_cast<double>(base));
    }
    return static_cast<float>(sum);
}

TEST(BlendShapes, AllZeroWeightsReturnBaseBitForBit) {
    const Frame base = random_frame(100, 1);
    const std::vector<Frame> targets = random_targets(3, 100);
    const std::vector<float> weights = {0.0f, -0.0f, 0.0f};
    EXPECT_EQ(fnv1a(blend_shapes(base, targets, weights)), fnv1a(base));
}

TEST(BlendShapes, OneNonZeroWeightIsTheMorphAndWeightOneIsTheTarget) {
    const Frame base = random_frame(100, 2);
    const std::vector<Frame> targets = random_targets(3, 100);
    EXPECT_EQ(fnv1a(blend_shapes(base, targets, std::vector<float>{0.0f, 0.3f, 0.0f})),
              fnv1a(morph(base, targets[1], 0.3f)));
    EXPECT_EQ(fnv1a(blend_shapes(base, targets, std::vector<float>{0.0f, 0.0f, 1.0f})), fnv1a(targets[2]));
}

TEST(BlendShapes, HandMadeSum) {
    Frame base, up, right;
    base.positions = {{0, 0, 0}};
    up.positions = {{0, 2, 0}};
    right.positions = {{4, 0, 0}};
    const std::vector<Frame> targets = {up, right};
    const Frame out = blend_shapes(base, targets, std::vector<float>{0.5f, 0.25f});
    EXPECT_EQ(out.positions[0], glm::vec3(1.0f, 1.0f, 0.0f));
}

TEST(BlendShapes, EveryFloatIsTheOrderedDoubleSumRoundedOnce) {
    const Frame base = random_frame(200, 3);
    const std::vector<Frame> targets = random_targets(5, 200);
    const std::vector<float> weights = {0.5f, -0.25f, 0.0f, 0.7f, 1.5f};
    const Frame out = blend_shapes(base, targets, weights, {.renormalize_normals = false});
    const std::vector<float> fb = flatten_attributes(base), fo = flatten_attributes(out);
    std::vector<std::vector<float>> ft;
    for (const Frame& t : targets) ft.push_back(flatten_attributes(t));
    for (std::size_t i = 0; i < fb.size(); ++i) {
        std::vector<float> column;
        for (const auto& t : ft) column.push_back(t[i]);
        ASSERT_EQ(bits(fo[i]), bits(reference_sum(fb[i], column, weights))) << i;
    }
}

TEST(BlendShapes, NormalsAreRenormalisedAndTexcoordSwitchKeepsBase) {
    const Frame base = random_frame(50, 4);
    const std::vector<Frame> targets = random_targets(2, 50);
    const std::vector<float> weights = {0.5f, 0.5f};
    const Frame raw = blend_shapes(base, targets, weights, {.renormalize_normals = false});
    std::vector<glm::vec3> expected = raw.normals;
    renormalize(expected);
    const Frame out = blend_shapes(base, targets, weights, {.morph_texcoords = false});
    EXPECT_EQ(out.normals, expected);
    EXPECT_EQ(out.texcoords, base.texcoords);
    EXPECT_NE(raw.texcoords, base.texcoords);
}

TEST(BlendShapes, IntoVariantReusesTheOutputAndGivesTheSameBits) {
    const Frame base = random_frame(300, 6);
    const std::vector<Frame> targets = random_targets(3, 300);
    const std::vector<float> weights = {0.2f, 0.0f, 0.9f};
    Frame out;
    blend_shapes_into(base, targets, weights, {}, out);
    const glm::vec3* storage = out.positions.data();
    blend_shapes_into(base, targets, std::vector<float>{0.4f, 0.1f, -0.3f}, {}, out);
    EXPECT_EQ(out.positions.data(), storage);
    EXPECT_EQ(fnv1a(out), fnv1a(blend_shapes(base, targets, std::vector<float>{0.4f, 0.1f, -0.3f})));
    blend_shapes_into(base, targets, std::vector<float>{0.0f, 0.0f, 0.0f}, {}, out);
    EXPECT_EQ(fnv1a(out), fnv1a(base));
    blend_shapes_into(base, targets, weights, {}, out);
    EXPECT_EQ(fnv1a(out), fnv1a(blend_shapes(base, targets, weights)));
}

TEST(BlendShapes, ResultIsBitIdenticalForOneTwoAndSevenThreads) {
    const Frame base = random_frame(20'011, 5);
    const std::vector<Frame> targets = random_targets(4, 20'011);
    const std::vector<float> weights = {0.1f, 0.2f, 0.3f, 0.4f};
    const std::uint64_t one = fnv1a(blend_shapes(base, targets, weights, {.threads = 1}));
    EXPECT_EQ(fnv1a(blend_shapes(base, targets, weights, {.threads = 2})), one);
    EXPECT_EQ(fnv1a(blend_shapes(base, targets, weights, {.threads = 7})), one);
}

}  // namespace
}  // namespace mmm::morph
