// The scene dump must carry every bit the driver needs and refuse every broken file with a
// message that names the byte, without crashing or allocating what a count claims.
#include <bit>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "fnv1a.hpp"
#include "scene_dump.hpp"
#include "scene_hashes.hpp"

namespace mmm::determinism {
namespace {

std::uint64_t fnv_of(std::string_view text) {
    Fnv1a64 h;
    for (char c : text) h.byte(static_cast<std::uint8_t>(c));
    return h.value();
}

// Published FNV-1a 64 test vectors (isthe.com/chongo/tech/comp/fnv, "FNV test vectors").
TEST(Fnv1a64, MatchesPublishedVectors) {
    EXPECT_EQ(fnv_of(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv_of("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv_of("foobar"), 0x85944171f73967e8ull);
}

TEST(Fnv1a64, HashesFloatsAsLittleEndianBits) {
    Fnv1a64 from_float;
    from_float.f32(1.0f);  // 0x3f800000
    Fnv1a64 from_bytes;
    for (int b : {0x00, 0x00, 0x80, 0x3f}) from_bytes.byte(static_cast<std::uint8_t>(b));
    EXPECT_EQ(from_float.value(), from_bytes.value());
    Fnv1a64 negative_zero;
    negative_zero.f32(-0.0f);
    Fnv1a64 positive_zero;
    positive_zero.f32(0.0f);
    EXPECT_NE(negative_zero.value(), positive_zero.value());
}

morph::Frame quad(float z) {
    morph::Frame f;
    f.positions = {{-0.5f, -0.5f, z}, {0.5f, -0.5f, z}, {0.5f, 0.5f, z}, {-0.5f, 0.5f, z}};
    f.normals = {{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.6f, 0.8f}, {0.0f, 0.0f, 1.0f}};
    f.texcoords = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
    f.indices = {0, 1, 2, 0, 2, 3};
    return f;
}

raster::Texture checker(int size, bool unorm8) {
    raster::Texture t;
    t.width = t.height = size;
    for (int i = 0; i < size * size; ++i) {
        if (unorm8) {
            // Every channel k / 255, as an 8-bit image file decodes.
            const auto k = static_cast<float>((i * 37) % 256);
            t.texels.emplace_back(k / 255.0f, (255.0f - k) / 255.0f, 128.0f / 255.0f, 1.0f);
        } else {
            const float v = 0.1f * static_cast<float>(i % 7);
            t.texels.emplace_back(v, 1.0f - v, 0.5f, 1.0f);
        }
    }
    return t;
}

SceneDump sample_dump() {
    SceneDump d;
    d.name = "sample";
    d.scene.width = 24;
    d.scene.height = 16;
    d.scene.lights.emplace_back();
    d.scene.lights[0].spot_cutoff_degrees = 40.0f;
    d.scene.materials.emplace_back();
    d.scene.materials[0].texture0 = 0;
    d.scene.materials[0].texture1 = 1;
    raster::Texture mipmapped = checker(4, true);
    raster::prepare_mipmaps(mipmapped);
    d.scene.textures.push_back(std::make_shared<const raster::Texture>(std::move(mipmapped)));
    d.scene.textures.push_back(std::make_shared<const raster::Texture>(checker(3, false)));
    d.scene.sampler1.wrap_t = raster::Wrap::mirrored_repeat;
    d.scene.blend = 0.25f;
    d.kind = MorphKind::lerp;
    d.t = 0.5f;
    d.a = quad(0.0f);
    d.b = quad(-0.25f);
    d.triangle_material = {0, -1};
    d.reference = Hashes{1, 2, 3, 4, 5};
    return d;
}

std::vector<std::uint8_t> bytes_of(const SceneDump& d) { return serialize_dump(d); }

TEST(SceneDump, RoundTripGivesTheSameBytes) {
    const std::vector<std::uint8_t> bytes = bytes_of(sample_dump());
    const DumpResult read = parse_dump(bytes, "sample.mmmdump");
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_EQ(serialize_dump(read.dump), bytes);
    EXPECT_EQ(read.dump.name, "sample");
    EXPECT_EQ(read.dump.reference, (Hashes{1, 2, 3, 4, 5}));
}

TEST(SceneDump, RoundTripKeepsEveryTexelBitAndRebuildsMips) {
    const SceneDump original = sample_dump();
    const DumpResult read = parse_dump(bytes_of(original), "sample.mmmdump");
    ASSERT_TRUE(read.ok()) << read.error;
    ASSERT_EQ(read.dump.scene.textures.size(), 2u);
    for (std::size_t t = 0; t < 2; ++t) {
        const raster::Texture& want = *original.scene.textures[t];
        const raster::Texture& got = *read.dump.scene.textures[t];
        // Either storage: the values the sampler reads, bit for bit.
        ASSERT_EQ(got.texel_count(), want.texel_count());
        for (std::size_t i = 0; i < want.texel_count(); ++i) {
            const glm::vec4 a = got.texel(i), b = want.texel(i);
            EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "texture " << t << ", texel " << i;
        }
        ASSERT_EQ(got.mips.size(), want.mips.size()) << "texture " << t;
        for (std::size_t m = 0; m < want.mips.size(); ++m) {
            EXPECT_EQ(std::memcmp(got.mips[m].texels.data(), want.mips[m].texels.data(),
                                  want.mips[m].texels.size() * sizeof(glm::vec4)),
                      0);
        }
    }
    EXPECT_FALSE(original.scene.textures[0]->mips.empty());
}

TEST(SceneDump, StoresEightBitTexturesAsBytes) {
    SceneDump small = sample_dump();
    small.scene.textures = {std::make_shared<const raster::Texture>(checker(8, true))};
    SceneDump large = small;
    large.scene.textures = {std::make_shared<const raster::Texture>(checker(8, false))};
    // 64 texels: 256 bytes as unorm8, 1024 as float32.
    EXPECT_EQ(bytes_of(large).size() - bytes_of(small).size(), 768u);
}

TEST(SceneDump, RefusesAFileThatIsNotADump) {
    const std::string text = "P6\n4 4\n255\n";
    const std::vector<std::uint8_t> bytes(text.begin(), text.end());
    EXPECT_EQ(parse_dump(bytes, "x.ppm").error, "x.ppm: byte 0: not an mmm scene dump (bad magic)");
}

TEST(SceneDump, RefusesAnotherVersion) {
    std::vector<std::uint8_t> bytes = bytes_of(sample_dump());
    bytes[8] = 4;
    EXPECT_EQ(parse_dump(bytes, "v.mmmdump").error, "v.mmmdump: byte 8: dump version 4, this reader knows 3");
}

TEST(SceneDump, EveryTruncationIsAnErrorNamingAByte) {
    const std::vector<std::uint8_t> bytes = bytes_of(sample_dump());
    std::size_t ends_seen = 0;
    for (std::size_t size = 0; size < bytes.size(); ++size) {
        const DumpResult read = parse_dump(std::span(bytes).first(size), "cut.mmmdump");
        ASSERT_FALSE(read.ok()) << "accepted a dump cut at " << size;
        ASSERT_EQ(read.error.rfind("cut.mmmdump: byte ", 0), 0u) << read.error;
        ends_seen += read.error.find("unexpected end of file") != std::string::npos;
    }
    // Cut inside a fixed-size field it is the end of the file; cut inside an array, the array's
    // count no longer fits. Both must occur in a dump this varied.
    EXPECT_GT(ends_seen, 0u);
    EXPECT_LT(ends_seen, bytes.size());
}

TEST(SceneDump, RefusesACountLargerThanTheFileBeforeAllocating) {
    std::vector<std::uint8_t> bytes = bytes_of(sample_dump());
    // The name's length is the 8-byte count right after the magic and the version.
    const std::size_t at = 12;
    ASSERT_EQ(bytes[at], 6u);
    bytes[at + 5] = 0x01;  // 6 + 2^40
    EXPECT_EQ(parse_dump(bytes, "lie.mmmdump").error,
              "lie.mmmdump: byte 12: count 1099511627782 exceeds the " + std::to_string(bytes.size() - 20) +
                  " bytes left");
}

TEST(SceneDump, RefusesAnIndexOutOfRange) {
    SceneDump d = sample_dump();
    d.a.indices[4] = 4;
    d.b.indices[4] = 4;
    EXPECT_EQ(parse_dump(bytes_of(d), "i.mmmdump").error, "i.mmmdump: byte 0: invalid scene: frame A: index 4 is out of range");
}

TEST(SceneDump, RefusesFramesThatCannotBeMorphed) {
    SceneDump d = sample_dump();
    d.b.positions.pop_back();
    d.b.normals.pop_back();
    d.b.texcoords.pop_back();
    const DumpResult read = parse_dump(bytes_of(d), "m.mmmdump");
    EXPECT_EQ(read.error.rfind("m.mmmdump: byte 0: invalid scene: ", 0), 0u) << read.error;
}

TEST(SceneDump, RefusesAnImageTooLargeToAllocate) {
    SceneDump d = sample_dump();
    d.scene.width = 16384;
    d.scene.height = 16384;
    EXPECT_EQ(parse_dump(bytes_of(d), "big.mmmdump").error,
              "big.mmmdump: byte 0: invalid scene: image size 16384x16384 out of range");
}

TEST(SceneDump, RefusesATriangleMaterialThatDoesNotExist) {
    SceneDump d = sample_dump();
    d.triangle_material[1] = 1;
    EXPECT_EQ(parse_dump(bytes_of(d), "t.mmmdump").error,
              "t.mmmdump: byte 0: invalid scene: a triangle names a material that does not exist");
}

TEST(SceneHashes, LerpSweepCoversBothEndsExactly) {
    const SceneDump d = sample_dump();
    EXPECT_EQ(hash_frame(morphed_frame(d, 0.0f, 1.0f, 1)), hash_frame(morph::morph(d.a, d.a, 0.0f)));
    EXPECT_EQ(hash_frame(morphed_frame(d, 1.0f, 1.0f, 1)), hash_frame(morph::morph(d.b, d.b, 0.0f)));
    EXPECT_NE(hash_frame(morphed_frame(d, 0.5f, 1.0f, 1)), hash_frame(morphed_frame(d, 0.0f, 1.0f, 1)));
}

TEST(SceneHashes, DoNotDependOnTheThreadCount) {
    const SceneDump d = sample_dump();
    const Hashes one = compute_hashes(d, 1);
    EXPECT_EQ(compute_hashes(d, 2), one);
    EXPECT_EQ(compute_hashes(d, 7), one);
}

TEST(SceneHashes, SeeADifferentPicture) {
    const SceneDump d = sample_dump();
    SceneDump moved = d;
    moved.scene.camera.eye.x += 0.25f;
    const Hashes a = compute_hashes(d, 1);
    const Hashes b = compute_hashes(moved, 1);
    EXPECT_NE(a.rgba8, b.rgba8);
    EXPECT_NE(a.depth, b.depth);
    EXPECT_EQ(a.morph, b.morph);
}

}  // namespace
}  // namespace mmm::determinism
