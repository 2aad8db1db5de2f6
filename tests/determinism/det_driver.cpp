// mmm-det-driver: redoes the morph and the render of scene dumps and prints their hashes.
//
//   mmm-det-driver [--threads N] [--ppm DIR] DUMP...
//   mmm-det-driver --isas
//
// --ppm DIR writes each picture as DIR/<name>.ppm (RGB of to_rgba8, alpha dropped), to look at
// a scene that differs without needing an image library here. The morph kernels run in the
// instruction set mmm::morph chooses (MMM_MAX_ISA caps it). --isas prints the sets this build
// and CPU can run, one line, widest last.
// Links only mmm::raster and mmm::morph, so it builds quickly with any compiler and flags and
// cross-compiles without OpenImageIO. One line per dump:
//   <name> rgba8=<16 hex> color=<16 hex> depth=<16 hex> morph=<16 hex> sweep=<16 hex> <verdict>
// where the verdict compares with the hashes the host recorded in the dump: "same", or
// "DIFFERS(rgba8,depth,...)" listing the buffers that changed, or "no-reference".
// Exit code: 0 all same, 1 some differ, 2 usage error or unreadable dump.
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/morph/morph.hpp"
#include "scene_dump.hpp"
#include "scene_hashes.hpp"

namespace {

using mmm::determinism::Hashes;

std::string differing_buffers(const Hashes& got, const Hashes& want) {
    std::string list;
    const auto add = [&](bool differs, const char* name) {
        if (!differs) return;
        if (!list.empty()) list += ',';
        list += name;
    };
    add(got.rgba8 != want.rgba8, "rgba8");
    add(got.color != want.color, "color");
    add(got.depth != want.depth, "depth");
    add(got.morph != want.morph, "morph");
    add(got.morph_sweep != want.morph_sweep, "sweep");
    return list;
}

void print_line(const mmm::determinism::SceneDump& dump, const Hashes& h, const std::string& verdict) {
    std::printf("%s rgba8=%016" PRIx64 " color=%016" PRIx64 " depth=%016" PRIx64 " morph=%016" PRIx64
                " sweep=%016" PRIx64 " %s\n",
                dump.name.c_str(), h.rgba8, h.color, h.depth, h.morph, h.morph_sweep, verdict.c_str());
}

bool write_ppm(const std::filesystem::path& path, const mmm::raster::Framebuffer& fb) {
    const std::vector<std::uint8_t> rgba = fb.to_rgba8();
    std::ofstream out(path, std::ios::binary);
    out << "P6\n" << fb.width << ' ' << fb.height << "\n255\n";
    for (std::size_t i = 0; i < rgba.size(); i += 4) out.write(reinterpret_cast<const char*>(&rgba[i]), 3);
    return static_cast<bool>(out);
}

void print_runnable_isas() {
    const char* separator = "";
    for (auto isa : {mmm::morph::KernelIsa::baseline, mmm::morph::KernelIsa::avx2, mmm::morph::KernelIsa::avx512f}) {
        if (!mmm::morph::cpu_runs(isa)) continue;
        std::printf("%s%s", separator, std::string(mmm::morph::kernel_isa_name(isa)).c_str());
        separator = " ";
    }
    std::printf("\n");
}

int usage() {
    std::fputs("usage: mmm-det-driver [--threads N] [--ppm DIR] DUMP...\n       mmm-det-driver --isas\n", stderr);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    int threads = 1;
    std::filesystem::path ppm_dir;
    std::vector<const char*> dumps;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--threads" && i + 1 < argc) {
            const std::string_view value = argv[++i];
            const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), threads);
            if (ec != std::errc{} || end != value.data() + value.size() || threads < 1 || threads > 256) {
                std::fprintf(stderr, "mmm-det-driver: error: --threads wants 1..256, got '%s'\n", argv[i]);
                return 2;
            }
        } else if (arg == "--isas" && argc == 2) {
            print_runnable_isas();
            return 0;
        } else if (arg == "--ppm" && i + 1 < argc) {
            ppm_dir = argv[++i];
        } else if (arg.starts_with("-")) {
            return usage();
        } else {
            dumps.push_back(argv[i]);
        }
    }
    if (dumps.empty()) return usage();

    bool all_same = true;
    for (const char* path : dumps) {
        const mmm::determinism::DumpResult read = mmm::determinism::read_dump(path);
        if (!read.ok()) {
            std::fprintf(stderr, "mmm-det-driver: error: %s\n", read.error.c_str());
            return 2;
        }
        mmm::raster::Framebuffer picture;
        const Hashes got = mmm::determinism::compute_hashes(read.dump, threads, &picture);
        if (!ppm_dir.empty() && !write_ppm(ppm_dir / (read.dump.name + ".ppm"), picture)) {
            std::fprintf(stderr, "mmm-det-driver: error: cannot write %s.ppm in %s\n", read.dump.name.c_str(),
                         ppm_dir.string().c_str());
            return 2;
        }
        std::string verdict = "no-reference";
        if (read.dump.reference) {
            const std::string differs = differing_buffers(got, *read.dump.reference);
            verdict = differs.empty() ? "same" : "DIFFERS(" + differs + ")";
            all_same = all_same && differs.empty();
        }
        print_line(read.dump, got, verdict);
        std::fflush(stdout);
    }
    return all_same ? 0 : 1;
}
