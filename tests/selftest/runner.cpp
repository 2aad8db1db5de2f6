// mmm-selftest-runner: `mmm selftest` without the rest of mmm (mmm::selftest, mmm::raster and
// mmm::morph only), so it can be rebuilt with other compilers and flags, or for other CPUs.
//   mmm-selftest-runner [--threads N] [--ppm DIR]
// --ppm writes each scene's picture to DIR/NAME.ppm, for looking at. Prints a line per scene and a summary; exit 0 all pass, 1 some fail, 2 usage.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "mmm/selftest/selftest.hpp"

namespace {

/// Writes every scene's picture as a binary PPM into `dir`.
void write_pictures(const std::string& dir, int threads) {
    const auto list = mmm::selftest::scenes();
    for (std::size_t i = 0; i < list.size(); ++i) {
        mmm::raster::Framebuffer picture;
        (void)mmm::selftest::run_scene(i, threads, &picture);
        const std::string path = dir + "/" + std::string(list[i].name) + ".ppm";
        std::FILE* f = std::fopen(path.c_str(), "wb");
        if (f == nullptr) continue;
        const std::vector<std::uint8_t> rgba = picture.to_rgba8();
        std::fprintf(f, "P6 %d %d 255\n", picture.width, picture.height);
        for (std::size_t p = 0; p < rgba.size() / 4; ++p) std::fwrite(&rgba[4 * p], 1, 3, f);
        std::fclose(f);
    }
}

}  // namespace

int main(int argc, char** argv) {
    int threads = 1;
    std::string ppm_dir;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--threads" && i + 1 < argc) {
            threads = std::atoi(argv[++i]);
        } else if (arg == "--ppm" && i + 1 < argc) {
            ppm_dir = argv[++i];
        } else {
            std::fprintf(stderr, "usage: mmm-selftest-runner [--threads N] [--ppm DIR]\n");
            return 2;
        }
    }
    if (!ppm_dir.empty()) write_pictures(ppm_dir, threads);
    const mmm::selftest::Report report = mmm::selftest::check(threads);
    for (const mmm::selftest::SceneResult& s : report.scenes) std::printf("%s\n", mmm::selftest::result_line(s).c_str());
    for (std::string_view name : report.stale) std::printf("FAIL %.*s in the table but not a built-in scene\n", static_cast<int>(name.size()), name.data());
    std::printf("selftest: %d of %zu scenes FAIL (table for pixel contract %d)\n", report.failures(), report.scenes.size(),
                mmm::selftest::table_contract_version());
    return report.passed() ? 0 : 1;
}
