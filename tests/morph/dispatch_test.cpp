// The per-instruction-set builds of the hot loops: the one chosen must be one this CPU runs,
// MMM_MAX_ISA caps it, and every build this CPU can run gives the scalar reference's bits, for
// lengths that exercise every vector body and remainder loop. Builds this CPU cannot run are
// skipped with a message (they are compared on a machine that has them, by the same test and
// by the determinism matrix).
#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "kernels.hpp"
#include "test_support.hpp"

namespace mmm::morph {
namespace {

using test::bits;
using test::Random;

constexpr std::array<KernelIsa, 3> k_every_isa = {KernelIsa::baseline, KernelIsa::avx2, KernelIsa::avx512f};

/// Vertex counts around every vector width (2, 4, 8, 16 doubles) and one that is not small.
constexpr std::array<std::size_t, 10> k_vertex_counts = {1, 2, 3, 5, 7, 8, 15, 17, 33, 10007};

Frame random_frame(Random& random, std::size_t vertices) {
    Frame f;
    for (std::size_t i = 0; i < vertices; ++i) {
        f.positions.emplace_back(random.any_finite(), random.uniform(-1e3, 1e3), random.unit());
        f.normals.emplace_back(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
        f.texcoords.emplace_back(random.unit(), random.unit());
        f.colors.emplace_back(random.unit(), random.unit(), random.unit(), 1.0f);
    }
    // The normals the renormalisation must leave alone: zero, squares that underflow, inf, NaN.
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const std::array<glm::vec3, 4> hostile = {glm::vec3(0.0f), glm::vec3(1e-30f, 0.0f, -1e-30f),
                                              glm::vec3(inf, 0.0f, 1.0f), glm::vec3(nan, 1.0f, 0.0f)};
    for (std::size_t i = 0; i < hostile.size() && i < vertices; ++i) f.normals[i * 7 % vertices] = hostile[i];
    return f;
}

/// The reference, one float at a time through the scalar lerp and a scalar normalisation.
Frame reference_morph(const Frame& a, const Frame& b, float t) {
    Frame out = a;
    auto lerp_all = [t](auto& out_array, const auto& a_array, const auto& b_array) {
        for (std::size_t i = 0; i < out_array.size(); ++i)
            for (int c = 0; c < out_array[i].length(); ++c) out_array[i][c] = lerp_exact(a_array[i][c], b_array[i][c], t);
    };
    lerp_all(out.positions, a.positions, b.positions);
    lerp_all(out.normals, a.normals, b.normals);
    lerp_all(out.texcoords, a.texcoords, b.texcoords);
    lerp_all(out.colors, a.colors, b.colors);
    for (glm::vec3& n : out.normals) {
        const float length_squared = n.x * n.x + n.y * n.y + n.z * n.z;
        if (!(length_squared > 0.0f && length_squared <= FLT_MAX)) continue;
        const float length = std::sqrt(length_squared);
        n = glm::vec3(n.x / length, n.y / length, n.z / length);
    }
    return out;
}

/// Everything the three loops produce for one mesh size, as one hash.
std::uint64_t hash_of_every_loop(std::size_t vertices) {
    Random random(0x5eed0000u + vertices);
    const Frame a = random_frame(random, vertices), b = random_frame(random, vertices);
    const Frame c = random_frame(random, vertices);
    MorphOptions one_thread;
    one_thread.threads = 1;
    std::vector<float> all;
    for (float t : {0.25f, 0.5f, 0.999f, -3.5f}) {
        const std::vector<float> floats = flatten_attributes(morph(a, b, t, one_thread));
        all.insert(all.end(), floats.begin(), floats.end());
    }
    const std::array<Frame, 2> targets = {b, c};
    const std::array<float, 2> weights = {0.375f, -1.25f};
    const std::vector<float> blended = flatten_attributes(blend_shapes(a, targets, weights, one_thread));
    all.insert(all.end(), blended.begin(), blended.end());
    return test::fnv1a(all);
}

class ScopedIsa {
public:
    explicit ScopedIsa(KernelIsa isa) : previous_(kernel_isa()) { switched_ = use_kernel_isa(isa); }
    ~ScopedIsa() { use_kernel_isa(previous_); }
    bool switched() const { return switched_; }

private:
    KernelIsa previous_;
    bool switched_ = false;
};

TEST(KernelDispatch, TheChosenSetIsOneThisCpuRuns) {
    EXPECT_TRUE(cpu_runs(kernel_isa())) << kernel_isa_name(kernel_isa());
    EXPECT_TRUE(cpu_runs(KernelIsa::baseline));
}

TEST(KernelDispatch, WithoutACapTheWidestSetThisCpuRunsIsChosen) {
    const char* cap = std::getenv("MMM_MAX_ISA");
    if (cap != nullptr && *cap != '\0') GTEST_SKIP() << "MMM_MAX_ISA=" << cap << " is set";
    KernelIsa widest = KernelIsa::baseline;
    for (KernelIsa isa : k_every_isa)
        if (cpu_runs(isa)) widest = isa;
    EXPECT_EQ(kernel_isa_name(kernel_isa()), kernel_isa_name(widest));
}

TEST(KernelDispatch, TheCapNeverWidensAndAnUnknownNameMeansBaseline) {
    using detail::choose_kernel_isa;
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx512f, nullptr), KernelIsa::avx512f);
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx512f, ""), KernelIsa::avx512f);
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx512f, "avx2"), KernelIsa::avx2);
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx2, "avx512f"), KernelIsa::avx2);
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx2, "baseline"), KernelIsa::baseline);
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx512f, "AVX2"), KernelIsa::baseline);
    EXPECT_EQ(choose_kernel_isa(KernelIsa::avx512f, "sse4"), KernelIsa::baseline);
}

