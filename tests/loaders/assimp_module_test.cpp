// Where assimp is mapped: never in a process of mmm's own, not even one that reads a mesh format
// of assimp's (mmm-assimp-read maps it, in its own process: the CMake test
// loaders.assimp_loaded_by_its_reader). As for the OpenImageIO module
// (tests/imageio/oiio_module_test.cpp), each test runs its work in a child process (a death
// test's fork) and reads the child's own /proc/self/maps, so the tests do not depend on their
// order. Also: what happens when the reader is not installed (MMM_MODULE_DIR pointing at an
// empty folder).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "commands.hpp"
#include "mmm/loaders/assimp.hpp"

namespace mmm::loaders {
namespace {

namespace fs = std::filesystem;

const fs::path k_assimp_data = MMM_ASSIMP_TEST_DATA;
const fs::path k_loaders_data = MMM_LOADERS_TEST_DATA;
const fs::path k_gltf_data = MMM_GLTF_TEST_DATA;

bool maps_assimp() {
    std::ifstream maps("/proc/self/maps");
    const std::string text((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
    return text.find("libassimp") != std::string::npos;
}

/// Runs `mmm ARGS...` in this process; returns its exit code.
int run_mmm(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int (*run)(int, char**) = args.front() == "render" ? cli::cmd_render : cli::cmd_info;
    return run(static_cast<int>(args.size()), argv.data());
}

class AssimpModule : public ::testing::Test {
protected:
    void SetUp() override {
        // Each child is a fresh run of its test (not a bare fork), so nothing a previous test
        // loaded is in it.
        GTEST_FLAG_SET(death_test_style, "threadsafe");
        dir_ = fs::temp_directory_path() / ("mmm_assimp_module_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

/// The child's verdict: exit 0 when `ok`, else print `why` and exit 1.
[[noreturn]] void finish(bool ok, const std::string& why) {
    if (!ok) std::fprintf(stderr, "%s\n", why.c_str());
    std::exit(ok ? 0 : 1);
}

TEST_F(AssimpModule, ObjAndGltfRendersNeverMapAssimp) {
    ASSERT_FALSE(maps_assimp());
    const auto child = [&] {
        const std::string png = (dir_ / "a.png").string();
        bool ok = run_mmm({"render", "-q", (k_loaders_data / "assimp-obj" / "box.obj").string(), "--size", "32x32", "-o", png}) == 0;
        ok = ok && run_mmm({"render", "-q", (k_gltf_data / "SimpleMorph" / "glTF" / "SimpleMorph.gltf").string(), "--size", "32x32", "-o", png}) == 0;
        ok = ok && run_mmm({"info", (k_loaders_data / "assimp-obj" / "box.obj").string()}) == 0;
        finish(ok && !maps_assimp(), ok ? "libassimp is mapped" : "a render failed");
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

TEST_F(AssimpModule, ReadingADaeMapsNoAssimpHere) {
    const auto child = [&] {
        const AssimpResult r = read_assimp(k_assimp_data / "cube_triangulate.dae");
        const bool ok = run_mmm({"render", "-q", (k_assimp_data / "cube_triangulate.dae").string(), "--size", "32x32", "-o",
                                 (dir_ / "a.png").string()}) == 0;
        finish(r.ok() && r.mesh.triangle_count() == 12 && ok && !maps_assimp(),
               maps_assimp() ? "libassimp is mapped" : "the .dae was not read");
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

TEST_F(AssimpModule, WithoutTheReaderItsFormatsAreFormatUnavailable) {
    const fs::path empty = dir_ / "no_modules";
    fs::create_directories(empty);
    const fs::path file = k_assimp_data / "cube_with_diffuse_texture.3DS";
    const std::string expected = file.string() +
                                 ": error: reading 3DS files needs mmm's assimp reader (mmm-assimp-read was not found in " +
                                 empty.string() + "; install mmm with it, or set MMM_MODULE_DIR to its folder) [format-unavailable]";
    const auto child = [&] {
        ::setenv("MMM_MODULE_DIR", empty.c_str(), 1);
        const AssimpResult r = read_assimp(file);
        const bool one = r.diagnostics.size() == 1 && r.diagnostics[0].code == core::DiagCode::format_unavailable;
        finish(one && core::format_diagnostic(r.diagnostics[0]) == expected && r.mesh.positions.empty() && !maps_assimp(),
               r.diagnostics.empty() ? std::string("no diagnostic") : core::format_diagnostic(r.diagnostics[0]));
    };
    EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace mmm::loaders
