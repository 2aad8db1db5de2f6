// mmm-det-driver, run as the matrix runs it: the verdict names the buffers that changed, the
// exit code says whether anything did, and a broken dump is a message with its byte, not a crash.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "scene_dump.hpp"
#include "scene_hashes.hpp"

namespace mmm::determinism {
namespace {

namespace fs = std::filesystem;

struct DriverRun {
    int exit_code = -1;
    std::string output;  ///< stdout and stderr
};

DriverRun run_driver(const std::string& arguments) {
    const std::string command = std::string(MMM_DET_DRIVER) + " " + arguments + " 2>&1";
    DriverRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return run;
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
    const int status = pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

morph::Frame triangle(float x) {
    morph::Frame f;
    f.positions = {{x - 0.5f, -0.5f, 0.0f}, {x + 0.5f, -0.5f, 0.0f}, {x, 0.5f, 0.0f}};
    f.normals = {{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}};
    f.indices = {0, 1, 2};
    return f;
}

class DriverTest : public ::testing::Test {
protected:
    fs::path dir;
    SceneDump dump;

    void SetUp() override {
        // One folder per test: ctest -j runs these tests as parallel processes.
        dir = fs::path(::testing::TempDir()) /
              (std::string("mmm_det_driver_test_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
        dump.name = "triangle";
        dump.scene.width = 32;
        dump.scene.height = 32;
        dump.scene.lights.emplace_back();
        dump.kind = MorphKind::lerp;
        dump.t = 0.5f;
        dump.a = triangle(-0.2f);
        dump.b = triangle(0.2f);
        dump.reference = compute_hashes(dump, 1);
    }
    std::string write(const SceneDump& d, const std::string& file) {
        const fs::path path = dir / file;
        EXPECT_EQ(write_dump(path, d), "");
        return path.string();
    }
};

TEST_F(DriverTest, SameBitsGiveSameAndExitZero) {
    const DriverRun run = run_driver("--threads 7 " + write(dump, "same.mmmdump"));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(run.output.substr(0, 9), "triangle ");
    EXPECT_NE(run.output.find(" same\n"), std::string::npos) << run.output;
}

TEST_F(DriverTest, NamesEveryBufferThatDiffers) {
    SceneDump tampered = dump;
    tampered.reference->rgba8 ^= 1;
    tampered.reference->morph_sweep ^= 1;
    const DriverRun run = run_driver(write(tampered, "tampered.mmmdump"));
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find(" DIFFERS(rgba8,sweep)\n"), std::string::npos) << run.output;
}

TEST_F(DriverTest, ADumpWithoutReferenceIsNotAPass) {
    SceneDump bare = dump;
    bare.reference.reset();
    const DriverRun run = run_driver(write(bare, "bare.mmmdump"));
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_NE(run.output.find(" no-reference\n"), std::string::npos) << run.output;
}

TEST_F(DriverTest, ABrokenDumpIsAnErrorWithItsByte) {
    const std::string path = (dir / "short.mmmdump").string();
    std::ofstream(path, std::ios::binary) << "MMMDUMP\n\x01\x00";
    const DriverRun run = run_driver(path);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.output, "mmm-det-driver: error: " + path + ": byte 8: unexpected end of file\n");
}

TEST_F(DriverTest, WritesThePictureAsPpm) {
    const DriverRun run = run_driver("--ppm " + dir.string() + " " + write(dump, "p.mmmdump"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::ifstream ppm(dir / "triangle.ppm", std::ios::binary);
    std::string magic;
    int width = 0, height = 0, max = 0;
    ppm >> magic >> width >> height >> max;
    EXPECT_EQ(magic, "P6");
    EXPECT_EQ(width, 32);
    EXPECT_EQ(height, 32);
    EXPECT_EQ(fs::file_size(dir / "triangle.ppm"), 32u * 32u * 3u + 13u);
}

}  // namespace
}  // namespace mmm::determinism