TEST(KernelDispatch, NamesRoundTrip) {
    for (KernelIsa isa : k_every_isa) EXPECT_EQ(parse_kernel_isa(kernel_isa_name(isa)), isa);
    EXPECT_EQ(parse_kernel_isa("avx"), std::nullopt);
}

TEST(KernelDispatch, ASetThisCpuCannotRunIsRefused) {
    for (KernelIsa isa : k_every_isa) {
        if (cpu_runs(isa)) continue;
        const KernelIsa before = kernel_isa();
        EXPECT_FALSE(use_kernel_isa(isa)) << kernel_isa_name(isa);
        EXPECT_EQ(kernel_isa(), before);
    }
}

TEST(KernelDispatch, TheBaselineBuildGivesTheScalarReferenceBits) {
    ScopedIsa scoped(KernelIsa::baseline);
    ASSERT_TRUE(scoped.switched());
    MorphOptions one_thread;
    one_thread.threads = 1;
    for (std::size_t vertices : k_vertex_counts) {
        Random random(0xabc0u + vertices);
        const Frame a = random_frame(random, vertices), b = random_frame(random, vertices);
        for (float t : {0.25f, 0.999f, -3.5f}) {
            const std::vector<float> got = flatten_attributes(morph(a, b, t, one_thread));
            const std::vector<float> want = flatten_attributes(reference_morph(a, b, t));
            ASSERT_EQ(got.size(), want.size());
            for (std::size_t i = 0; i < got.size(); ++i)
                ASSERT_EQ(bits(got[i]), bits(want[i])) << vertices << " vertices, t = " << t << ", float " << i;
        }
    }
}

class EveryBuild : public ::testing::TestWithParam<KernelIsa> {};

TEST_P(EveryBuild, GivesTheBaselineBitsForEveryLength) {
    const KernelIsa isa = GetParam();
    if (!cpu_runs(isa)) GTEST_SKIP() << "this CPU cannot run the " << kernel_isa_name(isa) << " build";
    std::vector<std::uint64_t> baseline, candidate;
    {
        ScopedIsa scoped(KernelIsa::baseline);
        for (std::size_t n : k_vertex_counts) baseline.push_back(hash_of_every_loop(n));
    }
    {
        ScopedIsa scoped(isa);
        ASSERT_TRUE(scoped.switched());
        ASSERT_EQ(kernel_isa(), isa);
        for (std::size_t n : k_vertex_counts) candidate.push_back(hash_of_every_loop(n));
    }
    for (std::size_t i = 0; i < k_vertex_counts.size(); ++i)
        EXPECT_EQ(candidate[i], baseline[i]) << kernel_isa_name(isa) << ", " << k_vertex_counts[i] << " vertices";
}

INSTANTIATE_TEST_SUITE_P(KernelDispatch, EveryBuild, ::testing::ValuesIn(k_every_isa),
                         [](const ::testing::TestParamInfo<KernelIsa>& param_info) {
                             return std::string(kernel_isa_name(param_info.param));
                         });

}  // namespace
}  // namespace mmm::morph
