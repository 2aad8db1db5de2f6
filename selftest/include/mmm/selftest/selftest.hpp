#pragma once
// The self-test: scenes built in code (the demo's cube and its twisted twin, generated spheres,
// planes and textures) that together use every stage and option of mmm::raster and mmm::morph,
// each with the hash its pixels must have. A build whose hashes all match draws the same bits as
// the build that made the table, so its images are valid references; a build where one differs
// (an FMA-contracting or fast-math compiler setting, a CPU or standard library that rounds
// differently) is not.
//
// Needs only mmm::raster and mmm::morph: no files, no loaders, no libm transcendentals (the
// scenes are built with + − × ÷ √ only), so it can be rebuilt with any compiler and flags, or
// for any CPU, and run there.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/raster/raster.hpp"

namespace mmm::selftest {

/// One built-in scene's name and what it covers, in the order they run.
struct SceneInfo {
    std::string_view name;
    std::string_view covers;
};
[[nodiscard]] std::span<const SceneInfo> scenes();

/// What one scene gave: its hash and the draw's statistics.
struct SceneRun {
    std::uint64_t hash = 0;
    raster::DrawStats stats;
};

/// Builds scene `index` (< scenes().size()), morphs and draws it with `threads` (the bits never
/// depend on it; 0 = all cores) and hashes it: FNV-1a 64 over the width and height (u32), the
/// RGBA8 bytes, the float colour buffer, the depth buffer (floats as their IEEE bits, least
/// significant byte first) and the drawn vertex arrays (counts first: positions, normals,
/// texcoords, colours, indices). The picture is left in `picture` when given.
[[nodiscard]] SceneRun run_scene(std::size_t index, int threads, raster::Framebuffer* picture = nullptr);

/// One row of the table of expected hashes.
struct ExpectedHash {
    std::string_view name;
    std::uint64_t hash;
};

/// The table this library was built with (src/expected_hashes.cpp, made by
/// `mmm selftest --print-table`), and the pixel contract version it was made for.
[[nodiscard]] std::span<const ExpectedHash> expected_hashes();
[[nodiscard]] int table_contract_version();

struct SceneResult {
    std::string_view name;
    std::uint64_t expected = 0;  ///< 0 with has_expected false: the table has no row for it
    std::uint64_t actual = 0;
    bool has_expected = false;
    [[nodiscard]] bool passed() const { return has_expected && expected == actual; }
};

struct Report {
    std::vector<SceneResult> scenes;     ///< every built-in scene, in order
    std::vector<std::string_view> stale; ///< table rows that name no built-in scene
    [[nodiscard]] int failures() const;  ///< scenes that did not pass, plus stale rows
    [[nodiscard]] bool passed() const { return failures() == 0; }
};

/// Runs every scene and compares its hash with `table`.
[[nodiscard]] Report check(int threads, std::span<const ExpectedHash> table = expected_hashes());

/// The source of src/expected_hashes.cpp for this build's hashes, made for `contract_version`.
[[nodiscard]] std::string table_source(const Report& report, int contract_version);

/// "PASS name", or "FAIL name expected 0x... got 0x..." (expected "(not in the table)" when the
/// table has no row for it): the line `mmm selftest` prints per scene.
[[nodiscard]] std::string result_line(const SceneResult& result);

/// "0x" and 16 lowercase hex digits.
[[nodiscard]] std::string hex(std::uint64_t value);

}  // namespace mmm::selftest
