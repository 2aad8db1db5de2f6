// The Khronos glTF morph-target sets (tests/data/morph, converted to OBJ): compatibility, exact
// endpoints, and golden hashes of the morphed and blended arrays. The hashes are the reference:
// FNV-1a 64 over the raw float bits of positions, normals, texcoords, colors (in that order) as
// the test OBJ reader lays them out. Another implementation of the documented formulas must
// reproduce them bit for bit; they are printed so a failing run shows the new values.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>

#include "test_support.hpp"

namespace mmm::morph {
namespace {

using test::fnv1a;
using test::read_test_obj;

struct MorphSet {
    const char* name;
    std::size_t vertices;
    std::vector<const char*> targets;
    /// Golden hashes of morph(base, target0, t) at t = 1/4, 1/2, 1 and of blend_shapes(base,
    /// targets, k_weights). One target: the blend is the morph at w = 0.5, so blend == half.
    std::uint64_t quarter, half, one, blend;
};

std::ostream& operator<<(std::ostream& out, const MorphSet& set) {
    return out << set.name;
}

/// Weights for the blend-shape golden: arbitrary, with a negative one and one above the rest.
const std::vector<float> k_weights = {0.5f, -0.25f, 0.75f, 1.0f, 0.125f, 0.3f, 0.6f, 0.05f};

class RealMorphSet : public testing::TestWithParam<MorphSet> {
protected:
    Frame load(const char* file) const { return read_test_obj(std::string(GetParam().name) + "/" + file); }
    Frame base() const { return load((std::string(GetParam().name) + "_base.obj").c_str()); }
    std::vector<Frame> targets() const {
        std::vector<Frame> frames;
        for (const char* target : GetParam().targets) frames.push_back(load(target));
        return frames;
    }
};

TEST_P(RealMorphSet, TargetsAreCompatibleWithTheBase) {
    const Frame a = base();
    EXPECT_EQ(a.vertex_count(), GetParam().vertices);
    for (const Frame& b : targets()) EXPECT_EQ(check_compatible(a, b, "base", "target"), "");
}

TEST_P(RealMorphSet, EndpointsAreTheFilesBitForBit) {
    const Frame a = base();
    for (const Frame& b : targets()) {
        EXPECT_EQ(fnv1a(morph(a, b, 0.0f)), fnv1a(a));
        EXPECT_EQ(fnv1a(morph(a, b, 1.0f)), fnv1a(b));
    }
}

TEST_P(RealMorphSet, GoldenHashesOfMorphAndBlend) {
    const MorphSet& set = GetParam();
    const Frame a = base();
    const std::vector<Frame> b = targets();
    const std::uint64_t quarter = fnv1a(morph(a, b[0], 0.25f)), half = fnv1a(morph(a, b[0], 0.5f)),
                        one = fnv1a(morph(a, b[0], 1.0f));
    const std::span<const float> weights(k_weights.data(), b.size());
    const std::uint64_t blend = fnv1a(blend_shapes(a, b, weights));
    std::printf("%s: t=0.25 %016" PRIx64 "  t=0.5 %016" PRIx64 "  t=1 %016" PRIx64 "  blend %016" PRIx64 "\n",
                set.name, quarter, half, one, blend);
    EXPECT_EQ(quarter, set.quarter);
    EXPECT_EQ(half, set.half);
    EXPECT_EQ(one, set.one);
    EXPECT_EQ(blend, set.blend);
}

INSTANTIATE_TEST_SUITE_P(
    Khronos, RealMorphSet,
    testing::Values(MorphSet{"SimpleMorph",
                             3,
                             {"SimpleMorph_target0.obj", "SimpleMorph_target1.obj"},
                             0xde6423873253afab,
                             0x1d3535e07c06fa35,
                             0x6fa7033d33f33a18,
                             0x938ed2517fceb92b},
                    MorphSet{"AnimatedMorphCube",
                             24,
                             {"AnimatedMorphCube_target0.obj", "AnimatedMorphCube_target1.obj"},
                             0x539f436c0823315b,
                             0xa31f98ca193890f3,
                             0xd63b6e9357096964,
                             0xb455a20d826129db},
                    MorphSet{"AnimatedMorphSphere",
                             1876,
                             {"AnimatedMorphSphere_target0.obj", "AnimatedMorphSphere_target1.obj"},
                             0x269afa54ee97be6f,
                             0x5392a8dc1a4b723f,
                             0x306092bcb50ddacc,
                             0x7cc2b7c5beb86754},
                    MorphSet{"MorphPrimitivesTest",
                             30,
                             {"MorphPrimitivesTest_target0.obj"},
                             0x1cc1ecab63ff27f3,
                             0xe9809ead344195f3,
                             0x665f1cef1c78843b,
                             0xe9809ead344195f3},
                    MorphSet{"MorphStressTest",
                             1528,
                             {"MorphStressTest_target0_Key_1.obj", "MorphStressTest_target1_Key_2.obj",
                              "MorphStressTest_target2_Key_3.obj", "MorphStressTest_target3_Key_4.obj",
                              "MorphStressTest_target4_Key_5.obj", "MorphStressTest_target5_Key_6.obj",
                              "MorphStressTest_target6_Key_7.obj", "MorphStressTest_target7_Key_8.obj"},
                             0xe06c0c12d773f984,
                             0xeca65806c8653bba,
                             0x26a8672c0527bd98,
                             0xf49012c8193c23c0}),
    [](const testing::TestParamInfo<MorphSet>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace mmm::morph
