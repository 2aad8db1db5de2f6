// The shading stages give the same bits everywhere: FNV-1a hashes of detmath, lighting and
// texturing outputs over fixed pseudo-random inputs, recorded once (x86-64, GCC 12 -O2) and
// checked on every build. The same hashes came out of GCC 12 at -O0 and -O3 -march=native,
// Clang 14 at -O0, -O2 and -O3 -march=native, and AArch64 GCC 12 -O2 (static, run under
// qemu-aarch64), all with -ffp-contract=off; with -ffp-contract=fast -march=native (FMA) all
// three hashes change, which is what these tests are for.
//
// If a deliberate change to the maths changes a hash, the failure prints the new value: check
// that the change is intended, then update the constant here in the same commit.
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "detmath.hpp"
#include "lighting.hpp"
#include "mmm/raster/raster.hpp"
#include "texture.hpp"

namespace {

using namespace mmm::raster;
using namespace mmm::raster::detail;

struct Fnv1a {
    std::uint64_t state = 0xcbf29ce484222325ull;
    void add(std::uint64_t bits)
    {
        for (int i = 0; i < 8; ++i) {
            state ^= (bits >> (8 * i)) & 0xffu;
            state *= 0x100000001b3ull;
        }
    }
    void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
    void add(float v) { add(static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(v))); }
    void add(const glm::vec4& v)
    {
        add(v.x);
        add(v.y);
        add(v.z);
        add(v.w);
    }
};

// Knuth's MMIX LCG: integers only, so the inputs are the same bits on every machine.
struct Lcg {
    std::uint64_t state;
    std::uint64_t next()
    {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return state;
    }
    /// lo + (hi - lo) * k / 2^b: only correctly rounded operations on integers, the same bits everywhere.
    float uniform(float lo, float hi) { return lo + (hi - lo) * (static_cast<float>(next() >> 40) * 0x1p-24f); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1p-53); }
};

constexpr int k_count = 20000;

std::uint64_t detmath_hash()
{
    Lcg rng{1};
    Fnv1a h;
    for (int i = 0; i < k_count; ++i) {
        // One draw per statement: the order of evaluation of function arguments and of the
        // operands of * is unspecified (GCC and Clang differ), the order of statements is not.
        const double small = rng.uniform(1e-300, 1.0);
        const double large = rng.uniform(1.0, 1e300);
        h.add(det_log2(small * large));
        h.add(det_exp2(rng.uniform(-1070.0, 1020.0)));
        h.add(det_tan(rng.uniform(-1.57, 1.57)));
        h.add(det_cos(rng.uniform(-1.57, 1.57)));
        const float base = rng.uniform(0.0f, 1.0f);
        const float exponent = rng.uniform(0.0f, 128.0f);
        h.add(det_pow(base, exponent));
    }
    return h.state;
}

Scene lit_scene()
{
    Scene scene;
    scene.local_viewer = true;
    scene.color_control = ColorControl::separate_specular;
    Light sun;
    sun.position = {0.3f, 1.0f, 0.4f, 0.0f};
    sun.diffuse = {0.9f, 0.8f, 0.7f, 1.0f};
    Light lamp;
    lamp.position = {-2.0f, 1.0f, 3.0f, 1.0f};
    lamp.ambient = {0.05f, 0.05f, 0.1f, 1.0f};
    lamp.linear_attenuation = 0.1f;
    lamp.quadratic_attenuation = 0.02f;
    Light spot;
    spot.position = {0.0f, 4.0f, 0.0f, 1.0f};
    spot.spot_direction = {0.0f, -1.0f, 0.0f};
    spot.spot_cutoff_degrees = 35.0f;
    spot.spot_exponent = 7.5f;
    scene.lights = {sun, lamp, spot};
    scene.camera.eye = {1.0f, 2.0f, 6.0f};
    return scene;
}

std::uint64_t lighting_hash()
{
    const Scene scene = lit_scene();
    const glm::mat4 view = glm::lookAt(scene.camera.eye, scene.camera.target, scene.camera.up);
    const std::vector<EyeLight> lights = lights_in_eye_space(scene, view);
    Material m;
    m.specular = {0.6f, 0.6f, 0.5f, 1.0f};
    m.shininess = shininess_from_ns(76.1249953f);
    Lcg rng{2};
    Fnv1a h;
    for (int i = 0; i < k_count; ++i) {
        // Points on a unit sphere 5 units in front of the eye, normals pointing outwards.
        const glm::vec3 d{rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f)};
        const float length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        if (length == 0.0f)
            continue;
        const glm::vec3 n{d.x / length, d.y / length, d.z / length};
        const VertexColor c = light_vertex(glm::vec3(0.0f, 0.0f, -5.0f) + n, n, m, glm::vec4(1.0f), lights, scene);
        h.add(c.primary);
        h.add(c.secondary);
    }
    return h.state;
}

std::uint64_t texture_hash()
{
    Lcg rng{3};
    Texture t;
    t.width = 13;  // odd sizes exercise the folded footprints of the mip chain
    t.height = 7;
    for (int i = 0; i < t.width * t.height; ++i) {
        glm::vec4 texel{1.0f};
        for (int c = 0; c < 3; ++c)
            texel[c] = rng.uniform(0.0f, 1.0f);
        t.texels.push_back(texel);
    }
    prepare_mipmaps(t);
    Fnv1a h;
    for (const Texture& level : t.mips)
        for (const glm::vec4& texel : level.texels)
            h.add(texel);
    for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear})
        for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge, Wrap::mirrored_repeat}) {
            const Sampler s{f, w, w};
            for (int i = 0; i < k_count / 10; ++i) {
                const glm::vec2 st{rng.uniform(-3.0f, 3.0f), rng.uniform(-3.0f, 3.0f)};
                const glm::vec2 dx{rng.uniform(-0.5f, 0.5f), rng.uniform(-0.5f, 0.5f)};
                const glm::vec2 dy{rng.uniform(-0.5f, 0.5f), rng.uniform(-0.5f, 0.5f)};
                const float lambda = level_of_detail(t, dx, dy);
                h.add(lambda);
                const glm::vec4 texel = sample(t, s, st, lambda);
                h.add(texel);
                const float blend = rng.uniform(0.0f, 1.0f);
                h.add(combine(texel, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f), blend, glm::vec4(0.9f, 0.8f, 0.7f, 1.0f),
                              glm::vec4(0.1f, 0.0f, 0.05f, 0.0f)));
            }
        }
    return h.state;
}

TEST(ShadingBits, DetMathMatchesTheRecordedHash)
{
    EXPECT_EQ(detmath_hash(), 0xac6c811ce9e37076ull) << std::hex << "0x" << detmath_hash();
}

TEST(ShadingBits, LightingMatchesTheRecordedHash)
{
    EXPECT_EQ(lighting_hash(), 0x57a93e025defe176ull) << std::hex << "0x" << lighting_hash();
}

TEST(ShadingBits, TexturingMatchesTheRecordedHash)
{
    EXPECT_EQ(texture_hash(), 0x7d51748d951c2e0eull) << std::hex << "0x" << texture_hash();
}

}  // namespace
